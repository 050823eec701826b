// Pins the rotor conventions of rotor_common.hpp: the sense of rotation about
// the thrust axis, the mirrored hub frame of `cw` rotors, Q_A ≥ 0 whatever the
// sense, the drive reaction and gyroscopic moments, the cyclic-pitch mirror
// rule and the edgewise-flow loads.
//
// Most tests assemble a test stand: a clamped RigidBody (every body state held
// at its configured value) carrying one DiskRotor, trimmed with colibri::Trim
// so that λ_i and the load states are solved by the library itself. The trim
// tolerance used is 1e-11 on the scaled residual; the load rows are scaled by
// F_ref = 0.01 ρ₀ π R² (ΩR)² (ρ₀ = 1.225; 15.4 N for the propeller below) and
// M_ref = F_ref · max(R, |hub|), so every load is known to ≲ 1e-11 F_ref ≈
// 2e-11 T (hover T ≈ 9 N). Comparisons below use 1e-9 × the relevant load
// scale (T, or T × the moment arm of M_ref): a fiftyfold margin over the trim
// accuracy, and many orders of magnitude below any sign or factor error.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "colibri/components/disk_rotor.hpp"
#include "colibri/components/rigid_body.hpp"
#include "colibri/components/rotor_common.hpp"
#include "colibri/core/aircraft.hpp"
#include "colibri/core/rotation.hpp"
#include "colibri/solvers/trim.hpp"
#include "colibri/testing/block_harness.hpp"

namespace {

using colibri::DiskRotor;
using colibri::DiskRotorConfig;
using colibri::FlapModel;
using colibri::RefKind;
using colibri::RotationSense;
using colibri::SpeedSource;

constexpr double kRho = 1.225;
constexpr double kVacuum = 1e-9;  // kg/m³: aerodynamic loads ~1e-9 of sea level

// A generic two-bladed propeller: R = 0.2 m, σ = 2·0.025/(0.2π) = 0.080,
// Ω = 500 rad/s (ΩR = 100 m/s), full-angle section model.
DiskRotorConfig Propeller(RotationSense sense) {
  DiskRotorConfig c;
  c.name = "prop";
  c.sense = sense;
  c.speed = SpeedSource::Constant(500.0);
  c.num_blades = 2;
  c.radius = 0.2;
  c.chord = 0.025;
  c.twist = -0.25;
  c.theta0 = 0.35;
  c.root_cutout = 0.15;
  c.drag0 = 0.012;
  c.drag2 = 0.6;
  return c;
}

// Clamped body state: u v w p q r phi theta psi x y z.
struct BodyState {
  double u = 0, v = 0, w = 0, p = 0, q = 0, r = 0, phi = 0, theta = 0, psi = 0;
  std::array<double, 12> Array() const { return {u, v, w, p, q, r, phi, theta, psi, 0, 0, 0}; }
  BodyState Mirrored() const {
    BodyState m = *this;
    m.v = -v;
    m.p = -p;
    m.r = -r;
    m.phi = -phi;
    m.psi = -psi;
    return m;
  }
};

struct StandLoads {
  double thrust = 0, torque = 0;
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  double lambda_i = 0;
};

// Trims a clamped stand carrying one rotor and returns its solved loads.
StandLoads RunStand(const DiskRotorConfig& rotor, const BodyState& body, double rho = kRho,
                    const Eigen::Vector3d& wind = Eigen::Vector3d::Zero()) {
  colibri::Aircraft ac;
  colibri::RigidBodyConfig b;
  b.name = "body";
  b.mass = 5.0;
  b.inertia = Eigen::Vector3d(0.2, 0.3, 0.4).asDiagonal();
  b.load_sources = {rotor.name};
  b.clamped = true;
  b.initial = body.Array();
  ac.Add(std::make_unique<colibri::RigidBody>(b));
  ac.Add(std::make_unique<DiskRotor>(rotor));
  ac.environment().fixed_density = rho;
  ac.environment().wind_ned = wind;
  ac.Finalize();
  colibri::TrimSpec spec;
  spec.tolerance = 1e-11;
  const colibri::TrimResult res = colibri::Trim(ac, spec);
  EXPECT_TRUE(res.converged) << res.message;
  auto x = [&](const std::string& s) { return res.op.x[ac.StateIndex(rotor.name + "." + s)]; };
  StandLoads l;
  l.thrust = x("thrust");
  l.torque = x("torque");
  l.force = Eigen::Vector3d(x("Fx"), x("Fy"), x("Fz"));
  l.moment = Eigen::Vector3d(x("Mx"), x("My"), x("Mz"));
  l.lambda_i = x("lambda_i");
  // The clamped body really is held at the configured state.
  // (rows x − x₀ = 0 scaled by 1 or 0.1: solved to the trim tolerance).
  EXPECT_NEAR(res.op.x[ac.StateIndex("body.u")], body.u, 1e-10);
  EXPECT_NEAR(res.op.x[ac.StateIndex("body.q")], body.q, 1e-10);
  return l;
}

// Thrust axis −z_L in body components.
Eigen::Vector3d ThrustAxis(const Eigen::Matrix3d& r_bl) { return -r_bl.col(2); }

// ---------------------------------------------------------------------------
// The hub frame itself: G = R_BL diag(−1, ±1, −1).
// ---------------------------------------------------------------------------

TEST(RotorConventions, HubFrameIsMirroredForCw) {
  const Eigen::Matrix3d i3 = Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d g_ccw = colibri::HubFrame(i3, RotationSense::kCcw);
  const Eigen::Matrix3d g_cw = colibri::HubFrame(i3, RotationSense::kCw);
  // Level ccw: x_H aft, y_H right, z_H up; cw: y_H left (exact ±1 entries).
  EXPECT_EQ(g_ccw, Eigen::Vector3d(-1, 1, -1).asDiagonal().toDenseMatrix());
  EXPECT_EQ(g_cw, Eigen::Vector3d(-1, -1, -1).asDiagonal().toDenseMatrix());
  EXPECT_DOUBLE_EQ(g_ccw.determinant(), 1.0);   // proper rotation
  EXPECT_DOUBLE_EQ(g_cw.determinant(), -1.0);   // mirror image
  // Tilted: the thrust axis z_H is −z_L whatever the sense.
  const Eigen::Matrix3d r = colibri::RotationFromRpy(0.3, -0.2, 0.7);
  for (RotationSense s : {RotationSense::kCcw, RotationSense::kCw}) {
    const Eigen::Matrix3d g = colibri::HubFrame(r, s);
    EXPECT_LT((g.col(2) - ThrustAxis(r)).norm(), 1e-15);
    EXPECT_LT((g.col(0) + r.col(0)).norm(), 1e-15);  // x_H = −x_L
  }
}

// ---------------------------------------------------------------------------
// a. Level rotor in hover: thrust along −z_B (Fz = −T > 0 upward), Q_A > 0 for
// both senses; the drive reaction −Q_A ẑ_H in body axes is M_B = det G · G
// (0, 0, −Q_A): ccw (G = diag(−1, 1, −1), det 1) gives Mz = +Q_A (nose right),
// cw (G = −I, det −1) gives Mz = −Q_A. Axial flow: no in-plane loads.
// ---------------------------------------------------------------------------

TEST(RotorConventions, LevelHoverThrustUpAndDriveReactionBySense) {
  const StandLoads ccw = RunStand(Propeller(RotationSense::kCcw), {});
  const StandLoads cw = RunStand(Propeller(RotationSense::kCw), {});
  const double tf = 1e-9 * ccw.thrust, tm = 1e-9 * ccw.thrust * 0.2;  // see file header
  ASSERT_GT(ccw.thrust, 1.0);  // a real operating point (small-angle hover closed form: ≈ 9 N)
  EXPECT_GT(ccw.torque, 0.0);
  EXPECT_GT(cw.torque, 0.0);
  EXPECT_NEAR(ccw.force.z(), -ccw.thrust, tf);
  EXPECT_NEAR(cw.force.z(), -cw.thrust, tf);
  EXPECT_NEAR(ccw.moment.z(), ccw.torque, tm);
  EXPECT_NEAR(cw.moment.z(), -cw.torque, tm);
  // The sense changes nothing but the mirror image: equal thrust and torque.
  EXPECT_NEAR(cw.thrust, ccw.thrust, 2 * tf);
  EXPECT_NEAR(cw.torque, ccw.torque, 2 * tm);
  for (const StandLoads* l : {&ccw, &cw}) {
    EXPECT_NEAR(l->force.x(), 0.0, tf);
    EXPECT_NEAR(l->force.y(), 0.0, tf);
    EXPECT_NEAR(l->moment.x(), 0.0, tm);
    EXPECT_NEAR(l->moment.y(), 0.0, tm);
  }
}

// ---------------------------------------------------------------------------
// b. Tilted rotors thrust along −z_L expressed in body axes, F = T R_BL (0,0,−1),
// and the drive reaction acts about the same axis: M = hub × F − Q_A t̂ for ccw
// (t̂ the thrust direction; a level ccw rotor gives +Q_A ẑ_B = −Q_A t̂). A
// rotation of −90° about y_L turns the thrust forward (−z_L = +x_B); +30°
// about x_L tilts it to the right: t̂ = (0, sin 30°, −cos 30°). With the body
// at rest the rotor sees axial (zero) flow whatever its pose: thrust and
// torque equal those of the level rotor.
// ---------------------------------------------------------------------------

TEST(RotorConventions, TiltedRotorThrustsAlongItsShaft) {
  const StandLoads level = RunStand(Propeller(RotationSense::kCcw), {});
  struct Case {
    const char* name;
    Eigen::Matrix3d r_bl;
    Eigen::Vector3d axis;  // expected thrust direction, body axes (hand derived)
    Eigen::Vector3d hub;
  };
  const Case cases[] = {
      {"-90 deg about y: forward", colibri::RotationFromRpy(0.0, -M_PI / 2, 0.0),
       Eigen::Vector3d(1, 0, 0), Eigen::Vector3d::Zero()},
      {"+30 deg about x: right", colibri::RotationFromRpy(M_PI / 6, 0.0, 0.0),
       Eigen::Vector3d(0, 0.5, -std::sqrt(3.0) / 2), Eigen::Vector3d::Zero()},
      {"+30 deg about x, offset hub", colibri::RotationFromRpy(M_PI / 6, 0.0, 0.0),
       Eigen::Vector3d(0, 0.5, -std::sqrt(3.0) / 2), Eigen::Vector3d(0.3, -0.25, -0.1)},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    for (RotationSense sense : {RotationSense::kCcw, RotationSense::kCw}) {
      DiskRotorConfig cfg = Propeller(sense);
      cfg.orientation = c.r_bl;
      cfg.position = c.hub;
      const StandLoads l = RunStand(cfg, {});
      const double tf = 1e-9 * level.thrust, tm = 1e-9 * level.thrust * 0.4;
      EXPECT_NEAR(l.thrust, level.thrust, 2 * tf);
      EXPECT_NEAR(l.torque, level.torque, 2 * tm);
      const Eigen::Vector3d f = l.thrust * c.axis;
      const double s = sense == RotationSense::kCcw ? -1.0 : 1.0;
      const Eigen::Vector3d m = c.hub.cross(f) + s * l.torque * c.axis;
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(l.force[i], f[i], tf) << "F" << i;
        EXPECT_NEAR(l.moment[i], m[i], tm) << "M" << i;
      }
    }
  }
}

// ---------------------------------------------------------------------------
// c. Mirror symmetry. Reflecting everything in the body x–z plane (M = diag(1,
// −1, 1)) maps a ccw rotor at (x, y, z) with orientation R onto a cw rotor at
// (x, −y, z) with orientation M R M, the flight state onto (u, −v, w, −p, q, −r,
// −φ, θ, −ψ) and the NED wind onto (W_N, −W_E, W_D). The cw hub frame is the
// mirror image of the ccw one, so with equal pitch inputs (in their own hub
// frames) the loads mirror: vectors F → M F, pseudovectors M_B → −M M_B, i.e.
// Fx, Fz, My equal; Fy, Mx, Mz opposite; thrust and torque equal.
// M R(φ, θ, ψ) M = R(−φ, θ, −ψ) for the 3-2-1 sequence.
// ---------------------------------------------------------------------------

DiskRotorConfig MirrorTestRotor(RotationSense sense, double ysign) {
  DiskRotorConfig c = Propeller(sense);
  c.position = Eigen::Vector3d(0.4, 0.3 * ysign, -0.2);
  c.orientation = colibri::RotationFromRpy(0.1 * ysign, 0.2, 0.3 * ysign);
  c.theta1c = 0.02;
  c.theta1s = -0.03;
  c.rotor_inertia = 2e-4;
  return c;
}

BodyState MirrorTestFlight() {
  BodyState b;
  b.u = 8.0;
  b.v = 2.0;
  b.w = -1.0;
  b.p = 0.2;
  b.q = 0.1;
  b.r = -0.3;
  b.phi = 0.05;
  b.theta = 0.03;
  b.psi = 0.5;
  return b;
}

void ExpectMirrored(const StandLoads& a, const StandLoads& b, double tf, double tm) {
  EXPECT_NEAR(b.thrust, a.thrust, tf);
  EXPECT_NEAR(b.torque, a.torque, tm);
  EXPECT_NEAR(b.force.x(), a.force.x(), tf);
  EXPECT_NEAR(b.force.y(), -a.force.y(), tf);
  EXPECT_NEAR(b.force.z(), a.force.z(), tf);
  EXPECT_NEAR(b.moment.x(), -a.moment.x(), tm);
  EXPECT_NEAR(b.moment.y(), a.moment.y(), tm);
  EXPECT_NEAR(b.moment.z(), -a.moment.z(), tm);
}

TEST(RotorConventions, CwRotorIsMirrorImageOfCcwRotor) {
  const BodyState f = MirrorTestFlight();
  const Eigen::Vector3d wind(3.0, 2.0, 0.5), wind_m(3.0, -2.0, 0.5);
  const StandLoads ccw = RunStand(MirrorTestRotor(RotationSense::kCcw, 1.0), f, kRho, wind);
  const StandLoads cw = RunStand(MirrorTestRotor(RotationSense::kCw, -1.0), f.Mirrored(), kRho,
                                 wind_m);
  // Both trims to 1e-11 of F_ref (M_ref uses |hub| = 0.54 m): 2e-9 margins.
  ExpectMirrored(ccw, cw, 2e-9 * ccw.thrust, 2e-9 * ccw.thrust * 0.54);
  // The case is not degenerate: every component is far from zero.
  for (int i = 0; i < 3; ++i) {
    EXPECT_GT(std::abs(ccw.force[i]), 1e-3 * ccw.thrust);
    EXPECT_GT(std::abs(ccw.moment[i]), 1e-3 * ccw.thrust * 0.2);
  }
  // And it is a real symmetry, not a coincidence: the same ccw rotor in the
  // mirrored flight does not reproduce the mirrored loads.
  const StandLoads ccw_m =
      RunStand(MirrorTestRotor(RotationSense::kCcw, -1.0), f.Mirrored(), kRho, wind_m);
  EXPECT_GT(std::abs(ccw_m.moment.z() + ccw.moment.z()), 0.1 * std::abs(ccw.moment.z()));
}

// The hinged model on its own (a hinged rotor reads the body's angular
// accelerations, which a clamped body does not have, so it is exercised with
// the block harness): flapping coefficients, being defined in each rotor's own
// hub frame, are equal; loads mirror as above. Derivative references mirror
// like the rates: (ṗ, q̇, ṙ) → (−ṗ, q̇, −ṙ).
TEST(RotorConventions, HingedCwRotorIsMirrorImageOfCcwRotor) {
  auto solve = [](RotationSense sense, double ys) {
    DiskRotorConfig c = MirrorTestRotor(sense, ys);
    c.flap = FlapModel::kHinged;
    c.flap_inertia = 2e-5;
    c.rotor_inertia = std::max(c.rotor_inertia, c.num_blades * c.flap_inertia);  // includes the blades
    c.flap_stiffness = 3.0;
    c.precone = 0.02;
    const DiskRotor rotor(c);
    colibri::testing::BlockHarness h(rotor);
    h.environment().fixed_density = kRho;
    h.environment().wind_ned = Eigen::Vector3d(3.0, 2.0 * ys, 0.5);
    const BodyState f = ys > 0 ? MirrorTestFlight() : MirrorTestFlight().Mirrored();
    const double vals[10] = {f.u, f.v, f.w, f.p, f.q, f.r, f.phi, f.theta, f.psi, 0.0};
    const char* names[10] = {"u", "v", "w", "p", "q", "r", "phi", "theta", "psi", "z"};
    for (int i = 0; i < 10; ++i) h.SetRef(std::string("body.") + names[i], vals[i]);
    h.SetRef("body.p", 0.4 * ys, RefKind::kDerivative);
    h.SetRef("body.q", -0.3, RefKind::kDerivative);
    h.SetRef("body.r", 0.2 * ys, RefKind::kDerivative);
    // Newton on λ_i, β0, β1c, β1s with the exact Jacobian, then explicit loads.
    const int ns = rotor.num_states();
    for (int it = 0; it < 40; ++it) {
      const Eigen::VectorXd r = h.Residual();
      const Eigen::MatrixXd j = h.Jacobian();
      const Eigen::Vector4d dx = -j.block<4, 4>(0, ns).partialPivLu().solve(r.head<4>());
      for (int i = 0; i < 4; ++i) h.local()[ns + i] += dx[i];
    }
    const Eigen::VectorXd r = h.Residual();
    EXPECT_LT(r.head<4>().lpNorm<Eigen::Infinity>(), 1e-13);
    for (int i = 4; i < ns; ++i) h.local()[ns + i] -= r[i];
    StandLoads l;
    l.thrust = h.State("prop.thrust");
    l.torque = h.State("prop.torque");
    l.force = Eigen::Vector3d(h.State("prop.Fx"), h.State("prop.Fy"), h.State("prop.Fz"));
    l.moment = Eigen::Vector3d(h.State("prop.Mx"), h.State("prop.My"), h.State("prop.Mz"));
    return std::make_pair(l, Eigen::Vector3d(h.State("prop.beta0"), h.State("prop.beta1c"),
                                             h.State("prop.beta1s")));
  };
  const auto [ccw, beta_ccw] = solve(RotationSense::kCcw, 1.0);
  const auto [cw, beta_cw] = solve(RotationSense::kCw, -1.0);
  // Exact mirror: only rounding (≈1e-15 relative; Newton converged to 1e-13
  // on rows of size O(1e-2)) separates them; 1e-10 of the scales.
  ExpectMirrored(ccw, cw, 1e-10 * ccw.thrust, 1e-10 * ccw.thrust * 0.54);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(beta_cw[k], beta_ccw[k], 1e-10);
  EXPECT_GT(beta_ccw.cwiseAbs().minCoeff(), 1e-4);  // the blades really flap
}

// ---------------------------------------------------------------------------
// d. Gyroscopic moment. A ccw rotor seen from above (against the thrust) turns
// counter-clockwise, so its angular momentum points along the thrust:
// h = I_r Ω t̂ (ccw), h = −I_r Ω t̂ (cw). The airframe feels −ω × h; for a
// level ccw rotor (t̂ = −ẑ_B) and ω = q ŷ_B this is −q ŷ × (−I_rΩ ẑ) =
// +q I_r Ω x̂: a nose-up rate makes it roll right. In vacuum the aerodynamic
// loads are ~1e-9 of sea level (C_T ρ A (ΩR)² ≈ 1e-8 N), so the moment is
// purely gyroscopic: 1e-9 relative tolerance (trim accuracy ≈ 1e-11 M_ref).
// ---------------------------------------------------------------------------

TEST(RotorConventions, GyroscopicMomentOfSpinningRotor) {
  const double ir = 0.02, omega = 500.0;
  {
    BodyState b;
    b.q = 1.0;
    for (RotationSense sense : {RotationSense::kCcw, RotationSense::kCw}) {
      DiskRotorConfig cfg = Propeller(sense);
      cfg.rotor_inertia = ir;
      const StandLoads l = RunStand(cfg, b, kVacuum);
      const double sign = sense == RotationSense::kCcw ? 1.0 : -1.0;
      const double m = ir * omega * b.q;  // 10 N m
      EXPECT_NEAR(l.moment.x(), sign * m, 1e-9 * m);
      EXPECT_NEAR(l.moment.y(), 0.0, 1e-9 * m);
      EXPECT_NEAR(l.moment.z(), 0.0, 1e-9 * m);
    }
  }
  // General rate and a tilted shaft: M = −ω × h, h = ±I_r Ω t̂.
  BodyState b;
  b.p = 0.4;
  b.q = -0.7;
  b.r = 0.5;
  const Eigen::Vector3d w(b.p, b.q, b.r);
  for (RotationSense sense : {RotationSense::kCcw, RotationSense::kCw}) {
    DiskRotorConfig cfg = Propeller(sense);
    cfg.rotor_inertia = ir;
    cfg.orientation = colibri::RotationFromRpy(0.3, -0.5, 0.2);
    const StandLoads l = RunStand(cfg, b, kVacuum);
    const double sign = sense == RotationSense::kCcw ? 1.0 : -1.0;
    const Eigen::Vector3d h = sign * ir * omega * ThrustAxis(cfg.orientation);
    const Eigen::Vector3d m = -w.cross(h);
    const double scale = ir * omega * w.norm();
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(l.moment[i], m[i], 1e-9 * scale) << "M" << i;
  }
}

// ---------------------------------------------------------------------------
// e. Cyclic mirror rule (rigid rotors, small-angle model, hover). From
// dF_n = ½ρca(ΩR)²(θ r² − λ r) with θ ∋ θ1c cos ψ + θ1s sin ψ and moments
// (ρ × dF_n ẑ_H) = r R dF_n (sin ψ, −cos ψ, 0):
//   C_Mx,H = σ(a/2)⟨∫ r sinψ θ r² dr⟩ = σaθ1s(1 − x0⁴)/16,
//   C_My,H = −σaθ1c(1 − x0⁴)/16,
// exactly (polynomial integrand). Body axes, M_B = det G · G M_H: ccw (G =
// diag(−1, 1, −1)) gives Mx = −M_x,H, My = +M_y,H; cw (G = −I, det −1) gives
// M_B = M_H. So "roll right" (Mx > 0) needs θ1s < 0 on a ccw rotor and θ1s > 0
// on a cw one, while θ1c > 0 pitches the nose down (My < 0) for both senses.
// ---------------------------------------------------------------------------

TEST(RotorConventions, CyclicPitchMirrorRule) {
  const double k = 0.02;
  auto run = [](RotationSense sense, double t1c, double t1s) {
    DiskRotorConfig cfg = Propeller(sense);
    cfg.small_angle = true;
    cfg.theta1c = t1c;
    cfg.theta1s = t1s;
    return RunStand(cfg, {});
  };
  const DiskRotorConfig ref_cfg = Propeller(RotationSense::kCcw);
  const double sigma = DiskRotor(ref_cfg).solidity(), x0 = ref_cfg.root_cutout;
  const double tip = ref_cfg.speed.omega * ref_cfg.radius;
  const double mref = kRho * M_PI * std::pow(ref_cfg.radius, 2) * tip * tip * ref_cfg.radius;
  const double m_cf = mref * sigma * ref_cfg.lift_slope * k * (1 - std::pow(x0, 4)) / 16;
  const double tol = 1e-8 * m_cf;  // closed form exact; trim ≈ 1e-11 M_ref ≈ 2e-10 m_cf

  const StandLoads ccw_right = run(RotationSense::kCcw, 0.0, -k);
  const StandLoads cw_right = run(RotationSense::kCw, 0.0, +k);
  EXPECT_NEAR(ccw_right.moment.x(), m_cf, tol);
  EXPECT_NEAR(cw_right.moment.x(), m_cf, tol);
  EXPECT_NEAR(ccw_right.moment.y(), 0.0, tol);
  EXPECT_NEAR(cw_right.moment.y(), 0.0, tol);
  // The same θ1s sign on a ccw rotor rolls the other way.
  EXPECT_NEAR(run(RotationSense::kCcw, 0.0, +k).moment.x(), -m_cf, tol);
  // Longitudinal cyclic: same sign for both senses, nose down for θ1c > 0.
  EXPECT_NEAR(run(RotationSense::kCcw, k, 0.0).moment.y(), -m_cf, tol);
  EXPECT_NEAR(run(RotationSense::kCw, k, 0.0).moment.y(), -m_cf, tol);
}

// ---------------------------------------------------------------------------
// f. Edgewise flow (a propeller in forward flight, rigid). For a ccw rotor at
// body u = V > 0 the advancing blade is on the right (ψ = 90° = +y_B), which
// lifts more and rises: C_Mx,H = σa[μ(θ0/3 + θtw/4) − λμ/4]/2 > 0, body
// Mx = −M_x,H < 0 (rolls left, toward the retreating side). A cw rotor
// advances on the left and rolls right (Mx > 0, the mirror image). The
// H-force C_H/σ = (a/4)λμ(θ0 + θtw/2) + d0μ/4 > 0 acts along +x_H = −x_B,
// opposing the motion, for both senses. Q_A > 0 for both. For the small-angle
// model these closed forms (integrated over [x0, 1], x0 ≥ μ so that no station
// is in reverse flow) are exact (see disk_rotor_test.cpp §2), which is checked
// here through the stand, for both senses; the full-angle model is checked for
// the signs.
// ---------------------------------------------------------------------------

TEST(RotorConventions, EdgewiseFlowRollsTowardRetreatingSideAndDragsBack) {
  const double mu = 0.2;
  for (bool small : {false, true}) {
    for (RotationSense sense : {RotationSense::kCcw, RotationSense::kCw}) {
      SCOPED_TRACE(std::string(small ? "small-angle " : "full-angle ") +
                   (sense == RotationSense::kCcw ? "ccw" : "cw"));
      DiskRotorConfig cfg = Propeller(sense);
      cfg.small_angle = small;
      if (small) {
        // Root cutout 0.25 ≥ μ: no station in the reverse-flow circle, where
        // the classical forms below do not hold (reverse_flow_test.cpp).
        cfg.root_cutout = 0.25;
        cfg.drag2 = 0.0;
      }
      const double tip = cfg.speed.omega * cfg.radius;
      BodyState b;
      b.u = mu * tip;
      const StandLoads l = RunStand(cfg, b);
      const double roll_sign = sense == RotationSense::kCcw ? -1.0 : 1.0;
      EXPECT_GT(roll_sign * l.moment.x(), 0.0);
      EXPECT_LT(l.force.x(), 0.0);
      EXPECT_GT(l.torque, 0.0);
      EXPECT_GT(l.thrust, 0.0);
      if (small) {
        const double sigma = DiskRotor(cfg).solidity(), a = cfg.lift_slope;
        const double fref = kRho * M_PI * cfg.radius * cfg.radius * tip * tip;
        const double lam = l.lambda_i;  // level edgewise flow: λ = λ_i
        // Integrals over [x0, 1]: R_n = (1 − x0ⁿ)/n (disk_rotor_test.cpp §2).
        auto rn = [&](int n) { return (1 - std::pow(cfg.root_cutout, n)) / n; };
        const double cmx =
            sigma * a * 0.5 * (mu * (cfg.theta0 * rn(3) + cfg.twist * rn(4)) - lam * mu * rn(2) / 2);
        const double ch = sigma * (a / 4 * lam * mu * (cfg.theta0 * rn(1) + cfg.twist * rn(2)) +
                                   cfg.drag0 * mu / 2 * rn(2));
        // Exact closed forms; trim accuracy ≈ 1e-11 F_ref: 1e-8 relative.
        EXPECT_NEAR(l.moment.x(), roll_sign * cmx * fref * cfg.radius, 1e-8 * cmx * fref * cfg.radius);
        EXPECT_NEAR(l.force.x(), -ch * fref, 1e-8 * ch * fref);
      }
    }
  }
}

}  // namespace
