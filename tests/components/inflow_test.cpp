// Verification of the inflow models of include/colibri/components/inflow.hpp and of
// their use in DiskRotor and BladeElementRotor: Pitt–Peters hover time
// constants (SPEC §11), steady Pitt–Peters against momentum theory and
// Coleman's gradient, sideslip and the cw mirror rule, exact Jacobians, the
// coaxial flux coefficient, and (section 4) the individual-blade rotor with
// Pitt–Peters and in coaxial pairs, against the closed forms and DiskRotor.
//
// Notation as in inflow.hpp: λ = v/(ΩR), μ_x, μ_y, λ_c hub motion / ΩR,
// M0 = 8/(3π), C_T = T/(ρπR²(ΩR)²).

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <cstdio>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Dense>

#include "colibri/components/blade_element_rotor.hpp"
#include "colibri/components/disk_rotor.hpp"
#include "colibri/components/inflow.hpp"
#include "colibri/colibri.hpp"
#include "colibri/testing/block_harness.hpp"
#include "support/matchers.hpp"

namespace {

using colibri::ConfigError;
using colibri::DiskRotor;
using colibri::DiskRotorConfig;
using colibri::InflowModel;
using colibri::Jet;
using colibri::RotationSense;
using colibri::SpeedSource;
using colibri::testing::BlockHarness;
namespace inflow = colibri::inflow;

constexpr double kPi = 3.14159265358979323846;
constexpr double kOmega = 40.0, kRadius = 5.0;

// A helicopter-like rotor: σ = 4·0.3/(5π) = 0.0764, ΩR = 200 m/s, untwisted and
// without root cutout, small-angle blade elements: in hover with uniform λ,
// C_T = (σa/2)(θ0/3 − λ/2) exactly (8-point Gauss rule, polynomial of degree 2),
// so ∂C_T/∂λ0 = −σa/4.
DiskRotorConfig Rotor(InflowModel model) {
  DiskRotorConfig c;
  c.name = "rotor";
  c.speed = SpeedSource::Constant(kOmega);
  c.num_blades = 4;
  c.radius = kRadius;
  c.chord = 0.3;
  c.theta0 = 0.12;
  c.lift_slope = 5.73;
  c.drag0 = 0.01;
  c.small_angle = true;
  c.inflow.model = model;
  return c;
}

void SetHover(BlockHarness& h) {
  for (const char* s : {"u", "v", "w", "p", "q", "r", "phi", "theta", "psi", "z"})
    h.SetRef(std::string("body.") + s, 0.0);
}

// Newton on the first k rows in the first k own states (ẋ as set), then the
// explicit load rows set from their residuals.
void Solve(BlockHarness& h, const DiskRotor& rotor, int k) {
  const int ns = rotor.num_states();
  std::vector<double>& z = h.local();
  for (int it = 0; it < 60; ++it) {
    const Eigen::VectorXd r = h.Residual();
    const Eigen::MatrixXd j = h.Jacobian();
    const Eigen::VectorXd dx = -j.block(0, ns, k, k).partialPivLu().solve(r.head(k));
    for (int i = 0; i < k; ++i) z[ns + i] += dx[i];
    if (dx.lpNorm<Eigen::Infinity>() < 1e-15) break;
  }
  const Eigen::VectorXd r = h.Residual();
  for (int i = k; i < ns; ++i) z[ns + i] -= r[i];
  // Inflow rows are O(C_T) ~ 1e-2: 1e-14 is rounding level.
  ASSERT_LT(h.Residual().head(k).lpNorm<Eigen::Infinity>(), 1e-14);
}

// Steady Pitt–Peters with prescribed forcing: solves L⁻¹λ = C (v̇ = 0) by
// Newton with the Jet Jacobian of inflow::PittPetersResidual.
Eigen::Vector3d SteadyPittPeters(double mu_x, double mu_y, double lambda_c, double ct,
                                 double c_l, double c_m) {
  Eigen::Vector3d v(0.05 * kOmega * kRadius, 0.0, 0.0);
  for (int it = 0; it < 60; ++it) {
    Jet vj[3], vd[3] = {Jet(0.0), Jet(0.0), Jet(0.0)}, r[3];
    for (int k = 0; k < 3; ++k) {
      vj[k] = Jet(v[k]);
      vj[k].v[k] = 1.0;
    }
    const inflow::DiskFlow<Jet> f{Jet(mu_x), Jet(mu_y), Jet(lambda_c)};
    inflow::PittPetersResidual(f, vj, vd, Jet(0.0), Jet(kOmega), kRadius, Jet(ct), Jet(c_l),
                               Jet(c_m), r);
    Eigen::Matrix3d j;
    Eigen::Vector3d rv;
    for (int i = 0; i < 3; ++i) {
      rv[i] = r[i].a;
      for (int k = 0; k < 3; ++k) j(i, k) = r[i].v[k];
    }
    const Eigen::Vector3d dv = -j.partialPivLu().solve(rv);
    v += dv;
    if (dv.lpNorm<Eigen::Infinity>() < 1e-14) break;
  }
  return v / (kOmega * kRadius);  // nondimensional λ0, λ1c, λ1s
}

// ---------------------------------------------------------------------------
// 1. Hover time constants (SPEC §11).
// ---------------------------------------------------------------------------

TEST(PittPeters, InflowAloneHoverTimeConstantFromTheLinearizedEquation) {
  // Prescribed thrust C_T: the λ0 row M0 (R/(ΩR)²) v̇0 + 2 λ0 V_T − C_T = 0 with
  // V_T = λ0 in hover. Linearized: (M0/Ω) δλ̇0 + 4 λ0 δλ0 = 0, τ = M0/(4 λ0 Ω).
  const double ct = 0.0039;  // a typical C_T; λ0 = √(C_T/2)
  const double lambda0 = std::sqrt(ct / 2.0);
  const double tip = kOmega * kRadius;
  Jet v[3] = {Jet(lambda0 * tip), Jet(0.0), Jet(0.0)};
  Jet vd[3] = {Jet(0.0), Jet(0.0), Jet(0.0)};
  v[0].v[0] = 1.0;   // d/dv0
  vd[0].v[1] = 1.0;  // d/dv̇0
  Jet r[3];
  const inflow::DiskFlow<Jet> hover{Jet(0.0), Jet(0.0), Jet(0.0)};
  inflow::PittPetersResidual(hover, v, vd, Jet(0.0), Jet(kOmega), kRadius, Jet(ct), Jet(0.0),
                             Jet(0.0), r);
  // The steady hover solution satisfies the row up to the 1e-12 floor under
  // V_T²: 2λ0 (√(λ0² + 1e-12) − λ0) ≈ 1e-12.
  EXPECT_NEAR(r[0].a, 0.0, 1.1e-12);
  const double tau = r[0].v[1] / r[0].v[0];
  // Closed form; the 1e-12 floor under V_T² shifts it by 1e-12/λ0² ≈ 5e-10
  // relative: 1e-8 relative covers it.
  const double expected = (8.0 / (3.0 * kPi)) / (4.0 * lambda0 * kOmega);
  EXPECT_NEAR(tau, expected, 1e-8 * expected);
}

struct Stand {
  std::unique_ptr<colibri::Aircraft> ac;
  colibri::OperatingPoint trim;
};

Stand HoverStand(InflowModel model) {
  Stand s;
  s.ac = std::make_unique<colibri::Aircraft>();
  colibri::RigidBodyConfig body;
  body.mass = 10.0;
  body.inertia = Eigen::Matrix3d::Identity();
  body.clamped = true;
  s.ac->Add(std::make_unique<colibri::RigidBody>(body));
  s.ac->Add(std::make_unique<DiskRotor>(Rotor(model)));
  s.ac->Finalize();
  colibri::TrimSpec spec;
  spec.tolerance = 1e-11;
  s.trim = colibri::Trim(*s.ac, spec).op;
  return s;
}

// λ0 of the trimmed stand and the coupled closed form τ = M0/((4λ0 + σa/4)Ω).
double CoupledTau(const Stand& s) {
  const double lambda0 = s.trim.x[s.ac->StateIndex("rotor.v0")] / (kOmega * kRadius);
  const double sigma = 4 * 0.3 / (kPi * kRadius);
  return (8.0 / (3.0 * kPi)) / ((4.0 * lambda0 + sigma * 5.73 / 4.0) * kOmega);
}

TEST(PittPeters, CoupledHoverTimeConstantFromTheLinearModel) {
  const Stand s = HoverStand(InflowModel::kPittPeters);
  const colibri::LinearModel lm = colibri::Linearize(*s.ac, s.trim);
  ASSERT_EQ(lm.states.size(), 3u);  // v0 v1c v1s: the clamped body is algebraic
  const double tau = CoupledTau(s);
  // Hover λ0 ≈ 0.0442 (C_T = (σa/2)(θ0/3 − λ/2) = 2λ²), τ ≈ 0.074 s.
  EXPECT_NEAR(tau, 0.0741, 5e-4);
  // The v0 mode: in hover v0 decouples from the harmonics by symmetry.
  bool found = false;
  for (const colibri::Mode& m : lm.modes) {
    if (m.dominant_states.empty() || m.dominant_states[0] != "rotor.v0") continue;
    found = true;
    // Exact linearization of exact closed-form derivatives (∂C_T/∂λ0 = −σa/4
    // exactly for small-angle uniform inflow; ∂(2λ0V_T)/∂λ0 = 4λ0 up to the
    // 1e-12 floor): 1e-8 relative is rounding plus the floor.
    EXPECT_NEAR(m.eigenvalue.real(), -1.0 / tau, 1e-8 / tau);
    EXPECT_NEAR(m.eigenvalue.imag(), 0.0, 1e-12);
  }
  EXPECT_TRUE(found);
}

TEST(PittPeters, CoupledHoverTimeConstantFromASimulatedStep) {
  Stand s = HoverStand(InflowModel::kPittPeters);
  const double tau = CoupledTau(s);
  // A small collective step (1e-4 rad on 0.12): the response is linear to
  // O(1e-3) relative.
  const double step = 1e-4;
  colibri::InputSignal sig;
  sig.channel = "rotor.theta0";
  sig.amplitude = step;
  sig.start = 0.0;
  colibri::SimulationOptions o;
  o.duration = 3.0 * tau;
  o.output_interval = tau / 20.0;
  o.relative_tolerance = 1e-10;
  o.absolute_tolerance = 1e-10;
  const colibri::TimeHistory th = colibri::Simulate(*s.ac, s.trim, {sig}, o);
  // Final value: re-trim at the stepped collective.
  colibri::OperatingPoint g = s.trim;
  g.p[s.ac->ParamIndex("rotor.theta0")] += step;
  colibri::TrimSpec spec;
  spec.tolerance = 1e-11;
  const colibri::OperatingPoint fin = colibri::Trim(*s.ac, spec, &g).op;
  const int iv = s.ac->StateIndex("rotor.v0");
  const double v_start = s.trim.x[iv], v_end = fin.x[iv];
  const Eigen::VectorXd v = th.Series("rotor.v0");
  // Compare the normalized response with e^{−t/τ} at t = τ, 2τ (samples 20, 40).
  for (int k : {20, 40}) {
    const double frac = (v[k] - v_end) / (v_start - v_end);
    // Nonlinearity O(step/θ0) ≈ 1e-3 of the response, IDA error ≪ that.
    EXPECT_NEAR(frac, std::exp(-th.time[k] / tau), 2e-3) << "t = " << th.time[k];
  }
  // Fitted time constant from the two samples: ln ratio, same 0.2 % tolerance.
  const double f1 = (v[20] - v_end) / (v_start - v_end), f2 = (v[40] - v_end) / (v_start - v_end);
  const double tau_fit = (th.time[40] - th.time[20]) / std::log(f1 / f2);
  EXPECT_NEAR(tau_fit, tau, 2e-3 * tau);
}

// ---------------------------------------------------------------------------
// 2. Steady Pitt–Peters against momentum theory and closed forms.
// ---------------------------------------------------------------------------

TEST(PittPeters, SteadyHoverEqualsUniformMomentumInflow) {
  const DiskRotor pp(Rotor(InflowModel::kPittPeters));
  const DiskRotor un(Rotor(InflowModel::kUniform));
  BlockHarness hp(pp), hu(un);
  SetHover(hp);
  SetHover(hu);
  Solve(hp, pp, 3);
  Solve(hu, un, 1);
  const double tip = kOmega * kRadius;
  // Both satisfy C_T = 2λ0² with the same blade elements: equal to rounding of
  // the two Newton solutions (1e-13 relative).
  const double l_un = hu.State("rotor.lambda_i");
  EXPECT_NEAR(hp.State("rotor.v0") / tip, l_un, 1e-13);
  EXPECT_NEAR(hp.Output("rotor.lambda_i"), l_un, 1e-13);
  // Closed form: 2λ² + (σa/4)λ − (σa/2)θ0/3 = 0.
  const double sa = 4 * 0.3 / (kPi * kRadius) * 5.73;
  const double closed = (-sa / 4 + std::sqrt(sa * sa / 16 + 8 * sa / 2 * 0.12 / 3)) / 4;
  // The 1e-12 floor under V_T² adds 1e-12 to 2λ0V_T, which moves λ by
  // 1e-12/(4λ + σa/4) = 3.5e-12: tolerance 5e-12.
  EXPECT_NEAR(l_un, closed, 5e-12);
  // Axisymmetric hover: no harmonics (rounding of the azimuth sums of C_L, C_M).
  EXPECT_NEAR(hp.State("rotor.v1c"), 0.0, 1e-12);
  EXPECT_NEAR(hp.State("rotor.v1s"), 0.0, 1e-12);
  EXPECT_NEAR(hp.State("rotor.thrust"), hu.State("rotor.thrust"),
              1e-12 * hu.State("rotor.thrust"));
}

TEST(PittPeters, SteadyForwardFlightGivesGlauertAndColemanGradient) {
  // Prescribed C_T, no moments; hub moving forward (−x_H) with μ = 0.2 and
  // descending slightly relative to the shaft (λ_c = −0.02, disk tilted forward).
  const double mu = 0.2, lc = -0.02, ct = 0.006;
  const Eigen::Vector3d l = SteadyPittPeters(-mu, 0.0, lc, ct, 0.0, 0.0);
  const double lam = lc + l[0];
  const double vt = std::sqrt(mu * mu + lam * lam);
  // λ0 row with C_1c = 0 and h = 2kλ0w: (V_T/D)(2(1−X²)λ0 + 2k²X²λ0) = 2V_Tλ0,
  // i.e. Glauert: C_T = 2 λ0 V_T. Newton converges to rounding; the 1e-12
  // floors under V_T² and λ² shift the closed forms by ~1e-12/V_T² ≈ 3e-11
  // relative: tolerance 1e-10 relative.
  EXPECT_NEAR(2.0 * l[0] * vt, ct, 1e-10 * ct);
  // Coleman/Pitt–Peters: λ1c = (15π/32) tan(χ/2) λ0, tan(χ/2) = μ/(V_T + |λ|),
  // with the wind along +x_H (the hub moves along −x_H); λ1s = 0.
  const double x = mu / (vt + std::abs(lam));
  // The floor under λ² in |λ| shifts it by 1e-12/(2|λ|) = 1e-10, i.e. 5e-10
  // relative to V_T + |λ| = 0.205: tolerance 1e-9 relative.
  EXPECT_NEAR(l[1], 15.0 * kPi / 32.0 * x * l[0], 1e-9 * l[1]);
  EXPECT_NEAR(l[2], 0.0, 1e-15);
  // Hand check of the size: λ0 ≈ C_T/(2μ) = 0.015, λ ≈ −0.005, X ≈ 0.2/0.205
  // = 0.975, λ1c/λ0 ≈ (15π/32)·0.975 = 1.436 (χ ≈ 89°: nearly edgewise wake);
  // the estimate of λ0 is good to ~1 %, hence the tolerance.
  EXPECT_NEAR(l[1] / l[0], 1.436, 0.01);
}

TEST(PittPeters, HarmonicForcingInHoverAndAcrossTheWind) {
  // Hover: λ1s = 2 C_1s / V with V = 2λ0 (file comment), C_1s = C_L; λ1c =
  // 2 C_1c / V, C_1c = −C_M.
  const double ct = 0.005, cl = 2e-5, cm = -3e-5;
  const Eigen::Vector3d h = SteadyPittPeters(0.0, 0.0, 0.0, ct, cl, cm);
  const double l0 = std::sqrt(ct / 2.0);
  EXPECT_NEAR(h[0], l0, 1e-9 * l0);  // floor 1e-12 / λ0²: 4e-10 relative
  EXPECT_NEAR(h[2], 2.0 * cl / (2.0 * l0), 1e-9 * std::abs(h[2]));
  EXPECT_NEAR(h[1], 2.0 * (-cm) / (2.0 * l0), 1e-9 * std::abs(h[1]));
  // Forward flight, wind along x_H: across the wind L̃_ss = 2(1 + X²), so the
  // steady λ1s = 2(1 + X²) C_1s / V, V = (μ² + λ(λ + λ0))/V_T.
  const double mu = 0.15;
  const Eigen::Vector3d f = SteadyPittPeters(-mu, 0.0, 0.0, ct, cl, 0.0);
  const double lam = f[0], vt = std::sqrt(mu * mu + lam * lam);
  const double vv = (mu * mu + lam * (lam + f[0])) / vt;
  const double x = mu / (vt + std::abs(lam));
  EXPECT_NEAR(f[2], 2.0 * (1.0 + x * x) * cl / vv, 1e-12);
}

TEST(PittPeters, SideslipRotatesTheHarmonics) {
  // The same airspeed from a direction rotated by β in the hub plane: the
  // harmonic vector (λ1c, λ1s) rotates by β and λ0 is unchanged (M, L isotropic
  // apart from the wind direction). Tolerance: Newton to 1e-14.
  const double mu = 0.12, lc = 0.01, ct = 0.005, beta = 0.7;
  const Eigen::Vector3d a = SteadyPittPeters(-mu, 0.0, lc, ct, 0.0, 0.0);
  const Eigen::Vector3d b =
      SteadyPittPeters(-mu * std::cos(beta), -mu * std::sin(beta), lc, ct, 0.0, 0.0);
  EXPECT_NEAR(b[0], a[0], 1e-14);
  EXPECT_NEAR(b[1], a[1] * std::cos(beta), 1e-14);
  EXPECT_NEAR(b[2], a[1] * std::sin(beta), 1e-14);
  EXPECT_GT(std::abs(b[2]), 0.2 * std::abs(a[1]));  // a real rotation, not zero
}

TEST(PittPeters, CwRotorStatesMirrorWithItsHubFrame) {
  // A cw rotor in flight (u, v) is the mirror image of a ccw rotor in (u, −v):
  // its hub-frame states are identical (rotor_common.hpp mirror rule; the cw
  // v1s is "more inflow on the −y_L side"). Forward flight with sideslip and a
  // lateral cyclic, so that every harmonic is nonzero.
  auto solve = [](RotationSense sense, double v) {
    DiskRotorConfig c = Rotor(InflowModel::kPittPeters);
    c.sense = sense;
    c.theta1s = -0.02;
    c.small_angle = false;
    auto rotor = std::make_unique<DiskRotor>(c);
    BlockHarness h(*rotor);
    SetHover(h);
    h.SetRef("body.u", 20.0);
    h.SetRef("body.v", v);
    h.SetRef("body.w", 1.0);
    Solve(h, *rotor, 3);
    return Eigen::Vector3d(h.State("rotor.v0"), h.State("rotor.v1c"), h.State("rotor.v1s"));
  };
  const Eigen::Vector3d ccw = solve(RotationSense::kCcw, -6.0);
  const Eigen::Vector3d cw = solve(RotationSense::kCw, 6.0);
  const Eigen::Vector3d ccw_other = solve(RotationSense::kCcw, 6.0);
  // Exactly mirrored arithmetic: rounding only (states ~ 1–10 m/s).
  EXPECT_NEAR((cw - ccw).lpNorm<Eigen::Infinity>(), 0.0, 1e-12);
  // Not trivially so: the same rotor in the other sideslip differs in v1s.
  EXPECT_GT(std::abs(ccw_other[2] - ccw[2]), 0.1);
  EXPECT_GT(std::abs(ccw[1]), 1.0);  // a fore–aft gradient of metres per second
}

// ---------------------------------------------------------------------------
// 3. Exact Jacobians vs central finite differences (criterion as in
//    disk_rotor_test.cpp: 1e-7 × row scale for a relative step of 1e-6).
// ---------------------------------------------------------------------------

void ExpectJacobianMatchesFd(BlockHarness& h, const DiskRotor& rotor) {
  const Eigen::MatrixXd j = h.Jacobian();
  const Eigen::MatrixXd fd = h.FiniteDifferenceJacobian(1e-6);
  for (int i = 0; i < j.rows(); ++i) {
    const double scale = std::max(1.0, j.row(i).lpNorm<Eigen::Infinity>());
    for (int c = 0; c < j.cols(); ++c)
      EXPECT_NEAR(j(i, c), fd(i, c), 1e-7 * scale)
          << "row " << rotor.states()[i].name << " column " << c;
  }
}

void SetGeneric(BlockHarness& h) {
  SetHover(h);
  h.SetRef("body.u", 18.0);
  h.SetRef("body.v", -4.0);
  h.SetRef("body.w", 2.5);
  h.SetRef("body.p", 0.3);
  h.SetRef("body.q", -0.2);
  h.SetRef("body.r", 0.25);
  h.SetRef("body.phi", 0.1);
  h.SetRef("body.z", -500.0);
  h.environment().wind_ned = Eigen::Vector3d(3.0, -2.0, 0.5);
}

TEST(PittPeters, JacobianMatchesFiniteDifferences) {
  DiskRotorConfig c = Rotor(InflowModel::kPittPeters);
  c.small_angle = false;
  c.drag2 = 0.5;
  c.theta1c = 0.01;
  const DiskRotor rotor(c);
  BlockHarness h(rotor);
  SetGeneric(h);
  h.SetState("rotor.v0", 9.0);
  h.SetState("rotor.v1c", 3.0);
  h.SetState("rotor.v1s", -1.5);
  h.SetStateDot("rotor.v0", 20.0);
  h.SetStateDot("rotor.v1c", -5.0);
  h.SetStateDot("rotor.v1s", 4.0);
  ExpectJacobianMatchesFd(h, rotor);
}

TEST(Coaxial, JacobianMatchesFiniteDifferencesForBothInflowModels) {
  for (InflowModel model : {InflowModel::kUniform, InflowModel::kPittPeters}) {
    DiskRotorConfig c = Rotor(model);
    c.small_angle = false;
    c.inflow.coaxial.partner = "lower";
    c.inflow.coaxial.upper = true;
    c.inflow.coaxial.spacing = 0.3;
    const DiskRotor rotor(c);
    BlockHarness h(rotor);
    SetGeneric(h);
    h.SetRef("body.u", 3.0);  // slow: wake overlap 0 < f < 1 (d = s μ/|λ| < 2)
    h.SetRef("lower.v0", 8.0);
    h.SetState("rotor.v0", 9.0);
    if (model == InflowModel::kUniform) h.SetState("rotor.lambda_i", 0.045);
    ExpectJacobianMatchesFd(h, rotor);
    // The partner reference is live: its column is nonzero.
    const Eigen::MatrixXd j = h.Jacobian();
    const int col = 2 * rotor.num_states() + rotor.num_params() + h.RefIndex("lower.v0");
    EXPECT_GT(std::abs(j(0, col)), 1e-4) << "model " << static_cast<int>(model);
  }
}

// ---------------------------------------------------------------------------
// Coaxial coefficients (inflow.hpp).
// ---------------------------------------------------------------------------

TEST(Coaxial, UpstreamFluxFractionOfAnActuatorDisk) {
  // s = 0: the flux through the disk itself is πR² v (continuity), δ = 1; the
  // ring-flux quadrature of the vortex cylinder must reproduce it. 200-point
  // Gauss rule after the substitution: 1e-5.
  EXPECT_NEAR(inflow::UpstreamFluxFraction(0.0), 1.0, 1e-5);
  // Far upstream the disk acts as a point sink of strength 2πR²v (on-axis
  // velocity v(1 − s/√(1+s²)) ≈ v/(2s²)), whose flux through a disk of radius R
  // at distance s is 2πR²v · (1 − cos θ)/2 ≈ πR²v/(2s²): δ ≈ 1/(2s²), with
  // relative corrections O(1/s²) = 0.25 % at s = 20: tolerance 1 %.
  EXPECT_NEAR(inflow::UpstreamFluxFraction(20.0), 1.0 / 800.0, 0.01 / 800.0);
  // Monotone decrease between (Harrington's 0.186 R lies between these).
  const double d = inflow::UpstreamFluxFraction(0.186);
  EXPECT_LT(d, 1.0);
  EXPECT_GT(d, inflow::UpstreamFluxFraction(0.5));
  // Below the on-axis value 1 − s/√(1+s²) = 0.817: the induced velocity off axis
  // is smaller upstream of the disk.
  EXPECT_LT(d, 1.0 - 0.186 / std::sqrt(1.0 + 0.186 * 0.186));
}

TEST(Coaxial, DefaultCoefficients) {
  colibri::CoaxialConfig lower;
  lower.partner = "u";
  lower.spacing = 0.186;
  // Lower rotor: continuity, δ = 1 at any spacing.
  EXPECT_EQ(inflow::CoaxialCoefficient(lower), 1.0);
  colibri::CoaxialConfig upper = lower;
  upper.upper = true;
  EXPECT_EQ(inflow::CoaxialCoefficient(upper), inflow::UpstreamFluxFraction(0.186));
  upper.coefficient = 0.3;  // explicit wins
  EXPECT_EQ(inflow::CoaxialCoefficient(upper), 0.3);
}

TEST(Coaxial, ConfigErrors) {
  DiskRotorConfig c = Rotor(InflowModel::kUniform);
  c.inflow.coaxial.partner = "rotor";
  COLIBRI_EXPECT_THROW_WITH(DiskRotor{c}, ConfigError, "cannot be its own coaxial partner");
  c.inflow.coaxial.partner = "lower";
  COLIBRI_EXPECT_THROW_WITH(DiskRotor{c}, ConfigError, "needs a spacing > 0");
  c.inflow.coaxial.coefficient = 1.5;
  COLIBRI_EXPECT_THROW_WITH(DiskRotor{c}, ConfigError, "must be in [0, 1]");
}

TEST(Coaxial, UniformRotorOfAPairOwnsItsDimensionalV0) {
  DiskRotorConfig c = Rotor(InflowModel::kUniform);
  c.inflow.coaxial.partner = "lower";
  c.inflow.coaxial.upper = true;
  c.inflow.coaxial.spacing = 0.2;
  const DiskRotor rotor(c);
  ASSERT_EQ(rotor.num_inflow_states(), 2);
  EXPECT_EQ(rotor.states()[1].name, "rotor.v0");
  BlockHarness h(rotor);
  SetHover(h);
  h.SetRef("lower.v0", 5.0);
  Solve(h, rotor, 2);
  // v0 = λ_i ΩR (its own row), to rounding.
  EXPECT_NEAR(h.State("rotor.v0"), h.State("rotor.lambda_i") * kOmega * kRadius, 1e-12);
}

// ---------------------------------------------------------------------------
// 4. The individual-blade rotor (BladeElementRotor) with the same inflow models.
// ---------------------------------------------------------------------------

using colibri::BladeElementRotor;
using colibri::BladeElementRotorConfig;
using colibri::FlapModel;

// Rotor()'s geometry as individual rigid blades: 4 blades, R = 5 m, c = 0.3 m,
// θ0 = 0.12, untwisted, no cutout, small-angle linear sections. In hover with
// uniform v0 every blade element sees U_T = ΩrR, U_P = v0, so
// T = Nb ∫ ½ρca(θ(ΩrR)² − v0 ΩrR) R dr (a polynomial of degree 2 in r: the
// 12-point Gauss rule is exact) = the disk's, and ∂C_T/∂λ0 = −σa/4 exactly.
BladeElementRotorConfig BladeRotor(InflowModel model) {
  BladeElementRotorConfig c;
  c.name = "rotor";
  c.speed = SpeedSource::Constant(kOmega);
  c.num_blades = 4;
  c.radius = kRadius;
  c.chord = 0.3;
  c.theta0 = 0.12;
  c.lift_slope = 5.73;
  c.drag0 = 0.01;
  c.small_angle = true;
  c.flap = FlapModel::kRigid;
  c.body_accelerations = false;
  c.inflow.model = model;
  return c;
}

// Newton on the inflow rows (unknowns the inflow states, ẋ as set), then the
// explicit load rows set from their residuals (BE rotor, at its current ψ).
void SolveBlades(BlockHarness& h, const BladeElementRotor& rotor) {
  const int ns = rotor.num_states(), i0 = rotor.lambda_index(), k = rotor.num_inflow_states();
  std::vector<double>& z = h.local();
  for (int it = 0; it < 60; ++it) {
    const Eigen::VectorXd r = h.Residual();
    const Eigen::MatrixXd j = h.Jacobian();
    const Eigen::VectorXd dx = -j.block(i0, ns + i0, k, k).partialPivLu().solve(r.segment(i0, k));
    for (int i = 0; i < k; ++i) z[ns + i0 + i] += dx[i];
    if (dx.lpNorm<Eigen::Infinity>() < 1e-15) break;
  }
  const Eigen::VectorXd r = h.Residual();
  for (int i = rotor.thrust_index(); i < ns; ++i) z[ns + i] -= r[i];
  ASSERT_LT(h.Residual().segment(i0, k).lpNorm<Eigen::Infinity>(), 1e-14);
}

TEST(BladeElementPittPeters, DeclaresTheDiskRotorsInflowStates) {
  const BladeElementRotor pp(BladeRotor(InflowModel::kPittPeters));
  ASSERT_EQ(pp.num_inflow_states(), 3);
  const char* names[] = {"rotor.v0", "rotor.v1c", "rotor.v1s"};
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(pp.states()[pp.lambda_index() + k].name, names[k]);
    EXPECT_EQ(pp.states()[pp.lambda_index() + k].kind, colibri::StateKind::kDifferential);
    // Rotor states of the rotor's clock (periodic in psi, not blade states):
    // the periodic trim and linearization expand them in harmonics of psi.
    EXPECT_EQ(pp.states()[pp.lambda_index() + k].clock, "rotor.psi");
    EXPECT_EQ(pp.states()[pp.lambda_index() + k].blade, -1);
  }
  BladeElementRotorConfig c = BladeRotor(InflowModel::kUniform);
  c.inflow.coaxial.partner = "lower";
  c.inflow.coaxial.upper = true;
  c.inflow.coaxial.spacing = 0.2;
  const BladeElementRotor un(c);
  ASSERT_EQ(un.num_inflow_states(), 2);
  EXPECT_EQ(un.states()[un.lambda_index()].name, "rotor.lambda_i");
  EXPECT_EQ(un.states()[un.lambda_index() + 1].name, "rotor.v0");
  EXPECT_EQ(un.states()[un.lambda_index() + 1].kind, colibri::StateKind::kAlgebraic);
  // Same δ as the disk rotor's (the same function of the same spacing).
  EXPECT_EQ(un.coaxial_coefficient(), inflow::UpstreamFluxFraction(0.2));
}

TEST(BladeElementPittPeters, HoverTimeConstantsFromTheBlockJacobian) {
  // Steady hover, then the λ0 row r0 = M0 (R/(ΩR)²) v̇0 + 2λ0V_T − κC_T(v0):
  //  - inflow alone (prescribed thrust): τ = (∂r0/∂v̇0)/(∂r0/∂v0 + ∂C_T/∂v0)
  //    = M0/(4λ0Ω); ∂C_T/∂v0 from the thrust row, −∂r_T/∂v0 / (ρπR²(ΩR)²);
  //  - coupled with the blade-element thrust: τ = (∂r0/∂v̇0)/(∂r0/∂v0)
  //    = M0/((4λ0 + σa/4)Ω).
  // In hover the four equally spaced blades' loads do not depend on ψ (axial
  // symmetry), so the instantaneous and revolution-averaged constants agree.
  const BladeElementRotor rotor(BladeRotor(InflowModel::kPittPeters));
  BlockHarness h(rotor);
  SetHover(h);
  h.SetState("rotor.psi", 0.3);
  SolveBlades(h, rotor);
  const double tip = kOmega * kRadius;
  const double lambda0 = h.State("rotor.v0") / tip;
  const Eigen::MatrixXd j = h.Jacobian();
  const int ns = rotor.num_states(), i0 = rotor.lambda_index(), it = rotor.thrust_index();
  // ρπR²(ΩR)² from the block's own C_T output (the ISA density at z = 0).
  const double area_ref = h.State("rotor.thrust") / h.Output("rotor.ct");
  const double dct = -j(it, ns + i0) / area_ref;  // ∂C_T/∂v0 [1/(m/s)]
  const double sigma = 4 * 0.3 / (kPi * kRadius);
  // ∂C_T/∂v0 = −σa/(4ΩR) exactly (BladeRotor comment): rounding, 1e-12 relative.
  EXPECT_NEAR(dct, -sigma * 5.73 / (4.0 * tip), 1e-12 * sigma * 5.73 / (4.0 * tip));
  const double tau_alone = j(i0, i0) / (j(i0, ns + i0) + dct);
  const double tau_coupled = j(i0, i0) / j(i0, ns + i0);
  // Closed forms; the 1e-12 floor under V_T² shifts 4λ0 by 1e-12/λ0² relative
  // (5e-10): 1e-8 relative.
  const double m0 = 8.0 / (3.0 * kPi);
  EXPECT_NEAR(tau_alone, m0 / (4.0 * lambda0 * kOmega), 1e-8 * tau_alone);
  EXPECT_NEAR(tau_coupled, m0 / ((4.0 * lambda0 + sigma * 5.73 / 4.0) * kOmega),
              1e-8 * tau_coupled);
  // Hand check: λ0 = 0.0442 (the disk's hover, same blade elements), so
  // τ_alone = 0.849/(4·0.0442·40) = 0.120 s, τ_coupled = 0.0741 s (disk test).
  EXPECT_NEAR(tau_alone, 0.120, 1e-3);
  EXPECT_NEAR(tau_coupled, 0.0741, 5e-4);
}

TEST(BladeElementPittPeters, SteadyHoverEqualsUniformInflowAndTheDiskRotor) {
  const BladeElementRotor pp(BladeRotor(InflowModel::kPittPeters));
  const BladeElementRotor un(BladeRotor(InflowModel::kUniform));
  const DiskRotor disk(Rotor(InflowModel::kPittPeters));
  BlockHarness hp(pp), hu(un), hd(disk);
  SetHover(hp);
  SetHover(hu);
  SetHover(hd);
  hp.SetState("rotor.psi", 0.7);
  hu.SetState("rotor.psi", 0.7);
  SolveBlades(hp, pp);
  SolveBlades(hu, un);
  Solve(hd, disk, 3);
  const double tip = kOmega * kRadius;
  // C_T = 2λ0² from the same blade elements in both models: rounding of the two
  // Newton solutions (1e-13 absolute on λ ≈ 0.044).
  const double l_un = hu.State("rotor.lambda_i");
  EXPECT_NEAR(hp.State("rotor.v0") / tip, l_un, 1e-13);
  EXPECT_NEAR(hp.Output("rotor.lambda_i"), l_un, 1e-13);
  // Axisymmetric hover: no harmonics (rounding of the blade sums of C_L, C_M).
  EXPECT_NEAR(hp.State("rotor.v1c"), 0.0, 1e-12);
  EXPECT_NEAR(hp.State("rotor.v1s"), 0.0, 1e-12);
  // And the disk rotor's Pitt–Peters hover: the same integrals (Gauss-exact
  // in r, ψ-independent), rounding.
  EXPECT_NEAR(hp.State("rotor.v0"), hd.State("rotor.v0"), 1e-12 * tip);
  EXPECT_NEAR(hp.State("rotor.thrust"), hd.State("rotor.thrust"),
              1e-12 * hd.State("rotor.thrust"));
  // The induced-power factor κ scales the forcing of either model alike:
  // steady Pitt–Peters with κ = 1.15 is the uniform row 2λV_T = κC_T.
  BladeElementRotorConfig cp = BladeRotor(InflowModel::kPittPeters), cu = BladeRotor(InflowModel::kUniform);
  cp.induced_power_factor = cu.induced_power_factor = 1.15;
  const BladeElementRotor ppk(cp), unk(cu);
  BlockHarness hpk(ppk), huk(unk);
  SetHover(hpk);
  SetHover(huk);
  SolveBlades(hpk, ppk);
  SolveBlades(huk, unk);
  EXPECT_NEAR(hpk.State("rotor.v0") / tip, huk.State("rotor.lambda_i"), 1e-13);
  EXPECT_GT(huk.State("rotor.lambda_i"), l_un * 1.02);  // κ did raise the inflow
}

// A clamped stand (test stand) with one rotor, trimmed (periodic trim for the
// blade-element rotor: its clock makes the aircraft periodic).
struct BladeStand {
  std::unique_ptr<colibri::Aircraft> ac;
  colibri::OperatingPoint trim;
};

colibri::TrimSpec StandTrimSpec() {
  colibri::TrimSpec spec;
  spec.tolerance = 1e-11;
  return spec;
}

template <typename Config>
std::unique_ptr<colibri::Aircraft> StandWith(std::vector<Config> rotors,
                                             Eigen::Vector3d wind = Eigen::Vector3d::Zero()) {
  auto ac = std::make_unique<colibri::Aircraft>();
  colibri::RigidBodyConfig body;
  body.mass = 10.0;
  body.inertia = Eigen::Matrix3d::Identity();
  body.clamped = true;
  for (const Config& c : rotors) body.load_sources.push_back(c.name);
  ac->Add(std::make_unique<colibri::RigidBody>(body));
  for (const Config& c : rotors) {
    if constexpr (std::is_same_v<Config, DiskRotorConfig>)
      ac->Add(std::make_unique<DiskRotor>(c));
    else
      ac->Add(std::make_unique<BladeElementRotor>(c));
  }
  ac->environment().wind_ned = wind;
  ac->Finalize();
  return ac;
}

BladeStand BladeHoverStand() {
  BladeStand s;
  s.ac = StandWith<BladeElementRotorConfig>({BladeRotor(InflowModel::kPittPeters)});
  s.trim = colibri::Trim(*s.ac, StandTrimSpec()).op;
  return s;
}

double BladeCoupledTau(const BladeStand& s) {
  const double lambda0 = s.trim.x[s.ac->StateIndex("rotor.v0")] / (kOmega * kRadius);
  const double sigma = 4 * 0.3 / (kPi * kRadius);
  return (8.0 / (3.0 * kPi)) / ((4.0 * lambda0 + sigma * 5.73 / 4.0) * kOmega);
}

TEST(BladeElementPittPeters, CoupledHoverTimeConstantFromThePeriodicLinearization) {
  const BladeStand s = BladeHoverStand();
  const double tau = BladeCoupledTau(s);
  EXPECT_NEAR(tau, 0.0741, 5e-4);  // as the disk rotor's (same λ0: previous test)
  const colibri::LinearModel lm = colibri::Linearize(*s.ac, s.trim);
  // ψ (δψ̇ = δΩ, a zero eigenvalue) and the 2H + 1 = 9 harmonics of each of
  // v0 v1c v1s (rotor states, default H = 4); no blade states (rigid). In
  // hover the rows are ψ-independent, so the mean v0.h0 decouples from the
  // harmonics (whose modes are the same shifted by inΩ).
  ASSERT_EQ(lm.states.size(), 1u + 3u * 9u);
  bool found = false;
  for (const colibri::Mode& m : lm.modes) {
    if (m.dominant_states.empty() || m.dominant_states[0] != "rotor.v0.h0") continue;
    found = true;
    // The averaged rows equal the instantaneous ones in hover (ψ-independent
    // loads), whose exact derivatives give the closed form: 1e-8 relative
    // (rounding and the 1e-12 floor, as for the disk).
    EXPECT_NEAR(m.eigenvalue.real(), -1.0 / tau, 1e-8 / tau);
    EXPECT_NEAR(m.eigenvalue.imag(), 0.0, 1e-12);
  }
  EXPECT_TRUE(found);
}

TEST(BladeElementPittPeters, CoupledHoverTimeConstantFromASimulatedStep) {
  // colibri::Simulate from the periodic trim, collective step 1e-4 rad on 0.12.
  BladeStand s = BladeHoverStand();
  const double tau = BladeCoupledTau(s);
  const double step = 1e-4;
  colibri::InputSignal sig;
  sig.channel = "rotor.theta0";
  sig.amplitude = step;
  sig.start = 0.0;
  colibri::SimulationOptions o;
  o.duration = 2.0 * tau;
  o.output_interval = tau / 20.0;
  o.relative_tolerance = 1e-10;
  o.absolute_tolerance = 1e-10;
  const colibri::TimeHistory th = colibri::Simulate(*s.ac, s.trim, {sig}, o);
  colibri::OperatingPoint g = s.trim;
  g.p[s.ac->ParamIndex("rotor.theta0")] += step;
  const colibri::OperatingPoint fin = colibri::Trim(*s.ac, StandTrimSpec(), &g).op;
  const int iv = s.ac->StateIndex("rotor.v0");
  const double v_start = s.trim.x[iv], v_end = fin.x[iv];
  const Eigen::VectorXd v = th.Series("rotor.v0");
  // Normalized response against e^{−t/τ} at t = τ, 2τ (samples 20, 40): the
  // nonlinearity is O(step/θ0) ≈ 1e-3 of the response (as for the disk).
  for (int k : {20, 40}) {
    const double frac = (v[k] - v_end) / (v_start - v_end);
    EXPECT_NEAR(frac, std::exp(-th.time[k] / tau), 2e-3) << "t = " << th.time[k];
  }
  const double f1 = (v[20] - v_end) / (v_start - v_end), f2 = (v[40] - v_end) / (v_start - v_end);
  const double tau_fit = (th.time[40] - th.time[20]) / std::log(f1 / f2);
  EXPECT_NEAR(tau_fit, tau, 2e-3 * tau);
}

// Blade rotor for forward flight: Rotor()'s geometry with cyclic pitch, so that
// every harmonic of the inflow is forced, and a root cutout of 0.2 R: the
// reverse-flow circle r < μ |sin ψ| (μ = 0.15 below) then lies inside the
// cutout, U_T > 0 at every station, and the small-angle loads stay the
// trigonometric polynomials that the test below relies on (with reverse flow
// they carry |U_T|, which is not one).
BladeElementRotorConfig ForwardBladeRotor(InflowModel model) {
  BladeElementRotorConfig c = BladeRotor(model);
  c.theta1s = -0.04;
  c.theta1c = 0.015;
  c.root_cutout = 0.2;
  return c;
}
DiskRotorConfig ForwardDiskRotor(InflowModel model) {
  DiskRotorConfig c = Rotor(model);
  c.theta1s = -0.04;
  c.theta1c = 0.015;
  c.root_cutout = 0.2;
  return c;
}

TEST(BladeElementPittPeters, AgreesWithTheDiskRotorInForwardFlight) {
  // Clamped stands in a 30 m/s wind from ahead (μ = 0.15) and 1 m/s from
  // below, both rotors trimmed with Pitt–Peters inflow (the blade rotor by the
  // periodic trim: its inflow states constant, its rows revolution-averaged).
  // The small-angle blade loads are trigonometric polynomials in ψ of degree
  // ≤ 4 (θ, U_T, U_P and the inflow harmonics of degree 1, the moments one
  // more): the disk's 24 azimuths and the trim's 24 samples × 4 blades
  // integrate them exactly, so both solve the same equations: agreement to
  // the trim tolerance (1e-11 on rows scaled by 0.01: 1e-12 relative on C_T
  // ~ 5e-3; states to 1e-9 m/s) — provided the blade rotor's inflow, which
  // the periodic trim expands in harmonics of ψ, is constant: the four blades
  // force it only at 4/rev multiples, so with H = 3 harmonics its harmonics
  // 1-3 vanish and it is the disk's constant inflow.
  const Eigen::Vector3d wind(-30.0, 0.0, -1.0);
  auto be = StandWith<BladeElementRotorConfig>({ForwardBladeRotor(InflowModel::kPittPeters)}, wind);
  auto dk = StandWith<DiskRotorConfig>({ForwardDiskRotor(InflowModel::kPittPeters)}, wind);
  colibri::TrimSpec h3 = StandTrimSpec();
  h3.periodic.harmonics = 3;
  const colibri::TrimResult bt = colibri::Trim(*be, h3);
  const colibri::OperatingPoint b = bt.op;
  const colibri::OperatingPoint d = colibri::Trim(*dk, StandTrimSpec()).op;
  // The blade rotor's inflow is expanded in harmonics of ψ: its mean is the
  // constant harmonic (b.x holds the orbit at ψ0).
  auto mean_of = [&](const std::string& n) {
    for (size_t k = 0; k < bt.unknown_names.size(); ++k)
      if (bt.unknown_names[k] == n + ".h0") return bt.unknowns[static_cast<long>(k)];
    ADD_FAILURE() << "no unknown " << n << ".h0";
    return 0.0;
  };
  for (const char* n : {"rotor.v0", "rotor.v1c", "rotor.v1s"})
    EXPECT_NEAR(mean_of(n), d.x[dk->StateIndex(n)], 1e-9) << n;
  const double t = d.x[dk->StateIndex("rotor.thrust")];
  EXPECT_NEAR(b.x[be->StateIndex("rotor.thrust")], t, 1e-9 * t);
  // Not a trivial case: a fore–aft gradient (Coleman) of metres per second.
  EXPECT_GT(std::abs(d.x[dk->StateIndex("rotor.v1c")]), 1.0);
  EXPECT_GT(std::abs(d.x[dk->StateIndex("rotor.v1s")]), 0.05);
  // At the default H = 4 the inflow carries its 4/rev ripple (half-amplitude
  // ε ≈ 3e-5 m/s, measured below in time marching), whose products with the
  // blade loads' 4/rev sensitivities shift the means away from the disk's by
  // ε times their relative 4/rev content, which is below 1: bound 3e-5 m/s,
  // the ripple itself (measured shifts 1.4e-9 to 1.7e-8 m/s).
  const colibri::TrimResult b4 = colibri::Trim(*be, StandTrimSpec());
  for (const char* n : {"rotor.v0", "rotor.v1c", "rotor.v1s"})
    for (size_t k = 0; k < b4.unknown_names.size(); ++k)
      if (b4.unknown_names[k] == std::string(n) + ".h0") {
        EXPECT_NEAR(b4.unknowns[static_cast<long>(k)], d.x[dk->StateIndex(n)], 3e-5) << n;
      }

  // Marching the blade rotor from its trim: the inflow states ripple at 4/rev
  // about the trim, the Pitt–Peters lag filtering the instantaneous blade
  // loads. Over the third revolution the mean of v0 stays at the trim (the
  // mean departs only at second order in the ripple).
  colibri::SimulationOptions o;
  o.duration = 3.0 * 2.0 * kPi / kOmega;
  o.output_interval = (2.0 * kPi / kOmega) / 48.0;
  o.relative_tolerance = 1e-9;
  o.absolute_tolerance = 1e-9;
  const colibri::TimeHistory th = colibri::Simulate(*be, b, {}, o);
  const Eigen::VectorXd v0 = th.Series("rotor.v0");
  const long n = v0.size();
  const Eigen::VectorXd last = v0.segment(n - 49, 48);  // the third revolution (48 samples)
  const double mean = last.mean();
  const double ripple = 0.5 * (last.maxCoeff() - last.minCoeff());
  const double v_trim = mean_of("rotor.v0");
  std::printf("v0 trim %.9f, third-revolution mean %.9f (diff %.2e), ripple half-amplitude %.3e m/s\n",
              v_trim, mean, mean - v_trim, ripple);
  // There is a 4/rev ripple (the instantaneous blade loads in forward flight;
  // measured 2.5e-4 m/s), but the apparent mass filters it: a forcing at 4Ω
  // meets the λ0 row's M0·4 ≈ 3.4 against 2V_T + σa/4 ≈ 0.4 quasi-statically,
  // so the ripple of v0 is ~ 10 times below the quasi-static one. Bound: below
  // 1e-3 m/s (2e-4 of v0 ≈ 4.5 m/s), and above 1e-5 m/s (it is not absent).
  EXPECT_GT(ripple, 1e-5);
  EXPECT_LT(ripple, 1e-3);
  // The mean over a revolution is the trim's state: it departs at second order
  // in the ripple (ripple²/v0 ~ 1e-8 m/s); IDA at 1e-9 relative over ~500
  // steps adds at most ~2e-6 m/s (measured difference 3.7e-7 m/s): 2e-6 m/s.
  EXPECT_NEAR(mean, v_trim, 2e-6);
}

TEST(BladeElementCoaxial, PairOfBladeRotorsTrimsWithTheModelsInterference) {
  // Two identical counter-rotating rigid rotors on one shaft, hub spacing
  // 0.3 R, hover on a clamped stand, uniform inflow. Lower rotor: v_int = v0_u
  // (δ = 1); upper: v_int = δ_ul(0.3) v0_l. The thrusts follow the momentum
  // rows C_T = 2λ0(λ0 + λ_int), and the lower rotor (in the upper one's wake)
  // has the larger total inflow and the smaller thrust.
  const double s = 0.3;
  auto pair = [&](InflowModel model, bool mix_disk) {
    BladeElementRotorConfig up = BladeRotor(model), lo = BladeRotor(model);
    up.name = "upper";
    lo.name = "lower";
    lo.sense = RotationSense::kCw;
    up.position = Eigen::Vector3d(0, 0, -1.0);
    lo.position = Eigen::Vector3d(0, 0, -1.0 + s * kRadius);
    up.inflow.coaxial = {"lower", true, s, -1.0};
    lo.inflow.coaxial = {"upper", false, s, -1.0};
    auto ac = std::make_unique<colibri::Aircraft>();
    colibri::RigidBodyConfig body;
    body.mass = 10.0;
    body.inertia = Eigen::Matrix3d::Identity();
    body.clamped = true;
    body.load_sources = {"upper", "lower"};
    ac->Add(std::make_unique<colibri::RigidBody>(body));
    ac->Add(std::make_unique<BladeElementRotor>(up));
    if (mix_disk) {
      DiskRotorConfig d = Rotor(model);
      d.name = "lower";
      d.sense = lo.sense;
      d.position = lo.position;
      d.inflow.coaxial = lo.inflow.coaxial;
      ac->Add(std::make_unique<DiskRotor>(d));
    } else {
      ac->Add(std::make_unique<BladeElementRotor>(lo));
    }
    ac->Finalize();
    return ac;
  };
  const double tip = kOmega * kRadius;
  const double delta_ul = inflow::UpstreamFluxFraction(s);
  auto ac = pair(InflowModel::kUniform, false);
  const colibri::OperatingPoint op = colibri::Trim(*ac, StandTrimSpec()).op;
  auto x = [&](const colibri::Aircraft& a, const colibri::OperatingPoint& p, const std::string& n) {
    return p.x[a.StateIndex(n)];
  };
  const double lu = x(*ac, op, "upper.lambda_i"), ll = x(*ac, op, "lower.lambda_i");
  // Each rotor's own v0 = λ_i ΩR (its algebraic row): trim tolerance.
  EXPECT_NEAR(x(*ac, op, "upper.v0"), lu * tip, 1e-9);
  EXPECT_NEAR(x(*ac, op, "lower.v0"), ll * tip, 1e-9);
  // ρπR²(ΩR)² with the stand's ISA density at z = 0 (1.225 kg/m³ to 1e-8).
  const double area_ref = colibri::Environment().Density(0.0) * kPi * kRadius * kRadius * tip * tip;
  const double ct_u = x(*ac, op, "upper.thrust") / area_ref, ct_l = x(*ac, op, "lower.thrust") / area_ref;
  // Momentum rows with the interference (hover: V_T = λ): trim tolerance 1e-11
  // on rows scaled by 0.01, i.e. 1e-13 absolute on C_T ~ 4e-3.
  EXPECT_NEAR(ct_l, 2.0 * ll * (ll + lu), 1e-12);
  EXPECT_NEAR(ct_u, 2.0 * lu * (lu + delta_ul * ll), 1e-12);
  // Blade-element thrust at the total inflow: C_T = (σa/2)(θ0/3 − λ/2) (exact,
  // BladeRotor comment), so the lower rotor's larger total inflow
  // λ_l = λ0_l + λ0_u against λ_u = λ0_u + δ_ul λ0_l (δ_ul < 1) costs thrust.
  const double sa = 4 * 0.3 / (kPi * kRadius) * 5.73;
  EXPECT_NEAR(ct_l, sa / 2.0 * (0.12 / 3.0 - (ll + lu) / 2.0), 1e-12);
  EXPECT_NEAR(ct_u, sa / 2.0 * (0.12 / 3.0 - (lu + delta_ul * ll) / 2.0), 1e-12);
  EXPECT_GT(ll + lu, lu + delta_ul * ll);
  EXPECT_LT(ct_l, ct_u);
  // Hand check of δ_ul(0.3) (inflow_test's flux fraction): between 0 and the
  // on-axis value 1 − 0.3/√1.09 = 0.713.
  EXPECT_GT(delta_ul, 0.3);
  EXPECT_LT(delta_ul, 0.713);

  // The same pair with the lower rotor a DiskRotor: hover loads are
  // ψ-independent and Gauss-exact in both models, so the mixed pair trims to
  // the same states (trim tolerance: 1e-10 on λ ~ 0.04).
  auto mixed = pair(InflowModel::kUniform, true);
  const colibri::OperatingPoint om = colibri::Trim(*mixed, StandTrimSpec()).op;
  EXPECT_NEAR(x(*mixed, om, "upper.lambda_i"), lu, 1e-10);
  EXPECT_NEAR(x(*mixed, om, "lower.lambda_i"), ll, 1e-10);

  // Pitt–Peters pair: steady states are the same momentum solution
  // (steady hover Pitt–Peters = uniform inflow, also with the interference).
  auto pp = pair(InflowModel::kPittPeters, false);
  const colibri::OperatingPoint op2 = colibri::Trim(*pp, StandTrimSpec()).op;
  EXPECT_NEAR(x(*pp, op2, "upper.v0"), lu * tip, 1e-8);
  EXPECT_NEAR(x(*pp, op2, "lower.v0"), ll * tip, 1e-8);
}

TEST(BladeElementPittPeters, JacobianMatchesFiniteDifferences) {
  // Pitt–Peters and coaxial (both models), at a general point: forward flight
  // with sideslip, climb, body rates, wind, hinged blades with offset, flap
  // rates, cyclic; exact Jet derivatives vs central differences (criterion as
  // ExpectJacobianMatchesFd: 1e-7 × the row's scale for a relative step 1e-6).
  for (InflowModel model : {InflowModel::kPittPeters, InflowModel::kUniform}) {
    for (bool coaxial : {false, true}) {
      if (model == InflowModel::kUniform && !coaxial) continue;  // blade_element_rotor_test
      BladeElementRotorConfig c = BladeRotor(model);
      c.small_angle = false;
      c.drag2 = 0.5;
      c.theta1c = 0.01;
      c.theta1s = -0.02;
      c.flap = FlapModel::kHinged;
      c.hinge_offset = 0.04;
      c.root_cutout = 0.1;
      c.blade_mass = 20.0;
      c.flap_stiffness = 1e4;
      c.induced_power_factor = 1.1;
      if (coaxial) {
        c.inflow.coaxial.partner = "lower";
        c.inflow.coaxial.upper = true;
        c.inflow.coaxial.spacing = 0.3;
      }
      const BladeElementRotor rotor(c);
      BlockHarness h(rotor);
      SetGeneric(h);
      if (coaxial) {
        h.SetRef("body.u", 3.0);  // slow: wake overlap 0 < f < 1
        h.SetRef("lower.v0", 8.0);
      }
      h.SetState("rotor.psi", 0.4);
      for (int k = 1; k <= 4; ++k) {
        h.SetState("rotor.beta_" + std::to_string(k), 0.02 + 0.01 * k);
        h.SetState("rotor.beta_dot_" + std::to_string(k), 0.4 - 0.3 * k);
        h.SetStateDot("rotor.beta_dot_" + std::to_string(k), 10.0 * k);
      }
      h.SetStateDot("rotor.psi", kOmega);
      if (model == InflowModel::kPittPeters) {
        h.SetState("rotor.v0", 9.0);
        h.SetState("rotor.v1c", 3.0);
        h.SetState("rotor.v1s", -1.5);
        h.SetStateDot("rotor.v0", 20.0);
        h.SetStateDot("rotor.v1c", -5.0);
        h.SetStateDot("rotor.v1s", 4.0);
      } else {
        h.SetState("rotor.lambda_i", 0.045);
        h.SetState("rotor.v0", 9.0);
      }
      const Eigen::MatrixXd j = h.Jacobian();
      const Eigen::MatrixXd fd = h.FiniteDifferenceJacobian(1e-6);
      for (int i = 0; i < j.rows(); ++i) {
        const double scale = std::max(1.0, j.row(i).lpNorm<Eigen::Infinity>());
        EXPECT_LT((j.row(i) - fd.row(i)).lpNorm<Eigen::Infinity>(), 1e-7 * scale)
            << "row " << rotor.states()[i].name << " model " << static_cast<int>(model);
      }
      const Eigen::MatrixXd jo = h.Jacobian(true), fo = h.FiniteDifferenceJacobian(1e-6, true);
      EXPECT_LT((jo - fo).lpNorm<Eigen::Infinity>(), 1e-7 * std::max(1.0, jo.lpNorm<Eigen::Infinity>()));
      if (coaxial) {
        // The partner reference is live in the first inflow row.
        const int col = 2 * rotor.num_states() + rotor.num_params() + h.RefIndex("lower.v0");
        EXPECT_GT(std::abs(j(rotor.lambda_index(), col)), 1e-4);
      }
    }
  }
}

TEST(BladeElementCoaxial, ConfigErrors) {
  BladeElementRotorConfig c = BladeRotor(InflowModel::kPittPeters);
  c.inflow.coaxial.partner = "rotor";
  COLIBRI_EXPECT_THROW_WITH(BladeElementRotor{c}, ConfigError, "rotor: ",
                            "cannot be its own coaxial partner");
  c.inflow.coaxial.partner = "lower";
  COLIBRI_EXPECT_THROW_WITH(BladeElementRotor{c}, ConfigError, "needs a spacing > 0");
  c.inflow.coaxial.coefficient = 1.5;
  COLIBRI_EXPECT_THROW_WITH(BladeElementRotor{c}, ConfigError, "must be in [0, 1]");
}

}  // namespace
