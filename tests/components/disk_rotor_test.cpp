// Verification of DiskRotor against closed forms of blade-element/momentum
// theory (hover, forward flight, quasi-steady flapping, flap stiffness), of its
// exact Jacobian against finite differences, of its configuration and model
// errors, and of its derived outputs.
//
// Notation used in the derivations below (all nondimensional unless noted):
//   r      radial station / R,            ψ   azimuth from x_H toward y_H
//   u_T    tangential velocity / (ΩR),    u_P normal (through-disk) velocity / (ΩR)
//   θ(r,ψ) = θ0 + θtw r + θ1c cos ψ + θ1s sin ψ (θ0 is the pitch at r = 0)
//   σ = Nb c / (π R),  a = lift slope,  λ = total inflow ratio,  μ = V / (ΩR)
//   C_T = T / (ρ π R² (ΩR)²),  C_Q = Q / (ρ π R² (ΩR)² R),  moments like C_Q.
// The small-angle section loads per unit span are
//   dF_n = ½ρca (ΩR)² (θ u_T² − u_P u_T),
//   dF_t = ½ρca (ΩR)² (θ u_P u_T − u_P²) + ½ρc d0 (ΩR)² u_T²,
// and the hub load is Nb times the azimuthal mean of the blade load, so for
// any section quantity f, Nb · mean_ψ ∫ f R dr / (ρ π R² (ΩR)²) = σ mean_ψ ∫ f̂ dr
// with f̂ the bracket of f. The integrands below are polynomials in r of degree
// ≤ 5 and trigonometric polynomials in ψ of degree ≤ 3, which the model's
// 8-point Gauss rule (exact to degree 15) and 24-point uniform azimuth rule
// (exact below degree 24) integrate exactly.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "colibri/components/disk_rotor.hpp"
#include "colibri/colibri.hpp"
#include "colibri/testing/block_harness.hpp"
#include "colibri/core/environment.hpp"
#include "colibri/core/errors.hpp"
#include "colibri/core/rotation.hpp"
#include "colibri/testing/block_harness.hpp"
#include "support/matchers.hpp"

namespace {

using colibri::ConfigError;
using colibri::DiskRotor;
using colibri::DiskRotorConfig;
using colibri::FlapModel;
using colibri::ModelError;
using colibri::RefKind;
using colibri::RotationSense;
using colibri::SpeedSource;
using colibri::testing::BlockHarness;

constexpr double kRho = 1.225;  // kg/m³, fixed test density
constexpr double kInf = std::numeric_limits<double>::infinity();

// A generic helicopter main rotor: σ = 4·0.3/(5π) = 0.0764, ΩR = 200 m/s.
DiskRotorConfig HelicopterRotor() {
  DiskRotorConfig c;
  c.name = "rotor";
  c.speed = SpeedSource::Constant(40.0);
  c.num_blades = 4;
  c.radius = 5.0;
  c.chord = 0.3;
  c.twist = -0.10;
  c.theta0 = 0.15;
  c.lift_slope = 5.73;
  c.drag0 = 0.01;
  c.drag2 = 0.0;
  c.small_angle = true;
  return c;
}

struct Flight {
  double u = 0, v = 0, w = 0, p = 0, q = 0, r = 0, phi = 0, theta = 0, psi = 0, z = 0;
};

void SetFlight(BlockHarness& h, const Flight& f) {
  h.SetRef("body.u", f.u);
  h.SetRef("body.v", f.v);
  h.SetRef("body.w", f.w);
  h.SetRef("body.p", f.p);
  h.SetRef("body.q", f.q);
  h.SetRef("body.r", f.r);
  h.SetRef("body.phi", f.phi);
  h.SetRef("body.theta", f.theta);
  h.SetRef("body.psi", f.psi);
  h.SetRef("body.z", f.z);
}

// Sets the load states from their (explicit) rows at the current λ_i, β.
void SetLoadsFromResidual(BlockHarness& h, const DiskRotor& rotor, int first_load) {
  const Eigen::VectorXd r = h.Residual();
  for (int i = first_load; i < rotor.num_states(); ++i) h.local()[rotor.num_states() + i] -= r[i];
}

// Solves the rotor's implicit rows — the momentum row for λ_i and, when hinged,
// the three flap harmonic-balance rows — by Newton's method with the block's
// exact Jacobian (own-state columns start at num_states(): the local vector is
// [ẋ_own | x_own | p_own | refs]). The load rows are explicit (r = x − f), so the
// loads are then set to x − r. Leaves every residual row at rounding level.
void SolveRotor(BlockHarness& h, const DiskRotor& rotor) {
  const int ns = rotor.num_states();
  const int k = rotor.config().flap == FlapModel::kHinged ? 4 : 1;
  std::vector<double>& z = h.local();
  double step = kInf;
  for (int it = 0; it < 50 && step > 1e-15; ++it) {
    const Eigen::VectorXd r = h.Residual();
    const Eigen::MatrixXd j = h.Jacobian();
    const Eigen::VectorXd dx = -j.block(0, ns, k, k).partialPivLu().solve(r.head(k));
    for (int i = 0; i < k; ++i) z[ns + i] += dx[i];
    step = dx.lpNorm<Eigen::Infinity>();
  }
  SetLoadsFromResidual(h, rotor, k);
  const Eigen::VectorXd r = h.Residual();
  // The implicit rows are O(C_T) ~ 1e-2 and O(β) ~ 1e-2; 1e-14 is rounding
  // level for them. The load rows were just set from their own residuals.
  ASSERT_LT(r.head(k).lpNorm<Eigen::Infinity>(), 1e-14) << "rotor solve did not converge";
  ASSERT_LT(r.tail(ns - k).lpNorm<Eigen::Infinity>(), 1e-9 * (1.0 + z[ns + rotor.thrust_index()]));
}

double AreaRef(const DiskRotorConfig& c, double rho) {
  const double tip = c.speed.omega * c.radius;
  return rho * M_PI * c.radius * c.radius * tip * tip;  // ρ π R² (ΩR)² [N]
}

// ---------------------------------------------------------------------------
// 1. Hover (and axial climb): momentum + blade-element closed form.
//
// Hover, rigid, uniform inflow: u_T = r, u_P = λ. With a root cutout x0,
//   C_T = σ (a/2) ∫_{x0}^1 (θ0 + θtw r) r² − λ r dr = (σa/2)(A − Bλ),
//   A = θ0 (1 − x0³)/3 + θtw (1 − x0⁴)/4,   B = (1 − x0²)/2,
// and momentum theory gives C_T = 2λ². Eliminating C_T:
//   2λ² + (σaB/2) λ − σaA/2 = 0,   λ = [−σaB/2 + √((σaB/2)² + 4σaA)] / 4,
// which for x0 = 0 (A = θ' = θ0/3 + θtw/4, B = ½) is the textbook
//   λ = (σa/16)[√(1 + 64θ'/(σa)) − 1].
// In an axial climb at V_c (λ_c = V_c/(ΩR), λ = λ_c + λ_i) momentum gives
// T = 2ρA v_i (V_c + v_i), C_T = 2 λ_i λ, and with the same blade-element C_T
//   2λ_i² + (2λ_c + σaB/2) λ_i − (σa/2)(A − Bλ_c) = 0,
//   λ_i = [−p + √(p² + 8q)] / 4,  p = 2λ_c + σaB/2,  q = (σa/2)(A − Bλ_c),
// which reduces to the hover root for λ_c = 0.
// ---------------------------------------------------------------------------

struct HoverClosedForm {
  double lambda_i, lambda, ct;
};
HoverClosedForm HoverTheory(const DiskRotor& rotor, double lambda_c = 0.0) {
  const DiskRotorConfig& c = rotor.config();
  const double x0 = c.root_cutout, sa = rotor.solidity() * c.lift_slope;
  const double a_coef = c.theta0 * (1 - x0 * x0 * x0) / 3 + c.twist * (1 - std::pow(x0, 4)) / 4;
  const double b_coef = (1 - x0 * x0) / 2;
  const double p = 2 * lambda_c + sa * b_coef / 2, q = sa / 2 * (a_coef - b_coef * lambda_c);
  const double li = (-p + std::sqrt(p * p + 8 * q)) / 4;
  return {li, lambda_c + li, 2 * li * (lambda_c + li)};
}
// Blade-element C_T at a given total λ (the same closed form, before eliminating λ).
double HoverBladeElementCt(const DiskRotor& rotor, double lam) {
  const DiskRotorConfig& c = rotor.config();
  const double x0 = c.root_cutout, sa = rotor.solidity() * c.lift_slope;
  const double a_coef = c.theta0 * (1 - x0 * x0 * x0) / 3 + c.twist * (1 - std::pow(x0, 4)) / 4;
  return sa / 2 * (a_coef - (1 - x0 * x0) / 2 * lam);
}

TEST(DiskRotorHover, SolidityIsBladeAreaOverDiskArea) {
  const DiskRotor rotor(HelicopterRotor());
  // σ = Nb c / (π R) = 4 · 0.3 / (5π): same arithmetic, rounding only.
  EXPECT_NEAR(rotor.solidity(), 4 * 0.3 / (M_PI * 5.0), 1e-15);
}

TEST(DiskRotorHover, SmallAngleThrustMatchesMomentumBladeElementClosedForm) {
  struct Case {
    double x0, climb;  // root cutout [-], climb rate [m/s]
  };
  for (const Case& k : {Case{0.0, 0.0}, Case{0.2, 0.0}, Case{0.0, 5.0}}) {
    SCOPED_TRACE("root cutout " + std::to_string(k.x0) + " climb " + std::to_string(k.climb));
    DiskRotorConfig cfg = HelicopterRotor();
    cfg.root_cutout = k.x0;
    const DiskRotor rotor(cfg);
    BlockHarness h(rotor);
    h.environment().fixed_density = kRho;
    Flight f;
    f.w = -k.climb;  // FRD: climbing is w < 0 for a level body
    SetFlight(h, f);
    SolveRotor(h, rotor);
    const double lambda_c = k.climb / (cfg.speed.omega * cfg.radius);
    const double li = h.State("rotor.lambda_i");
    const double ct = h.State("rotor.thrust") / AreaRef(cfg, kRho);
    // (i) Quadrature exactness: the blade-element C_T at the model's own λ is
    // the polynomial closed form. Integrand cubic in r (exact for 8-point
    // Gauss), constant in ψ; 1e-13 relative is rounding in 192-term sums.
    EXPECT_NEAR(ct, HoverBladeElementCt(rotor, lambda_c + li), 1e-13 * ct);
    // (ii) Momentum balance and the combined closed form. The model's row is
    // 2λ_i√(λ² + 1e-12) = C_T (the 1e-12 is its documented regularisation),
    // i.e. 2λ_iλ + 1e-12 λ_i/λ ≈ C_T, which shifts λ_i by at most
    // 1e-12 / (4λ + σaB/2) ≈ 4e-12 absolute (hover: λ ≈ 0.032,
    // 4λ + σaB/2 ≈ 0.24), ≈ 1.3e-10 relative; 1e-9 relative bounds it with
    // margin while being far below any modelling effect.
    const HoverClosedForm cf = HoverTheory(rotor, lambda_c);
    EXPECT_NEAR(li, cf.lambda_i, 1e-9 * cf.lambda_i);
    EXPECT_NEAR(ct, cf.ct, 2e-9 * cf.ct);  // C_T ∝ λ_i: at most twice the relative λ_i error
    if (k.x0 == 0.0 && k.climb == 0.0) {
      // The textbook hover form, written out: same root, rounding only
      // beyond the 1e-9 regularisation bound above.
      const double sa = rotor.solidity() * cfg.lift_slope;
      const double tp = cfg.theta0 / 3 + cfg.twist / 4;
      const double lam = sa / 16 * (std::sqrt(1 + 64 * tp / sa) - 1);
      EXPECT_NEAR(li, lam, 1e-9 * lam);
      EXPECT_NEAR(ct, 2 * lam * lam, 2e-9 * ct);
    }
    // Thrust acts along −z_B for a level rotor: body Fz = −T exactly (the load
    // rows are computed from the same sum; rounding only).
    EXPECT_NEAR(h.State("rotor.Fz"), -h.State("rotor.thrust"), 1e-12 * h.State("rotor.thrust"));
  }
}

// The default (full-angle) model in hover, d2 = 0: with t = λ/r the inflow
// angle is φ = atan t, α = θ − φ, c_l = (a/2) sin 2α, U² = r² + λ² (in units of
// (ΩR)²), and the section normal force is U²(c_l cos φ − c_d sin φ), so
//   C_T = (σ/2) ∫ [(a/2) sin 2α · r√(r² + λ²) − d0 λ √(r² + λ²)] dr.
// Expanding with α_s = θ − t (the small-angle angle of attack):
//   atan t = t − t³/3 ⇒ α = α_s + t³/3,  sin 2α / 2 = α − 2α³/3,
//   r√(r² + λ²) = r²(1 + t²/2),  λ√(r² + λ²) = λr(1 + t²/2),
// the full-angle integrand minus the small-angle one, a r² α_s, is
//   a r² [t³/3 + α_s t²/2 − 2α_s³/3] − d0 λ r + O(θ⁵) + O(d0 θ³),
// i.e. an O(θ²) relative correction. A root cutout x0 = 0.25 keeps t ≤ 0.13
// so the expansion holds over the whole blade. The correction integral is
// evaluated with a composite Simpson rule (independent of the model's Gauss
// rule; 4000 intervals on a smooth integrand: error h⁴ f⁗/180 < 1e-12 relative).
template <class F>
double Simpson(F f, double a, double b, int n = 4000) {
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return s * h / 3.0;
}
struct Correction {
  double angle, drag;  // the a r²[…] part and the −d0 λ r part
};
Correction FullAngleHoverCorrection(const DiskRotor& rotor, double lam) {
  const DiskRotorConfig& c = rotor.config();
  const double a = c.lift_slope;
  auto g = [&](double r) {
    const double t = lam / r, al = c.theta0 + c.twist * r - t;
    return a * r * r * (t * t * t / 3 + al * t * t / 2 - 2 * al * al * al / 3);
  };
  const double x0 = c.root_cutout;
  return {rotor.solidity() / 2 * Simpson(g, x0, 1.0),
          -rotor.solidity() / 2 * c.drag0 * lam * (1 - x0 * x0) / 2};
}
// The exact full-angle hover integral above (no expansion), by Simpson.
double FullAngleHoverCt(const DiskRotor& rotor, double lam) {
  const DiskRotorConfig& c = rotor.config();
  auto f = [&](double r) {
    const double u2 = r * r + lam * lam, phi = std::atan2(lam, r);
    const double alpha = c.theta0 + c.twist * r - phi;
    return u2 * (c.lift_slope / 2 * std::sin(2 * alpha) * std::cos(phi) - c.drag0 * std::sin(phi));
  };
  return rotor.solidity() / 2 * Simpson(f, c.root_cutout, 1.0);
}

DiskRotorConfig FullAngleHoverRotor(double pitch_scale, double drag0) {
  DiskRotorConfig cfg = HelicopterRotor();
  cfg.small_angle = false;
  cfg.root_cutout = 0.25;
  cfg.drag0 = drag0;
  cfg.drag2 = 0.0;
  cfg.theta0 *= pitch_scale;
  cfg.twist *= pitch_scale;
  return cfg;
}

TEST(DiskRotorHover, FullAngleThrustMatchesSecondOrderCorrection) {
  const DiskRotorConfig cfg = FullAngleHoverRotor(1.0, 0.01);
  const DiskRotor rotor(cfg);
  BlockHarness h(rotor);
  h.environment().fixed_density = kRho;
  SetFlight(h, {});
  SolveRotor(h, rotor);
  const double lam = h.State("rotor.lambda_i");
  const double ct = h.State("rotor.thrust") / AreaRef(cfg, kRho);
  const Correction corr = FullAngleHoverCorrection(rotor, lam);
  const double pred = corr.angle + corr.drag;
  // (i) The exact integral. The model integrates it with 8 Gauss points; the
  // integrand is analytic on [x0, 1] with its nearest singularities at
  // r = ±iλ, which map to a Bernstein ellipse of parameter ≈ 3, so the Gauss
  // error is ≈ 3^(−16) ≈ 2e-8 relative: bound 1e-7.
  const double exact = FullAngleHoverCt(rotor, lam);
  EXPECT_NEAR(ct, exact, 1e-7 * exact);
  // (ii) At the same λ, the model minus the small-angle closed form is the
  // predicted correction. Each part's neglected terms are O(t², α²) relative
  // (t ≤ 0.13 ⇒ t² ≤ 1.7 %); the two parts have opposite signs and partly
  // cancel, so the bound is 2 % of their magnitudes' sum.
  const double diff = ct - HoverBladeElementCt(rotor, lam);
  const double tol = 0.02 * (std::abs(corr.angle) + std::abs(corr.drag));
  EXPECT_NEAR(diff, pred, tol);
  // The correction is second order: below 2 % of C_T (φ ≤ 0.13, |α| ≤ 0.1).
  EXPECT_LT(std::abs(diff), 0.02 * ct);
  // (iii) Against the hover closed form with momentum: a change Δ in the
  // blade-element C_T at fixed λ moves the momentum solution by
  // δλ = Δ/(4λ + σaB/2), so δC_T = 4λ δλ: the same bound scaled by that factor
  // (δλ/λ ~ 1e-3 adds a negligible second-order term).
  const double sa = rotor.solidity() * cfg.lift_slope, b_coef = (1 - 0.25 * 0.25) / 2;
  const double factor = 4 * lam / (4 * lam + sa * b_coef / 2);
  EXPECT_NEAR(ct - HoverTheory(rotor).ct, pred * factor, tol * factor);
}

// The O(θ²) nature of the full-angle correction, shown directly: at a fixed
// inflow, scaling every angle (θ0, θtw and λ, hence t and α_s) by ½ divides
// the relative correction by 4 (up to the O(θ⁴) terms, ≈ 1 % of it). Profile
// drag is left out: its −d0 λ r term is O(θ⁰) relative and would not scale.
TEST(DiskRotorHover, FullAngleCorrectionIsSecondOrderInAngles) {
  auto rel_diff = [](double scale) {
    const DiskRotorConfig cfg = FullAngleHoverRotor(scale, 0.0);
    const DiskRotor rotor(cfg);
    BlockHarness h(rotor);
    h.environment().fixed_density = kRho;
    SetFlight(h, {});
    const double lam = 0.03 * scale;
    h.SetState("rotor.lambda_i", lam);
    SetLoadsFromResidual(h, rotor, 1);
    const double ct = h.State("rotor.thrust") / AreaRef(cfg, kRho);
    const double ct_small = HoverBladeElementCt(rotor, lam);
    return (ct - ct_small) / ct_small;
  };
  const double d1 = rel_diff(1.0), d2 = rel_diff(0.5);
  EXPECT_GT(std::abs(d1), 1e-4);  // the two models genuinely differ
  EXPECT_GT(d1 / d2, 3.8);
  EXPECT_LT(d1 / d2, 4.2);
}

// ---------------------------------------------------------------------------
// 2. Forward flight closed forms (small angle, rigid, uniform inflow, root
// cutout x0 = 0.3 ≥ μ: no blade station in the reverse-flow circle
// r < −μ sin ψ, where the classical u_T² forms below do not hold — that case is
// reverse_flow_test.cpp's). R_n = (1 − x0ⁿ)/n below; x0 = 0 gives R_n = 1/n.
//
// Level rotor, ccw: G = diag(−1, 1, −1), so body u = V gives v_H = (−V, 0, 0)
// and u_T = r + μ sin ψ (advancing side ψ = 90° is +y_H = +y_B, the right side);
// u_P = λ with λ = λ_c + λ_i, λ_c = −w/(ΩR). Azimuthal means used:
//   ⟨u_T⟩ = r, ⟨u_T²⟩ = r² + μ²/2, ⟨u_T sinψ⟩ = μ/2, ⟨u_T² sinψ⟩ = rμ.
// Thrust (β = 0, n̂ = ẑ_H), integrals over [x0, 1]:
//   C_T/σ = (a/2)∫θ0(r² + μ²/2) + θtw r(r² + μ²/2) − λr dr
//   ⇒ C_T/(σa) = ½[θ0 (R_3 + μ² R_1/2) + θtw (R_4 + μ² R_2/2) − λ R_2]
//     (x0 = 0: θ0/6 (1 + 3μ²/2) + θtw/8 (1 + μ²) − λ/4).
// Torque Q = Nb⟨∫ r R dF_t R dr⟩ (the moment of −dF_t t̂ about ẑ_H is −r R dF_t):
//   C_Q/σ = ½∫ r[aλ⟨θu_T⟩ − aλ² + d0⟨u_T²⟩] dr, ⟨θu_T⟩ = θ0 r + θtw r²
//   ⇒ C_Q/σ = (a/2)[λ(θ0 R_3 + θtw R_4) − λ² R_2] + (d0/2)(R_4 + μ² R_2/2)
//     (x0 = 0: (a/2)[λ(θ0/3 + θtw/4) − λ²/2] + d0/8 (1 + μ²)).
// H-force along +x_H (−dF_t t̂ has x-component +dF_t sin ψ):
//   C_H/σ = ½∫ aλ⟨θu_T sinψ⟩ + d0⟨u_T² sinψ⟩ dr = ½∫ aλμθ/2 + d0 rμ dr
//   ⇒ C_H/σ = (a/4)λμ(θ0 R_1 + θtw R_2) + (d0 μ/2) R_2   (x0 = 0: (a/4)λμ(θ0 + θtw/2) + d0 μ/4).
// Rolling moment about x_H (ρ × dF_n ẑ_H has x-component r R dF_n sin ψ):
//   C_Mx/σ = (a/2)∫ r[⟨θu_T² sinψ⟩ − λ⟨u_T sinψ⟩] dr = (a/2)∫ θ r²μ − λrμ/2 dr
//   ⇒ C_Mx/(σa) = ½[μ(θ0 R_3 + θtw R_4) − λμ R_2/2]   (> 0: the advancing side rises).
// Side force and pitching moment vanish (their integrands are odd in cos ψ).
// Body axes: F_B = G F_H, M_B = G M_H (det G = 1): Fx = −H, Fy = 0, Fz = −T,
// Mx = −M_x,H (rolls left), My = 0, Mz = +Q (drive reaction, nose right).
// ---------------------------------------------------------------------------

TEST(DiskRotorForwardFlight, SmallAngleLoadsMatchClosedForms) {
  for (double mu : {0.1, 0.3}) {
    for (double w : {0.0, -3.0}) {  // level, and a 3 m/s climb (λ_c > 0)
      SCOPED_TRACE("mu " + std::to_string(mu) + " w " + std::to_string(w));
      DiskRotorConfig cfg = HelicopterRotor();
      cfg.root_cutout = 0.3;  // ≥ μ: no reverse flow on the blade (see above)
      const DiskRotor rotor(cfg);
      BlockHarness h(rotor);
      h.environment().fixed_density = kRho;
      const double tip = cfg.speed.omega * cfg.radius;
      const double x0 = cfg.root_cutout;
      auto rn = [x0](int n) { return (1 - std::pow(x0, n)) / n; };  // R_n
      Flight f;
      f.u = mu * tip;
      f.w = w;
      SetFlight(h, f);
      SolveRotor(h, rotor);
      const double lam = h.State("rotor.lambda_i") - w / tip;  // λ = λ_i + λ_c
      const double fref = AreaRef(cfg, kRho), mref = fref * cfg.radius;
      const double s = rotor.solidity(), a = cfg.lift_slope, d0 = cfg.drag0;
      const double t0 = cfg.theta0, tw = cfg.twist;
      const double mu2 = mu * mu;
      const double ct_cf =
          s * a / 2 * (t0 * (rn(3) + mu2 * rn(1) / 2) + tw * (rn(4) + mu2 * rn(2) / 2) - lam * rn(2));
      const double cq_cf = s * (a / 2 * (lam * (t0 * rn(3) + tw * rn(4)) - lam * lam * rn(2)) +
                                d0 / 2 * (rn(4) + mu2 * rn(2) / 2));
      const double ch_cf = s * (a / 4 * lam * mu * (t0 * rn(1) + tw * rn(2)) + d0 * mu / 2 * rn(2));
      const double cmx_cf = s * a * 0.5 * (mu * (t0 * rn(3) + tw * rn(4)) - lam * mu * rn(2) / 2);
      const double thrust = h.State("rotor.thrust");
      // Glauert momentum, C_T = 2λ_i√(μ² + λ²) with λ = λ_c + λ_i: the model's
      // row carries +1e-12 under the root, shifting the product by
      // ≈ λ_i·1e-12/(2√(μ² + λ²)) ≈ 1e-13 ≈ 1e-10 of C_T; bound 1e-9.
      const double li = h.State("rotor.lambda_i");
      EXPECT_NEAR(2 * li * std::sqrt(mu * mu + lam * lam), thrust / fref, 1e-9 * thrust / fref);
      // Exact quadrature (see file header): the only error is rounding in
      // sums of ~200 terms, ≲1e-14 relative; 1e-12 is a safe bound that still
      // catches any missing term (the smallest term here, d0 μ²/8 in C_Q, is
      // ~1e-3 of C_Q).
      EXPECT_NEAR(thrust / fref, ct_cf, 1e-12 * ct_cf);
      EXPECT_NEAR(h.State("rotor.torque") / mref, cq_cf, 1e-12 * cq_cf);
      EXPECT_NEAR(-h.State("rotor.Fx") / fref, ch_cf, 1e-12 * ch_cf);
      EXPECT_NEAR(-h.State("rotor.Mx") / mref, cmx_cf, 1e-12 * cmx_cf);
      // Body-axis signs (see the block comment above).
      EXPECT_LT(h.State("rotor.Fx"), 0.0);  // H opposes the motion
      EXPECT_LT(h.State("rotor.Mx"), 0.0);  // the advancing right side rises: roll left
      EXPECT_NEAR(h.State("rotor.Fz"), -thrust, 1e-12 * thrust);
      EXPECT_NEAR(h.State("rotor.Mz"), h.State("rotor.torque"), 1e-12 * thrust * cfg.radius);
      // Vanishing components: rounding of sums whose exact value is 0,
      // relative to the thrust (or thrust × R): 1e-12.
      EXPECT_NEAR(h.State("rotor.Fy"), 0.0, 1e-12 * thrust);
      EXPECT_NEAR(h.State("rotor.My"), 0.0, 1e-12 * thrust * cfg.radius);
    }
  }
}

// ---------------------------------------------------------------------------
// 3. Quasi-steady flapping of a centrally hinged, unsprung blade.
//
// Moments about the hinge divided by I_βΩ²: the inertia of the blade gives
// β** + β (** = d²/dψ²), the aerodynamic moment ∫ r R dF_n R dr gives
//   F(ψ) = (γ/2) ∫ r (θ u_T² − u_P u_T) dr,   γ = ρ a c R⁴ / I_β,
// with u_T = r + μ sin ψ and u_P = λ + r β* + μ β cos ψ (flapping velocity
// and the component μ sin β cos ψ of the edgewise flow along the blade
// normal). Harmonic balance of β** + β = F with β = β0 + β1c cos ψ + β1s sin ψ:
// the left side has mean β0 and no first harmonic, so ⟨F⟩ = β0 and the cos ψ,
// sin ψ parts of F vanish. Integrating in r and averaging in ψ (the β1c terms
// of ⟨u_P u_T⟩ cancel: ⟨r β* μ sinψ⟩ = −rμβ1c/2, ⟨μ β cosψ r⟩ = +rμβ1c/2):
//   β0/γ = θ0/8 (1 + μ²) + θtw/10 (1 + 5μ²/6) + μθ1s/6 − λ/6
//   cos:  −μβ0/6 − β1s(1/8 + μ²/16) + θ1c(1/8 + μ²/16) = 0
//   sin:  β1c(1/8 − μ²/16) + μθ0/3 + μθtw/4 − λμ/4 + θ1s(1/8 + 3μ²/16) = 0
// so
//   β1c = −[2μ(4θ0/3 + θtw − λ) + θ1s(1 + 3μ²/2)] / (1 − μ²/2)
//   β1s = θ1c − (4/3) μ β0 / (1 + μ²/2).
// (Without cyclic these are the classical β1c = −2μ(4θ0/3 + θtw − λ)/(1 − μ²/2),
// β1s = −(4/3)μβ0/(1 + μ²/2). Note that β0 has no β1c term for a central
// hinge: the two contributions above cancel.) These are exact for the
// linearised equation; the model keeps sin β, cos β in the geometry and the
// exact flap moment I_β(β** + sin β cos β) and u_T = r cos β + μ sin ψ,
// u_P = λ cos β + r β* + μ sin β cos ψ, so it differs by O(β²) relative.
// ---------------------------------------------------------------------------

struct Flapping {
  double b0, b1c, b1s;
};

Flapping FlappingTheory(double gamma, double mu, double lam, double t0, double tw, double t1c,
                        double t1s) {
  Flapping f;
  f.b0 = gamma * (t0 / 8 * (1 + mu * mu) + tw / 10 * (1 + 5 * mu * mu / 6) + mu * t1s / 6 - lam / 6);
  f.b1c = -(2 * mu * (4 * t0 / 3 + tw - lam) + t1s * (1 + 1.5 * mu * mu)) / (1 - mu * mu / 2);
  f.b1s = t1c - 4.0 / 3.0 * mu * f.b0 / (1 + mu * mu / 2);
  return f;
}

// The same linearised harmonic balance with a root cutout x0 (the moment
// integral over [x0, 1]), solved numerically: F(ψ) is affine in (β0, β1c, β1s),
// so the three balance equations ⟨F⟩ = β0, ⟨F cos ψ⟩ = ⟨F sin ψ⟩ = 0 are
// assembled from F at β = 0 and at the three unit vectors and solved. The
// integrands are polynomials of degree ≤ 4 in r (3-point Gauss on [x0, 1],
// exact to degree 5) and trigonometric polynomials of degree ≤ 4 in ψ (16
// uniform azimuths, exact below degree 16): exact up to rounding. With x0 = 0
// it reproduces FlappingTheory (checked in the test below).
Flapping FlappingTheoryWithCutout(double gamma, double mu, double lam, double t0, double tw,
                                  double t1c, double t1s, double x0) {
  const double gx[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, gw[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
  const int npsi = 16;
  // Harmonics ⟨F⟩, ⟨F cos⟩, ⟨F sin⟩ at flapping b.
  auto harmonics = [&](const Eigen::Vector3d& b) {
    Eigen::Vector3d h = Eigen::Vector3d::Zero();
    for (int k = 0; k < npsi; ++k) {
      const double psi = 2 * M_PI * k / npsi, c = std::cos(psi), sn = std::sin(psi);
      const double beta = b[0] + b[1] * c + b[2] * sn, dbeta = -b[1] * sn + b[2] * c;
      double f = 0;
      for (int j = 0; j < 3; ++j) {
        const double r = x0 + (1 - x0) * (gx[j] + 1) / 2, w = gw[j] * (1 - x0) / 2;
        const double ut = r + mu * sn, up = lam + r * dbeta + mu * beta * c;
        const double th = t0 + tw * r + t1c * c + t1s * sn;
        f += w * gamma / 2 * r * (th * ut * ut - up * ut);
      }
      h += Eigen::Vector3d(f, f * c, f * sn) / npsi;
    }
    return h;
  };
  // Residual e(b) = harmonics(b) − (β0, 0, 0), affine: e(b) = e0 + J b.
  const Eigen::Vector3d e0 = harmonics(Eigen::Vector3d::Zero());
  Eigen::Matrix3d j;
  for (int i = 0; i < 3; ++i) {
    j.col(i) = harmonics(Eigen::Vector3d::Unit(i)) - e0;
    if (i == 0) j(0, 0) -= 1.0;
  }
  const Eigen::Vector3d b = j.partialPivLu().solve(-e0);
  return {b[0], b[1], b[2]};
}

constexpr double kLock = 8.0;

DiskRotorConfig HingedRotor(double pitch_scale) {
  DiskRotorConfig c = HelicopterRotor();
  c.flap = FlapModel::kHinged;
  c.flap_stiffness = 0.0;
  c.theta0 = 0.075 * pitch_scale;
  c.twist = -0.05 * pitch_scale;
  // I_β from the Lock number γ = ρ a c R⁴ / I_β = 8.
  c.flap_inertia = kRho * c.lift_slope * c.chord * std::pow(c.radius, 4) / kLock;
  c.rotor_inertia = c.num_blades * c.flap_inertia;  // all that spins: the blades
  return c;
}

// Max |model − linear theory| over β0, β1c, β1s, relative to max |β|; also
// returns max |β| through the pointer.
double FlappingMismatch(double pitch_scale, double t1c, double t1s, double* beta_max) {
  DiskRotorConfig cfg = HingedRotor(pitch_scale);
  // Root cutout 0.25 ≥ μ = 0.2: no station in the reverse-flow circle, where
  // the linearised u_T² theory does not hold (reverse_flow_test.cpp).
  cfg.root_cutout = 0.25;
  cfg.theta1c = t1c * pitch_scale;
  cfg.theta1s = t1s * pitch_scale;
  const DiskRotor rotor(cfg);
  BlockHarness h(rotor);
  h.environment().fixed_density = kRho;
  const double mu = 0.2, tip = cfg.speed.omega * cfg.radius;
  Flight f;
  f.u = mu * tip;
  SetFlight(h, f);
  SolveRotor(h, rotor);
  const double lam = h.State("rotor.lambda_i");  // level: λ = λ_i
  const Flapping th = FlappingTheoryWithCutout(kLock, mu, lam, cfg.theta0, cfg.twist, cfg.theta1c,
                                               cfg.theta1s, cfg.root_cutout);
  const double m0 = h.State("rotor.beta0"), mc = h.State("rotor.beta1c"),
               ms = h.State("rotor.beta1s");
  const double bmax = std::max({std::abs(th.b0), std::abs(th.b1c), std::abs(th.b1s)});
  *beta_max = bmax;
  return std::max({std::abs(m0 - th.b0), std::abs(mc - th.b1c), std::abs(ms - th.b1s)}) / bmax;
}

TEST(DiskRotorFlapping, HarmonicBalanceWithoutCutoutIsTheClosedForm) {
  // The numerical balance at x0 = 0 against the closed forms above: both are
  // exact solutions of the same linear equations, so they agree to rounding
  // (a 3×3 solve of O(1) entries: 1e-13 of max |β|).
  const Flapping cf = FlappingTheory(kLock, 0.2, 0.05, 0.075, -0.05, 0.01, -0.02);
  const Flapping nb = FlappingTheoryWithCutout(kLock, 0.2, 0.05, 0.075, -0.05, 0.01, -0.02, 0.0);
  const double bmax = std::max({std::abs(cf.b0), std::abs(cf.b1c), std::abs(cf.b1s)});
  EXPECT_NEAR(nb.b0, cf.b0, 1e-13 * bmax);
  EXPECT_NEAR(nb.b1c, cf.b1c, 1e-13 * bmax);
  EXPECT_NEAR(nb.b1s, cf.b1s, 1e-13 * bmax);
}

TEST(DiskRotorFlapping, QuasiSteadyFlappingMatchesHarmonicBalance) {
  struct Case {
    const char* name;
    double t1c, t1s;
  };
  for (const Case& c : {Case{"collective only", 0.0, 0.0}, Case{"with cyclic", 0.01, -0.02}}) {
    SCOPED_TRACE(c.name);
    double bmax = 0, bmax_half = 0;
    const double e1 = FlappingMismatch(1.0, c.t1c, c.t1s, &bmax);
    const double e2 = FlappingMismatch(0.5, c.t1c, c.t1s, &bmax_half);
    // O(β²) relative with an O(1) coefficient (sin β cos β = β(1 − 2β²/3…),
    // cos β = 1 − β²/2…): bound by β_max² (β_max ≈ 0.03 ⇒ ≈ 1e-3), which is
    // far below the size of any term of the closed forms (the λ term of β1c
    // is ≈ 10 % of it, the μ² terms ≈ 2–4 %).
    EXPECT_LT(e1, bmax * bmax);
    EXPECT_LT(e2, bmax_half * bmax_half);
    // Halving the pitch halves β, so an O(β²) relative error falls fourfold;
    // an error in the model (or the theory) would not scale this way.
    EXPECT_GT(e1 / e2, 3.5);
    EXPECT_LT(e1 / e2, 4.5);
    EXPECT_GT(bmax, 0.02);  // the test point really flaps
  }
}

// ---------------------------------------------------------------------------
// 4. Flap stiffness in vacuum (ρ = 1e-9 kg/m³: γ ≈ 1e-9, aerodynamics vanish).
//
// Coning. With a steady, constant β = β0 the blade point accelerations are
// centripetal, Ω² e″ with e″ = −cos β (cos ψ, sin ψ, 0), and the flap moment
// about the hinge is −I_β Ω² sin β cos β − K_β (β − β_p) = 0. Linearised:
//   β0 = K_β β_p / (K_β + I_β Ω²)   (ν² = 1 + K_β/(I_β Ω²)).
// Tilt under a body rate. In the hub frame with angular velocity ω_H =
// (p_H, q_H, ·) the Coriolis acceleration 2Ω ω_H × e′ adds a flap moment
// −2 I_β Ω (p_H cos ψ + q_H sin ψ) (to first order in β), so
//   β** + ν² β = ν²β0 − (2/Ω)(p_H cos ψ + q_H sin ψ)
//   ⇒ (ν² − 1) β1c = −2 p_H/Ω,  (ν² − 1) β1s = −2 q_H/Ω,
// magnitude 2|ω|/(Ω(ν² − 1)). For a level ccw rotor ω_H = (−p, q, −r)_B, so a
// nose-up rate (q > 0) gives β1s < 0 — the right (advancing) side dips — and a
// roll-right rate (p > 0) gives β1c > 0 — the aft blade rises. The springs
// then transmit Nb ⟨K_β β â⟩ = Nb K_β (β1s, −β1c, 0)/2 in H, which is exactly
// −ω × h of the blades' angular momentum h = Nb I_β Ω along the thrust axis:
// body Mx = +Nb I_β Ω q, My = −Nb I_β Ω p.
// ---------------------------------------------------------------------------

DiskRotorConfig StiffRotor() {
  DiskRotorConfig c;
  c.name = "rotor";
  c.speed = SpeedSource::Constant(100.0);
  c.num_blades = 3;
  c.radius = 1.0;
  c.chord = 0.08;
  c.theta0 = 0.0;
  c.twist = 0.0;
  c.flap = FlapModel::kHinged;
  c.flap_inertia = 0.5;
  c.rotor_inertia = c.num_blades * c.flap_inertia;  // all that spins: the blades
  c.flap_stiffness = 0.25 * 0.5 * 100.0 * 100.0;  // K_β = 0.25 I_β Ω² ⇒ ν² = 1.25
  c.small_angle = true;
  return c;
}

TEST(DiskRotorFlapStiffness, ConingInVacuumFollowsSpringCentrifugalBalance) {
  DiskRotorConfig cfg = StiffRotor();
  cfg.precone = 0.02;
  const DiskRotor rotor(cfg);
  BlockHarness h(rotor);
  h.environment().fixed_density = 1e-9;
  SetFlight(h, {});
  SolveRotor(h, rotor);
  const double k = cfg.flap_stiffness, iw2 = cfg.flap_inertia * 100.0 * 100.0;
  const double b0 = h.State("rotor.beta0");
  // Linear closed form; the neglected sin β cos β − β ≈ −2β³/3 shifts β0 by
  // (2/3)β0² · I_βΩ²/(K_β + I_βΩ²) ≈ 8.5e-6 relative (β0 = 0.004): bound 3e-5.
  const double b0_lin = k * cfg.precone / (k + iw2);
  EXPECT_NEAR(b0, b0_lin, 3e-5 * b0_lin);
  // The exact balance I_βΩ² sin β cos β + K_β(β − β_p) = 0, solved here by
  // Newton: with aerodynamics exactly zero (θ = 0 ⇒ λ_i = 0 ⇒ dF_n = 0) only
  // rounding separates them: 1e-12 relative.
  double b = b0_lin;
  for (int i = 0; i < 20; ++i)
    b -= (iw2 * std::sin(b) * std::cos(b) + k * (b - cfg.precone)) / (iw2 * std::cos(2 * b) + k);
  EXPECT_NEAR(b0, b, 1e-12 * b);
  // No body rate, no edgewise flow: no tilt (exact zero up to rounding).
  EXPECT_NEAR(h.State("rotor.beta1c"), 0.0, 1e-14);
  EXPECT_NEAR(h.State("rotor.beta1s"), 0.0, 1e-14);
}

TEST(DiskRotorFlapStiffness, BodyRateTiltsDiskGyroscopically) {
  const DiskRotorConfig cfg = StiffRotor();
  const DiskRotor rotor(cfg);
  BlockHarness h(rotor);
  h.environment().fixed_density = 1e-9;
  Flight f;
  f.p = 0.02;
  f.q = 0.03;
  SetFlight(h, f);
  SolveRotor(h, rotor);
  const double omega = cfg.speed.omega, nu2m1 = 0.25;
  const double b1c = h.State("rotor.beta1c"), b1s = h.State("rotor.beta1s");
  // Errors: O(β²) ≈ 1e-5 geometric terms, O(ω²/(Ω²(ν²−1))) ≈ 5e-7 centrifugal
  // terms of the body rate, γ ≈ 1e-9 aerodynamics: 1e-4 relative bound.
  const double tol = 1e-4;
  const double mag = 2.0 * std::hypot(f.p, f.q) / (omega * nu2m1);
  EXPECT_NEAR(std::hypot(b1c, b1s), mag, tol * mag);
  // Direction (derived above): β1c = +2p/(Ω(ν²−1)), β1s = −2q/(Ω(ν²−1)).
  EXPECT_NEAR(b1c, 2.0 * f.p / (omega * nu2m1), tol * mag);
  EXPECT_NEAR(b1s, -2.0 * f.q / (omega * nu2m1), tol * mag);
  // Hub moment through the springs = −ω × h_blades (see the block comment).
  const double hb = cfg.num_blades * cfg.flap_inertia * omega;
  EXPECT_NEAR(h.State("rotor.Mx"), hb * f.q, tol * hb * std::hypot(f.p, f.q));
  EXPECT_NEAR(h.State("rotor.My"), -hb * f.p, tol * hb * std::hypot(f.p, f.q));
}

// ---------------------------------------------------------------------------
// 5. Exact (Jet) Jacobian vs central finite differences.
//
// The harness's FD uses a relative step h = 1e-6: truncation O(h² f‴) ≈ 1e-12
// relative and rounding O(ε_mach |f| / h) ≈ 1e-10 relative to the row's
// magnitude (observed: ≤ 5e-11). Comparing entrywise against 1e-7 × (largest
// |entry| of the row, at least 1) leaves three orders of magnitude for FD
// noise, and a wrong or missing derivative term of any practical size fails.
// ---------------------------------------------------------------------------

void ExpectJacobianMatchesFd(BlockHarness& h, const DiskRotor& rotor) {
  const Eigen::MatrixXd j = h.Jacobian();
  const Eigen::MatrixXd fd = h.FiniteDifferenceJacobian(1e-6);
  ASSERT_EQ(j.rows(), fd.rows());
  ASSERT_EQ(j.cols(), fd.cols());
  for (int i = 0; i < j.rows(); ++i) {
    const double scale = std::max(1.0, j.row(i).lpNorm<Eigen::Infinity>());
    for (int c = 0; c < j.cols(); ++c)
      EXPECT_NEAR(j(i, c), fd(i, c), 1e-7 * scale)
          << "row " << rotor.states()[i].name << " column " << c;
  }
  // The point is generic: the Jacobian is not trivially sparse (a non-hover
  // point couples every load to the body rates and attitude through the wind).
  EXPECT_GT(j.cwiseAbs().sum(), 1.0);
}

// A generic non-hover point: climbing, sideslipping, rotating, with wind, ISA
// density at 500 m, offset and tilted hub, collective and cyclic pitch.
void SetGenericPoint(BlockHarness& h, const DiskRotor& rotor) {
  Flight f;
  f.u = 18.0;
  f.v = -4.0;
  f.w = 2.5;
  f.p = 0.3;
  f.q = -0.2;
  f.r = 0.25;
  f.phi = 0.1;
  f.theta = -0.05;
  f.psi = 0.4;
  f.z = -500.0;
  SetFlight(h, f);
  h.environment().wind_ned = Eigen::Vector3d(3.0, -2.0, 0.5);
  const DiskRotorConfig& c = rotor.config();
  if (c.flap == FlapModel::kHinged) {
    h.SetRef("body.p", 0.05, RefKind::kDerivative);
    h.SetRef("body.q", -0.08, RefKind::kDerivative);
    h.SetRef("body.r", 0.02, RefKind::kDerivative);
    h.SetState(c.name + ".beta0", 0.04);
    h.SetState(c.name + ".beta1c", -0.02);
    h.SetState(c.name + ".beta1s", 0.015);
  }
  h.SetState(c.name + ".lambda_i", 0.03);
}

DiskRotorConfig GenericRotor(RotationSense sense, bool small_angle) {
  DiskRotorConfig c = HelicopterRotor();
  c.sense = sense;
  c.small_angle = small_angle;
  c.root_cutout = 0.1;
  c.drag2 = 0.8;
  c.theta1c = 0.02;
  c.theta1s = -0.03;
  c.rotor_inertia = 50.0;
  c.position = Eigen::Vector3d(0.3, -0.2, -1.5);
  c.orientation = colibri::RotationFromRpy(0.05, -0.08, 0.1);
  return c;
}

TEST(DiskRotorJacobian, RigidConstantSpeedMatchesFiniteDifferences) {
  for (RotationSense sense : {RotationSense::kCcw, RotationSense::kCw}) {
    for (bool small : {false, true}) {
      SCOPED_TRACE(std::string(sense == RotationSense::kCcw ? "ccw" : "cw") +
                   (small ? " small-angle" : " full-angle"));
      const DiskRotor rotor(GenericRotor(sense, small));
      BlockHarness h(rotor);
      SetGenericPoint(h, rotor);
      ExpectJacobianMatchesFd(h, rotor);
    }
  }
}

TEST(DiskRotorJacobian, HingedMatchesFiniteDifferences) {
  for (RotationSense sense : {RotationSense::kCcw, RotationSense::kCw}) {
    for (bool small : {false, true}) {
      SCOPED_TRACE(std::string(sense == RotationSense::kCcw ? "ccw" : "cw") +
                   (small ? " small-angle" : " full-angle"));
      DiskRotorConfig cfg = GenericRotor(sense, small);
      cfg.flap = FlapModel::kHinged;
      cfg.flap_inertia = 150.0;
      cfg.rotor_inertia = cfg.num_blades * cfg.flap_inertia;  // all that spins: the blades
      cfg.flap_stiffness = 2.0e4;
      cfg.precone = 0.03;
      const DiskRotor rotor(cfg);
      BlockHarness h(rotor);
      SetGenericPoint(h, rotor);
      ExpectJacobianMatchesFd(h, rotor);
    }
  }
}

TEST(DiskRotorJacobian, ControlStateAndSquaredSpeedMatchFiniteDifferences) {
  struct Case {
    const char* name;
    SpeedSource speed;
    const char* ref;
    double value;
  };
  const Case cases[] = {
      {"control", SpeedSource::Control("rotor.omega", 40.0), "rotor.omega", 41.5},
      {"omega_squared", SpeedSource::Control("rotor.omega_sq", 40.0, true), "rotor.omega_sq",
       41.5 * 41.5},
      {"state", SpeedSource::State("engine.omega", 40.0), "engine.omega", 41.5},
  };
  for (const Case& c : cases) {
    for (bool hinged : {false, true}) {
      SCOPED_TRACE(std::string(c.name) + (hinged ? " hinged" : " rigid"));
      DiskRotorConfig cfg = GenericRotor(RotationSense::kCcw, false);
      cfg.speed = c.speed;
      if (hinged) {
        cfg.flap = FlapModel::kHinged;
        cfg.flap_inertia = 150.0;
        cfg.rotor_inertia = cfg.num_blades * cfg.flap_inertia;  // all that spins: the blades
        cfg.flap_stiffness = 2.0e4;
      }
      const DiskRotor rotor(cfg);
      BlockHarness h(rotor);
      SetGenericPoint(h, rotor);
      h.SetRef(c.ref, c.value);
      if (c.speed.mode == colibri::SpeedMode::kState)
        h.SetRef(c.ref, 1.7, RefKind::kDerivative);  // spinning up: Ω̇ enters
      ExpectJacobianMatchesFd(h, rotor);
    }
  }
}

TEST(DiskRotorJacobian, MixedPitchEffectorsMatchFiniteDifferences) {
  for (RotationSense sense : {RotationSense::kCcw, RotationSense::kCw}) {
    for (bool hinged : {false, true}) {
      SCOPED_TRACE(std::string(sense == RotationSense::kCcw ? "ccw" : "cw") +
                   (hinged ? " hinged" : " rigid"));
      DiskRotorConfig cfg = GenericRotor(sense, /*small_angle=*/hinged);  // vary the model too
      cfg.theta0_effector = "swash.theta0";
      cfg.theta1c_effector = "swash.theta1c";
      cfg.theta1s_effector = "swash.theta1s";
      if (hinged) {
        cfg.flap = FlapModel::kHinged;
        cfg.flap_inertia = 150.0;
        cfg.rotor_inertia = cfg.num_blades * cfg.flap_inertia;  // all that spins: the blades
      }
      const DiskRotor rotor(cfg);
      BlockHarness h(rotor);
      SetGenericPoint(h, rotor);
      h.SetRef("swash.theta0", 0.12);
      h.SetRef("swash.theta1c", 0.015);
      h.SetRef("swash.theta1s", -0.04);
      // Mixed pitch replaces the pitch parameters: none are declared.
      EXPECT_THROW(h.ParamIndex("rotor.theta0"), std::invalid_argument);
      ExpectJacobianMatchesFd(h, rotor);
    }
  }
}

// The mixed and fixed-parameter pitch paths are the same physics: equal pitch
// values give identical residuals (bitwise up to rounding of the same sums).
TEST(DiskRotorJacobian, MixedPitchEqualsParameterPitch) {
  DiskRotorConfig fixed = GenericRotor(RotationSense::kCcw, false);
  DiskRotorConfig mixed = fixed;
  mixed.theta0_effector = "swash.theta0";
  mixed.theta1c_effector = "swash.theta1c";
  mixed.theta1s_effector = "swash.theta1s";
  const DiskRotor rf(fixed), rm(mixed);
  BlockHarness hf(rf), hm(rm);
  SetGenericPoint(hf, rf);
  SetGenericPoint(hm, rm);
  hm.SetRef("swash.theta0", fixed.theta0);
  hm.SetRef("swash.theta1c", fixed.theta1c);
  hm.SetRef("swash.theta1s", fixed.theta1s);
  const Eigen::VectorXd a = hf.Residual(), b = hm.Residual();
  for (int i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-12 * (1.0 + std::abs(a[i])));
}

// ---------------------------------------------------------------------------
// 6. Errors.
// ---------------------------------------------------------------------------

TEST(DiskRotorErrors, InvalidConfigurationNamesRotorAndParameter) {
  auto base = [] {
    DiskRotorConfig c = HelicopterRotor();
    c.name = "tail7";
    return c;
  };
  {
    DiskRotorConfig c = base();
    c.radius = 0.0;
    COLIBRI_EXPECT_THROW_WITH(DiskRotor{c}, ConfigError, "tail7", "radius");
  }
  {
    DiskRotorConfig c = base();
    c.chord = c.radius;
    COLIBRI_EXPECT_THROW_WITH(DiskRotor{c}, ConfigError, "tail7", "chord");
  }
  {
    DiskRotorConfig c = base();
    c.root_cutout = 1.0;
    COLIBRI_EXPECT_THROW_WITH(DiskRotor{c}, ConfigError, "tail7", "root_cutout");
  }
  {
    DiskRotorConfig c = base();
    c.flap = FlapModel::kHinged;
    c.flap_inertia = 0.0;
    COLIBRI_EXPECT_THROW_WITH(DiskRotor{c}, ConfigError, "tail7", "flap_inertia");
  }
  {
    DiskRotorConfig c = base();
    c.speed = SpeedSource::Constant(0.0);
    COLIBRI_EXPECT_THROW_WITH(DiskRotor{c}, ConfigError, "tail7", "speed");
  }
  {
    DiskRotorConfig c = base();
    c.orientation = 1.1 * Eigen::Matrix3d::Identity();  // not orthonormal
    COLIBRI_EXPECT_THROW_WITH(DiskRotor{c}, ConfigError, "tail7", "orientation");
  }
  {
    DiskRotorConfig c = base();
    c.orientation = Eigen::Vector3d(1.0, -1.0, 1.0).asDiagonal();  // a reflection
    COLIBRI_EXPECT_THROW_WITH(DiskRotor{c}, ConfigError, "tail7", "orientation");
  }
  // A valid configuration constructs (the checks above are not vacuous).
  EXPECT_NO_THROW(DiskRotor{base()});
}

TEST(DiskRotorErrors, SpeedBelowMinimumIsModelError) {
  {
    // Default omega_min = 5 % of the nominal 40 rad/s = 2 rad/s.
    DiskRotorConfig c = HelicopterRotor();
    c.name = "tail7";
    const DiskRotor rotor(c);
    BlockHarness h(rotor);
    h.SetParam("tail7.omega", 2.1);
    EXPECT_NO_THROW(h.Residual());
    h.SetParam("tail7.omega", 1.9);
    COLIBRI_EXPECT_THROW_WITH(h.Residual(), ModelError, "tail7", "below the minimum");
  }
  {
    // Explicit omega_min, control mode.
    DiskRotorConfig c = HelicopterRotor();
    c.name = "tail7";
    c.speed = SpeedSource::Control("tail7.omega", 40.0);
    c.omega_min = 30.0;
    const DiskRotor rotor(c);
    BlockHarness h(rotor);
    h.SetRef("tail7.omega", 31.0);
    EXPECT_NO_THROW(h.Residual());
    h.SetRef("tail7.omega", 29.0);
    COLIBRI_EXPECT_THROW_WITH(h.Residual(), ModelError, "tail7", "below the minimum");
  }
  {
    // omega_squared effector: Ω² below omega_min² (here negative).
    DiskRotorConfig c = HelicopterRotor();
    c.name = "tail7";
    c.speed = SpeedSource::Control("tail7.omega_sq", 40.0, true);
    const DiskRotor rotor(c);
    BlockHarness h(rotor);
    h.SetRef("tail7.omega_sq", 1600.0);
    EXPECT_NO_THROW(h.Residual());
    h.SetRef("tail7.omega_sq", -1.0);
    COLIBRI_EXPECT_THROW_WITH(h.Residual(), ModelError, "tail7", "below the minimum");
  }
}

// ---------------------------------------------------------------------------
// 7. Outputs.
// ---------------------------------------------------------------------------

TEST(DiskRotorOutputs, DerivedOutputsAreConsistentWithStates) {
  const DiskRotorConfig cfg = HelicopterRotor();
  const DiskRotor rotor(cfg);
  BlockHarness h(rotor);
  Flight f;
  f.z = -1000.0;  // ISA density at 1000 m: the outputs must use the same ρ(z)
  SetFlight(h, f);
  h.SetParam("rotor.omega", 38.0);
  SolveRotor(h, rotor);
  const double omega = 38.0, rho = colibri::IsaDensity(1000.0, 0.0);
  const double tip = omega * cfg.radius, aref = rho * M_PI * cfg.radius * cfg.radius * tip * tip;
  const double thrust = h.State("rotor.thrust"), torque = h.State("rotor.torque");
  ASSERT_GT(thrust, 0.0);
  ASSERT_GT(torque, 0.0);
  // Same formulas evaluated in a different order: rounding only, 1e-13.
  const double tol = 1e-13;
  EXPECT_NEAR(h.Output("rotor.omega"), omega, tol * omega);
  EXPECT_NEAR(h.Output("rotor.rpm"), 30.0 * omega / M_PI, tol * 363.0);  // 38 rad/s = 362.9 rpm
  EXPECT_NEAR(h.Output("rotor.power"), torque * omega, tol * torque * omega);
  const double ct = thrust / aref, cp = torque / (aref * cfg.radius);
  EXPECT_NEAR(h.Output("rotor.ct"), ct, tol * ct);
  EXPECT_NEAR(h.Output("rotor.cp"), cp, tol * cp);  // C_P = P/(ρA(ΩR)³) = C_Q
  EXPECT_NEAR(h.Output("rotor.ct_over_sigma"), ct / rotor.solidity(), tol * ct / rotor.solidity());
  EXPECT_NEAR(h.Output("rotor.lambda_i"), h.State("rotor.lambda_i"), 1e-16);
  // Cross-check with hover momentum theory, C_T = 2λ_i² (to the 1e-12
  // regularisation of the momentum row, ≈ 1e-9 relative; see test 1).
  EXPECT_NEAR(h.Output("rotor.ct"), 2 * std::pow(h.State("rotor.lambda_i"), 2), 2e-9 * ct);
  // And with the small-angle hover closed form for C_Q (test 2 at μ = 0).
  const double lam = h.State("rotor.lambda_i"), s = rotor.solidity(), a = cfg.lift_slope;
  const double cq = s * (a / 2 * (lam * (cfg.theta0 / 3 + cfg.twist / 4) - lam * lam / 2) +
                         cfg.drag0 / 8);
  EXPECT_NEAR(h.Output("rotor.cp"), cq, 1e-12 * cq);
}

}  // namespace

namespace {

// A hinged rotor on a test stand (clamped body, whose states are algebraic):
// with body_accelerations = false it assembles and trims; the stand's body
// does not move, so its angular accelerations are zero and nothing is lost.
TEST(DiskRotorStand, HingedRotorOnAClampedBodyTrims) {
  colibri::DiskRotorConfig r;
  r.name = "rotor";
  r.speed = colibri::SpeedSource::Constant(600.0);
  r.radius = 0.127;
  r.chord = 0.02;
  r.theta0 = 0.3;
  r.twist = -0.2;
  r.flap = colibri::FlapModel::kHinged;
  r.flap_inertia = 6e-6;
  r.rotor_inertia = r.num_blades * r.flap_inertia;  // all that spins: the blades
  r.flap_stiffness = 0.5;
  colibri::RigidBodyConfig b;
  b.mass = 1.0;
  b.inertia = Eigen::Matrix3d::Identity() * 0.01;
  b.clamped = true;
  b.load_sources = {"rotor"};
  {
    colibri::Aircraft bad;
    bad.Add(std::make_unique<colibri::RigidBody>(b));
    bad.Add(std::make_unique<colibri::DiskRotor>(r));
    EXPECT_THROW(bad.Finalize(), colibri::ConfigError);  // reads d/dt of an algebraic state
  }
  r.body_accelerations = false;
  colibri::Aircraft ac;
  ac.Add(std::make_unique<colibri::RigidBody>(b));
  ac.Add(std::make_unique<colibri::DiskRotor>(r));
  ac.Finalize();
  const colibri::TrimResult t = colibri::Trim(ac, colibri::TrimSpec{});
  EXPECT_TRUE(t.converged);
  // Hover coning is positive (thrust lifts the blade against the spring and
  // centrifugal stiffening); the stand holds the body: thrust up, Fz = −T.
  EXPECT_GT(t.op.x[ac.StateIndex("rotor.beta0")], 0.0);
  EXPECT_NEAR(t.op.x[ac.StateIndex("rotor.Fz")], -t.op.x[ac.StateIndex("rotor.thrust")], 1e-9);
}

// Outputs refuse a speed below the minimum, as the residual does.
TEST(DiskRotorOutputs, RefuseSpeedBelowMinimum) {
  colibri::DiskRotorConfig r;
  r.name = "rotor";
  r.speed = colibri::SpeedSource::Control("rotor.omega_squared", 600.0, true);
  r.radius = 0.127;
  r.chord = 0.02;
  const colibri::DiskRotor rotor(r);
  colibri::testing::BlockHarness h(rotor);
  // The outputs read the rotor's own speed (the speed-loop state in mode
  // control); the residual also checks the command.
  h.SetRef("rotor.omega_squared", 600.0 * 600.0);
  h.SetState("rotor.speed", -1.0);
  EXPECT_THROW(h.Outputs(), colibri::ModelError);
  h.SetState("rotor.speed", 600.0);
  h.SetRef("rotor.omega_squared", -1.0);
  EXPECT_THROW(h.Residual(), colibri::ModelError);
}

}  // namespace
