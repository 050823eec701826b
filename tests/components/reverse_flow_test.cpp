// Reverse flow in the blade-element sums of DiskRotor and BladeElementRotor:
// the rotor loads at high advance ratio (μ = 0.4, 0.7, 1.0) against closed
// forms that include the reverse-flow region, continuity of the loads as U_P
// changes sign where U_T < 0, and the Jacobian there.
//
// Setting: rigid, untwisted blades (θ constant), no root cutout, no tip loss,
// level rotor in edgewise flow with a prescribed uniform inflow λ (the inflow
// state is set, not solved). As in disk_rotor_test.cpp, body u = V gives
// u_T = r + μ sin ψ and u_P = λ (units of ΩR), and
//   C_T = (σ/2) ⟨∫ f̂_n dr⟩,  C_Q = (σ/2) ⟨∫ r f̂_t dr⟩,  C_H = (σ/2) ⟨∫ f̂_t sin ψ dr⟩
// with ⟨·⟩ the azimuthal mean and f̂ the section load over ½ρc(ΩR)². Valid for
// either sign of u_T (Johnson, Helicopter Theory, ch. 5, reverse-flow region;
// aero/section.hpp):
//   f̂_n = a(θ u_T|u_T| − λ|u_T|),   f̂_t = a(θ λ|u_T| − λ² sgn u_T) + δ0 u_T|u_T|.
//
// Closed forms, μ ≤ 1 (so 1 + μ sin ψ ≥ 0: the reverse-flow region is
// r < −μ sin ψ on the retreating side, π < ψ < 2π). Write m = μ sin ψ.
//  (T1) ∫₀¹ u|u| dr = [u²|u|/3] from u = m to 1 + m = ((1 + m)³ − |m|³)/3; with
//       ⟨sin²ψ⟩ = ½, ⟨sin ψ⟩ = ⟨sin³ψ⟩ = 0, ⟨|sin ψ|³⟩ = (1/2π)·2·(4/3) = 4/(3π):
//       I_T = ⟨∫ u|u|⟩ = 1/3 + μ²/2 − 4μ³/(9π).
//  (T2) ∫₀¹ |u| dr = [u|u|/2] = ((1 + m)² − m|m|)/2, ⟨m|m|⟩ = 0:
//       I_L = ⟨∫ |u|⟩ = 1/2 + μ²/4.
//  (Q1) ∫ r u|u| dr: the classical ∫ r u² = 1/4 + 2m/3 + m²/2, and for m = −b < 0
//       the region r < b contributes −2∫₀ᵇ r (b − r)² dr = −b⁴/6; ⟨sin⁴ψ⟩ over
//       the retreating half is (1/2π)(3π/8) = 3/16:
//       Q_D = ⟨∫ r u|u|⟩ = 1/4 + μ²/4 − μ⁴/32.
//  (Q2) ∫ r|u| dr = classical 1/3 + m/2, plus 2∫₀ᵇ r (b − r) dr = b³/3:
//       Q_T = 1/3 + (μ³/3)(1/2π)(4/3) = 1/3 + 2μ³/(9π).
//  (Q3) ∫ r sgn u dr = 1/2 − 2∫₀ᵇ r dr = 1/2 − b²:  Q_L = 1/2 − μ²/4.
//  (H1) ⟨sin ψ ∫ u|u|⟩ = ⟨sin ψ ((1 + m)³ − |m|³)⟩/3 = (3μ/2 + μ³ · 3/8)/3:
//       H_D = μ/2 + μ³/8.
//  (H2) ⟨sin ψ ((1 + m)² − m|m|)/2⟩ = (μ − μ² ⟨|sin ψ|³⟩)/2:  H_T = μ/2 − 2μ²/(3π).
//  (H3) ∫ sgn u dr = 1 − 2b on the retreating side, 1 elsewhere;
//       ⟨sin ψ (1 − 2b)⟩ = −2μ (1/2π)∫_π^{2π} sin ψ |sin ψ| dψ = μ/2:  H_L = μ/2.
// So
//   C_T/σ = (a/2)(θ I_T − λ I_L),
//   C_Q/σ = ½[a(θλ Q_T − λ² Q_L) + δ0 Q_D],   C_H/σ = ½[a(θλ H_T − λ² H_L) + δ0 H_D].
// The classical forms (u_T² for u_T|u_T|, no sign change) give I_T = 1/3 + μ²/2,
// I_L = 1/2, Q_D = (1 + μ²)/4, Q_T = 1/3, Q_L = 1/2, H_D = H_T = μ/2, H_L = 0 —
// those of disk_rotor_test.cpp §2. Johnson's profile power with reverse flow,
// C_P0 = C_Q0 + μ C_H0 = (σδ0/8)(1 + 3μ² + 3μ⁴/8), follows from Q_D and H_D.
// Each closed form was checked against a direct integration split at the kink
// (Gauss 40 × 64 panels per quarter revolution, agreement 1e-14:
// scripts/reverse_flow_quadrature.py).
//
// Quadrature. Both models use 64 Gauss points on [0, 1] and 720 equally spaced
// azimuths (the blade rotor: 4 blades at 180 clock values). The integrands are
// not smooth where u_T = 0: u|u| has a jump in its second derivative, |u| a
// kink, sgn u a jump, so the rule converges slowly. Its error on the exact
// integrands (scripts/reverse_flow_quadrature.py applies this very rule),
// relative to each integral, at μ = 0.4, 0.7, 1.0: at most 8e-8 for the
// u|u| integrals (I_T, Q_D, H_D), 2.9e-6 for the |u| ones (I_L, Q_T, H_T),
// 2.5e-3 for the sgn ones (Q_L, H_L). The bounds used, kErrSmooth = 2e-7,
// kErrKink = 6e-6, kErrJump = 5e-3, are about twice those; a coefficient's
// tolerance is Σ |term| × bound over its terms. The smoothing of |·| and sgn
// inside |u_T| < 1e-3 (aero/section.hpp) changes the integrals by O(1e-9),
// included in the script's figures.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "colibri/aero/airfoil.hpp"
#include "colibri/components/blade_element_rotor.hpp"
#include "colibri/components/disk_rotor.hpp"
#include "colibri/core/environment.hpp"
#include "colibri/testing/block_harness.hpp"

namespace {

using colibri::AirfoilModel;
using colibri::BladeElementRotor;
using colibri::BladeElementRotorConfig;
using colibri::DiskRotor;
using colibri::DiskRotorConfig;
using colibri::Environment;
using colibri::FlapModel;
using colibri::SpeedSource;
using colibri::TipLossModel;
using colibri::testing::BlockHarness;

constexpr double kRho = 1.225;    // kg/m³
constexpr double kOmega = 40.0;   // rad/s
constexpr double kRadius = 5.0;   // m: ΩR = 200 m/s
constexpr int kBlades = 4;
constexpr int kRadial = 64;       // the models' maximum
constexpr int kAzimuth = 720;     // the disk's maximum; 180 clock values × 4 blades
constexpr double kTheta = 0.08;   // rad
constexpr double kLambda = 0.02;  // inflow ratio, positive down through the disk
constexpr double kLiftSlope = 5.73, kDrag0 = 0.01, kDrag1 = 0.02, kDrag2 = 0.5;
// Quadrature error bounds, relative to each integral (file header).
constexpr double kErrSmooth = 2e-7, kErrKink = 6e-6, kErrJump = 5e-3;

// ---- closed forms (file header) -------------------------------------------------
double IT(double mu) { return 1.0 / 3 + mu * mu / 2 - 4 * mu * mu * mu / (9 * M_PI); }
double IL(double mu) { return 0.5 + mu * mu / 4; }
double QD(double mu) { return 0.25 + mu * mu / 4 - std::pow(mu, 4) / 32; }
double QT(double mu) { return 1.0 / 3 + 2 * mu * mu * mu / (9 * M_PI); }
double QL(double mu) { return 0.5 - mu * mu / 4; }
double HD(double mu) { return mu / 2 + mu * mu * mu / 8; }
double HT(double mu) { return mu / 2 - 2 * mu * mu / (3 * M_PI); }
double HL(double mu) { return mu / 2; }

struct Coefficients {
  double ct, cq, ch;
};

// A value with the tolerance its quadrature error allows.
struct Expected {
  Coefficients value, tol;
};

// Small-angle closed forms over σ, with tolerances from the per-integral bounds.
Expected SmallAngleTheory(double mu, double theta, double lam, double sigma) {
  const double a = kLiftSlope, d0 = kDrag0, s2 = sigma / 2;
  Expected e;
  e.value.ct = s2 * a * (theta * IT(mu) - lam * IL(mu));
  e.tol.ct = s2 * a * (std::abs(theta * IT(mu)) * kErrSmooth + std::abs(lam * IL(mu)) * kErrKink);
  e.value.cq = s2 * (a * (theta * lam * QT(mu) - lam * lam * QL(mu)) + d0 * QD(mu));
  e.tol.cq = s2 * (a * (std::abs(theta * lam * QT(mu)) * kErrKink + lam * lam * QL(mu) * kErrJump) +
                   d0 * QD(mu) * kErrSmooth);
  e.value.ch = s2 * (a * (theta * lam * HT(mu) - lam * lam * HL(mu)) + d0 * HD(mu));
  e.tol.ch = s2 * (a * (std::abs(theta * lam * HT(mu)) * kErrKink + lam * lam * HL(mu) * kErrJump) +
                   d0 * HD(mu) * kErrSmooth);
  return e;
}

// The classical (no reverse flow) forms of the same coefficients.
Coefficients ClassicalTheory(double mu, double theta, double lam, double sigma) {
  const double a = kLiftSlope, d0 = kDrag0, s2 = sigma / 2;
  return {s2 * a * (theta * (1.0 / 3 + mu * mu / 2) - lam / 2),
          s2 * (a * (theta * lam / 3 - lam * lam / 2) + d0 * (1 + mu * mu) / 4),
          s2 * (a * theta * lam * mu / 2 + d0 * mu / 2)};
}

// ---- the two rotors -------------------------------------------------------------
DiskRotorConfig Disk(bool small_angle) {
  DiskRotorConfig c;
  c.name = "rotor";
  c.speed = SpeedSource::Constant(kOmega);
  c.num_blades = kBlades;
  c.radius = kRadius;
  c.chord = 0.3;
  c.theta0 = kTheta;
  c.lift_slope = kLiftSlope;
  c.drag0 = kDrag0;
  c.drag2 = small_angle ? 0.0 : kDrag2;
  c.small_angle = small_angle;
  c.flap = FlapModel::kRigid;
  c.radial_points = kRadial;
  c.azimuth_points = kAzimuth;
  return c;
}

BladeElementRotorConfig Blade(bool small_angle) {
  BladeElementRotorConfig c;
  c.name = "rotor";
  c.speed = SpeedSource::Constant(kOmega);
  c.num_blades = kBlades;
  c.radius = kRadius;
  c.chord = 0.3;
  c.theta0 = kTheta;
  c.lift_slope = kLiftSlope;
  c.drag0 = kDrag0;
  c.drag1 = small_angle ? 0.0 : kDrag1;
  c.drag2 = small_angle ? 0.0 : kDrag2;
  c.small_angle = small_angle;
  c.flap = FlapModel::kRigid;
  c.tip_loss = TipLossModel::kNone;
  c.radial_points = kRadial;
  c.body_accelerations = false;
  return c;
}

void SetFlight(BlockHarness& h, double mu) {
  for (const char* s : {"u", "v", "w", "p", "q", "r", "phi", "theta", "psi", "z"})
    h.SetRef(std::string("body.") + s, 0.0);
  h.SetRef("body.u", mu * kOmega * kRadius);
}

// Sets the explicit load rows (r = x − f) from their residuals.
void SetLoads(BlockHarness& h, int first_load, int ns) {
  const Eigen::VectorXd r = h.Residual();
  for (int i = first_load; i < ns; ++i) h.local()[ns + i] -= r[i];
}

Coefficients FromStates(const BlockHarness& h) {
  const double tip = kOmega * kRadius;
  const double fref = kRho * M_PI * kRadius * kRadius * tip * tip;
  // Level ccw rotor: body Fx = −H (disk_rotor_test.cpp §2).
  return {h.State("rotor.thrust") / fref, h.State("rotor.torque") / (fref * kRadius),
          -h.State("rotor.Fx") / fref};
}

Coefficients DiskCoefficients(const DiskRotor& rotor, double mu, double lam) {
  BlockHarness h(rotor);
  h.environment().fixed_density = kRho;
  SetFlight(h, mu);
  h.SetState("rotor.lambda_i", lam);
  SetLoads(h, rotor.thrust_index(), rotor.num_states());
  return FromStates(h);
}

// Revolution mean: 180 clock values ψ = 2πi/720 with 4 blades at ψ + kπ/2
// sample the 720 azimuths of the disk.
Coefficients BladeCoefficients(const BladeElementRotor& rotor, double mu, double lam) {
  BlockHarness h(rotor);
  h.environment().fixed_density = kRho;
  SetFlight(h, mu);
  Coefficients sum{0, 0, 0};
  const int n = kAzimuth / kBlades;
  for (int i = 0; i < n; ++i) {
    h.SetState("rotor.psi", 2.0 * M_PI * i / kAzimuth);
    h.SetState("rotor.lambda_i", lam);
    SetLoads(h, rotor.thrust_index(), rotor.num_states());
    const Coefficients c = FromStates(h);
    sum.ct += c.ct / n;
    sum.cq += c.cq / n;
    sum.ch += c.ch / n;
  }
  return sum;
}

void ExpectMatches(const Coefficients& got, const Expected& e) {
  // Rounding in sums of 46 080 terms, ≲1e-13 relative, added to the quadrature bound.
  EXPECT_NEAR(got.ct, e.value.ct, e.tol.ct + 1e-12 * std::abs(e.value.ct)) << "C_T";
  EXPECT_NEAR(got.cq, e.value.cq, e.tol.cq + 1e-12 * std::abs(e.value.cq)) << "C_Q";
  EXPECT_NEAR(got.ch, e.value.ch, e.tol.ch + 1e-12 * std::abs(e.value.ch)) << "C_H";
}

// ---- 1. small-angle branch against the closed forms -----------------------------

TEST(ReverseFlow, SmallAngleLoadsMatchReverseFlowClosedForms) {
  const DiskRotor disk(Disk(true));
  const BladeElementRotor blade(Blade(true));
  for (double mu : {0.4, 0.7, 1.0}) {
    SCOPED_TRACE("mu " + std::to_string(mu));
    const Expected e = SmallAngleTheory(mu, kTheta, kLambda, disk.solidity());
    // The test can tell: the reverse-flow terms move each coefficient by more
    // than 10 times its tolerance (the smallest margin is C_Q at μ = 0.4,
    // where the terms partly cancel: shift 4.8e-6 against a tolerance 2.0e-7).
    const Coefficients cl = ClassicalTheory(mu, kTheta, kLambda, disk.solidity());
    EXPECT_GT(std::abs(cl.ct - e.value.ct), 10 * e.tol.ct);
    EXPECT_GT(std::abs(cl.cq - e.value.cq), 10 * e.tol.cq);
    EXPECT_GT(std::abs(cl.ch - e.value.ch), 10 * e.tol.ch);
    {
      SCOPED_TRACE("DiskRotor");
      ExpectMatches(DiskCoefficients(disk, mu, kLambda), e);
    }
    {
      SCOPED_TRACE("BladeElementRotor");
      ExpectMatches(BladeCoefficients(blade, mu, kLambda), e);
    }
  }
}

// ---- 2. large-angle branch at zero inflow ---------------------------------------
//
// With λ = 0, U_P = 0 on a rigid level rotor, so W is along ±t̂, φ = 0 (U_T > 0)
// or ±π (U_T < 0), and the large-angle forms reduce to f̂_n = c_l(θ) u_T|u_T|,
// f̂_t = c_d(θ) u_T|u_T| with c_l, c_d the section's values at α = θ (reduced
// modulo π): C_T/σ = ½ c_l I_T, C_Q/σ = ½ c_d Q_D, C_H/σ = ½ c_d H_D, exactly.
// DiskRotor: c_l = (a/2) sin 2θ, c_d = δ0 + δ2 sin²θ. BladeElementRotor,
// linear airfoil, θ < 45°: c_l = aθ, c_d = δ0 + δ1θ + δ2θ². Only the u|u|
// integrals appear: tolerance kErrSmooth.

TEST(ReverseFlow, LargeAngleLoadsAtZeroInflowMatchClosedForms) {
  const DiskRotor disk(Disk(false));
  const BladeElementRotor blade(Blade(false));
  const double s2 = disk.solidity() / 2;
  for (double mu : {0.4, 0.7, 1.0}) {
    SCOPED_TRACE("mu " + std::to_string(mu));
    struct Model {
      const char* name;
      double cl, cd;
      Coefficients got;
    };
    const Model models[] = {
        {"DiskRotor", kLiftSlope / 2 * std::sin(2 * kTheta),
         kDrag0 + kDrag2 * std::sin(kTheta) * std::sin(kTheta), DiskCoefficients(disk, mu, 0.0)},
        {"BladeElementRotor", kLiftSlope * kTheta, kDrag0 + kDrag1 * kTheta + kDrag2 * kTheta * kTheta,
         BladeCoefficients(blade, mu, 0.0)}};
    for (const Model& m : models) {
      SCOPED_TRACE(m.name);
      Expected e;
      e.value = {s2 * m.cl * IT(mu), s2 * m.cd * QD(mu), s2 * m.cd * HD(mu)};
      e.tol = {kErrSmooth * e.value.ct, kErrSmooth * e.value.cq, kErrSmooth * e.value.ch};
      ExpectMatches(m.got, e);
    }
  }
}

// ---- 3. large-angle branch with inflow: second order in the angles ---------------
//
// With λ ≠ 0 the large-angle forms differ from the small-angle ones by terms
// of relative order θ², λ², θλ (disk_rotor_test.cpp §1 derives them in hover;
// in the band |u_T| ≲ λ around the reverse-flow boundary the two differ at
// O(1), but the band carries loads O(λ²) over a width O(λ), again O(λ²)
// relative to the θ term, up to a logarithm: the expansion term λ t² |u_T|,
// t = λ/u_T, integrates to ~λ³ ln(1/λ) down to the band). Measured against
// the small-angle model at the same quadrature nodes (so the rule's error
// mostly cancels), the relative difference of C_T must be second order:
//  - below 2.5 % at θ = 0.08, λ = 0.02, i.e. 3 (θ² + θλ + λ²) with O(1)
//    coefficients as in the hover expansion (measured ≤ 0.12 %);
//  - of the same sign and at most 0.35 of it when every angle is halved: 1/4
//    for a pure second-order term, ≈ 0.29 with the logarithm, and the band
//    near u_T = 0 is poorly resolved by 64 nodes (measured 0.13 … 0.24); a
//    first-order difference would give 1/2, an O(1) one 1.
// Profile drag is left out (below). Before the reduction of α the blade
// rotor's C_T was off by O(1) in reverse flow (c_l ≈ a(θ − π)).

TEST(ReverseFlow, LargeAngleThrustAgreesWithSmallAngleToSecondOrder) {
  for (double mu : {0.4, 0.7, 1.0}) {
    SCOPED_TRACE("mu " + std::to_string(mu));
    auto rel = [&](double scale, bool blade_model) {
      DiskRotorConfig dl = Disk(false), ds = Disk(true);
      BladeElementRotorConfig bl = Blade(false), bs = Blade(true);
      dl.theta0 = ds.theta0 = bl.theta0 = bs.theta0 = kTheta * scale;
      // No profile drag: the large-angle forms' −D U_P/U adds −δ0 λ|u_T| to
      // f̂_n, which is O(δ0/a) relative whatever the angles and would not scale.
      dl.drag0 = ds.drag0 = bl.drag0 = bs.drag0 = 0.0;
      dl.drag2 = bl.drag1 = bl.drag2 = 0.0;
      const double lam = kLambda * scale;
      double large, small;
      if (blade_model) {
        large = BladeCoefficients(BladeElementRotor(bl), mu, lam).ct;
        small = BladeCoefficients(BladeElementRotor(bs), mu, lam).ct;
      } else {
        large = DiskCoefficients(DiskRotor(dl), mu, lam).ct;
        small = DiskCoefficients(DiskRotor(ds), mu, lam).ct;
      }
      return (large - small) / small;
    };
    for (bool blade_model : {false, true}) {
      SCOPED_TRACE(blade_model ? "BladeElementRotor" : "DiskRotor");
      const double d1 = rel(1.0, blade_model), d2 = rel(0.5, blade_model);
      EXPECT_LT(std::abs(d1), 0.025);
      EXPECT_GT(std::abs(d1), 1e-6);  // the branches do differ (measured ≥ 4.8e-5)
      EXPECT_GT(d2 / d1, 0.0);
      EXPECT_LT(d2 / d1, 0.35);
    }
  }
}

// ---- 4. continuity where U_P changes sign at U_T < 0, and the Jacobian ----------
//
// At λ = 0 every section has U_P = 0, and on the retreating side U_T < 0, where
// atan2(U_P, U_T) jumps from π to −π as U_P changes sign. The loads must not:
// the load rows at λ_i = ±δ must differ by 2δ times their exact derivative in
// λ_i (central difference of a C¹ function; its O(δ²) error and the rounding,
// ~1e-16 |f|/δ, are below 1e-6 of the difference at δ = 1e-6). A jump of
// c_l by 2πa on the reverse-flow sections (the defect) would make the
// difference O(1) of the reverse-flow loads, ~1e4 N at μ = 0.4. The
// Jacobian must be finite.

void ExpectContinuousInInflow(BlockHarness& h, int il, int first_load, int ns) {
  const double delta = 1e-6;
  std::vector<double>& z = h.local();
  z[ns + il] = 0.0;
  const Eigen::MatrixXd j = h.Jacobian();
  EXPECT_TRUE(j.allFinite());
  z[ns + il] = delta;
  const Eigen::VectorXd rp = h.Residual();
  z[ns + il] = -delta;
  const Eigen::VectorXd rm = h.Residual();
  z[ns + il] = 0.0;
  const Eigen::VectorXd diff = (rp - rm).segment(first_load, ns - first_load);
  const Eigen::VectorXd pred = 2 * delta * j.col(ns + il).segment(first_load, ns - first_load);
  // Per row 1e-4 of the largest predicted difference (≳ 1 N), far above the
  // central-difference and rounding errors above and far below a jump.
  const double scale = pred.lpNorm<Eigen::Infinity>();
  EXPECT_GT(scale, 0.0);
  for (int i = 0; i < diff.size(); ++i) EXPECT_NEAR(diff[i], pred[i], 1e-4 * scale) << "row " << i;
}

TEST(ReverseFlow, LoadsAreContinuousAsUpChangesSignAtNegativeUt) {
  for (double mu : {0.4, 1.0}) {
    SCOPED_TRACE("mu " + std::to_string(mu));
    for (bool small_angle : {true, false}) {
      SCOPED_TRACE(small_angle ? "small angle" : "large angle");
      {
        SCOPED_TRACE("DiskRotor");
        DiskRotorConfig c = Disk(small_angle);
        c.radial_points = 16;
        c.azimuth_points = 36;
        const DiskRotor rotor(c);
        BlockHarness h(rotor);
        h.environment().fixed_density = kRho;
        SetFlight(h, mu);
        ExpectContinuousInInflow(h, 0, rotor.thrust_index(), rotor.num_states());
      }
      {
        SCOPED_TRACE("BladeElementRotor");
        BladeElementRotorConfig c = Blade(small_angle);
        c.radial_points = 16;
        const BladeElementRotor rotor(c);
        BlockHarness h(rotor);
        h.environment().fixed_density = kRho;
        SetFlight(h, mu);
        h.SetState("rotor.psi", 0.1);  // blade 4 at ψ ≈ 276°, deep in reverse flow
        ExpectContinuousInInflow(h, rotor.lambda_index(), rotor.thrust_index(), rotor.num_states());
      }
    }
  }
  // The blade rotor's airfoil table spans ±180° periodically (airfoil.hpp),
  // so its loads are continuous there too.
  BladeElementRotorConfig c = Blade(false);
  c.radial_points = 16;
  c.airfoil = AirfoilModel::kTable;
  c.table = std::make_shared<colibri::AirfoilTable>(
      colibri::AirfoilTable::Load(colibri::GenericAirfoilPath()));
  const BladeElementRotor rotor(c);
  BlockHarness h(rotor);
  h.environment().fixed_density = kRho;
  SetFlight(h, 0.4);
  h.SetState("rotor.psi", 0.1);
  SCOPED_TRACE("BladeElementRotor, airfoil table");
  ExpectContinuousInInflow(h, rotor.lambda_index(), rotor.thrust_index(), rotor.num_states());
}

}  // namespace
