// Verification of the trim (src/solvers/trim.cpp) on the example quadrotor
// (examples/host_app/quadrotor.hpp) and on a single-rotor test stand.
//
// Tolerances. The trim stops when every scaled residual is below
// TrimSpec::tolerance (default 1e-8). The residual scales of the rows that
// matter here are: the body force rows g = 9.81 m/s² (so a force is balanced
// to 1e-8 m g), the moment rows max(I) = 0.055 kg m², the kinematic rows 1
// (rad/s, m/s), the rotor load rows force_ref ≈ 3.9 N (≈ the hover thrust of
// one rotor), the inflow row 0.01, the effector rows Ω_nominal = 620 rad/s, and
// user targets max(1, |value|) · 1e-3. Each comparison below turns the
// tolerance into the error it allows on the compared quantity.

#include "colibri/solvers/trim.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "colibri/colibri.hpp"
#include "quadrotor.hpp"
#include "support/matchers.hpp"

namespace colibri {
namespace {

double X(const Aircraft& ac, const OperatingPoint& op, const std::string& name) {
  return op.x[ac.StateIndex(name)];
}
double Xdot(const Aircraft& ac, const OperatingPoint& op, const std::string& name) {
  return op.xdot[ac.StateIndex(name)];
}
double Y(const Aircraft& ac, const OperatingPoint& op, const std::string& name) {
  return ac.Outputs(op)[ac.OutputIndex(name)];
}
double P(const Aircraft& ac, const OperatingPoint& op, const std::string& name) {
  return op.p[ac.ParamIndex(name)];
}
std::string Rotor(int k) { return "rotor" + std::to_string(k); }

// Earth-axes velocity R_EB V of the body, from the trimmed states.
Eigen::Vector3d EarthVelocity(const Aircraft& ac, const OperatingPoint& op) {
  const Eigen::Matrix3d r = RotationEarthFromBody(X(ac, op, "body.phi"), X(ac, op, "body.theta"),
                                                  X(ac, op, "body.psi"));
  return r * Eigen::Vector3d(X(ac, op, "body.u"), X(ac, op, "body.v"), X(ac, op, "body.w"));
}

// ‖F / residual_scale‖∞ over every row of F at `op`.
double ScaledResidualNorm(const Aircraft& ac, const OperatingPoint& op) {
  const Eigen::VectorXd f = ac.Residual(op);
  double worst = 0.0;
  for (int i = 0; i < ac.num_states(); ++i)
    worst = std::max(worst, std::abs(f[i] / ac.state(i).residual_scale));
  return worst;
}

// A test stand: a clamped rigid body at the NED origin (so the ISA sea-level
// density applies, as for the quadrotor at z = 0) carrying one rotor with the
// quadrotor's rotor configuration, but at the constant speed `omega`.
std::unique_ptr<Aircraft> Stand(double omega, RotationSense sense = RotationSense::kCcw) {
  auto ac = std::make_unique<Aircraft>();
  RigidBodyConfig body;
  body.mass = 1.5;
  body.inertia = Eigen::Vector3d(0.029, 0.029, 0.055).asDiagonal();
  body.clamped = true;
  body.load_sources = {"rotor1"};
  ac->Add(std::make_unique<RigidBody>(body));
  DiskRotorConfig rotor =
      quadrotor::RotorConfig("rotor1", quadrotor::kArm, quadrotor::kArm, sense, quadrotor::Options{});
  rotor.speed = SpeedSource::Constant(omega);
  ac->Add(std::make_unique<DiskRotor>(rotor));
  ac->Finalize();
  return ac;
}

// The tokens after "<label> (N):" on the line of a DescribeTrimProblem listing.
std::vector<std::string> Listed(const std::string& text, const std::string& label) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(label + " (", 0) != 0) continue;
    std::istringstream words(line.substr(line.find(':') + 1));
    std::vector<std::string> out;
    for (std::string w; words >> w;) out.push_back(w);
    return out;
  }
  return {};
}
bool Has(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

// ---------------------------------------------------------------------------
// 1. Hover rotor speed from an independent thrust coefficient.
// ---------------------------------------------------------------------------

TEST(TrimHover, RotorSpeedFromTheStandThrustCoefficient) {
  // Tight trims: the comparison below is at 1e-9 relative in Ω. With ε the
  // scaled residual, the thrust rows allow ΔT ≈ ε force_ref ≈ ε T and the body
  // force row ΔF ≈ ε m g, so ΔΩ/Ω ≈ ε/2 (+ ε from the stand's k). ε = 1e-11
  // keeps the trim's own error two orders below the comparison tolerance.
  TrimSpec tight;
  tight.tolerance = 1e-11;

  // k = T/Ω² from the stand at Ω0 = 560 rad/s (deliberately not the hover speed:
  // with uniform inflow in hover, every blade velocity scales with Ω — U_T = Ω r R,
  // U_P = λ_i Ω R with λ_i from a momentum row that is Ω-free — so C_T and hence
  // T/Ω² do not depend on Ω).
  const double omega0 = 560.0;
  auto stand = Stand(omega0);
  const TrimResult s = Trim(*stand, tight);
  ASSERT_TRUE(s.converged) << s.message;
  const double k = X(*stand, s.op, "rotor1.thrust") / (omega0 * omega0);

  auto quad = quadrotor::Build();
  const TrimResult h = Trim(*quad, tight);
  ASSERT_TRUE(h.converged) << h.message;
  const double m = 1.5;  // quadrotor::Options{}.mass
  const double g = quad->environment().gravity;
  // Both aircraft see the same air: density is evaluated at the body's z (the
  // 3 cm hub height does not enter), z = 0 for both, ISA sea level. Check it
  // through the C_T output, ρ = T / (C_T π R² (Ω R)²) (a few roundings: 1e-12).
  const double area = M_PI * 0.127 * 0.127;
  auto density = [&](const Aircraft& ac, const OperatingPoint& op) {
    const double tip = Y(ac, op, "rotor1.omega") * 0.127;  // the output: a state or a parameter
    return X(ac, op, "rotor1.thrust") / (Y(ac, op, "rotor1.ct") * area * tip * tip);
  };
  EXPECT_NEAR(density(*stand, s.op), IsaDensity(0.0, 0.0), 1e-12);
  EXPECT_NEAR(density(*quad, h.op), IsaDensity(0.0, 0.0), 1e-12);
  // Four equal rotors carry the weight: 4 k Ω² = m g.
  const double omega_expected = std::sqrt(m * g / (4.0 * k));
  for (int r = 1; r <= 4; ++r) {
    const double omega = X(*quad, h.op, Rotor(r) + ".omega");
    EXPECT_NEAR(omega / omega_expected - 1.0, 0.0, 1e-9) << Rotor(r);
    // Each rotor's thrust is a quarter of the weight (force row balanced to ε m g).
    EXPECT_NEAR(X(*quad, h.op, Rotor(r) + ".thrust"), m * g / 4.0, 1e-9 * m * g) << Rotor(r);
  }
  // Level attitude: the layout is symmetric, so φ = θ = 0 exactly; the force and
  // moment rows pin them to ~ε rad. 1e-9 rad leaves two orders of margin.
  EXPECT_NEAR(X(*quad, h.op, "body.phi"), 0.0, 1e-9);
  EXPECT_NEAR(X(*quad, h.op, "body.theta"), 0.0, 1e-9);
  // Hover needs no cyclic and no pedal: the symmetric mixer rows cancel. The
  // effector rows (scale 620 rad/s) hold Ω to ε · 620 ≈ 6e-9 rad/s, i.e. the
  // inputs (50–100 rad/s per unit) to ~1e-10.
  EXPECT_NEAR(h.op.u[quad->InputIndex("lat")], 0.0, 1e-9);
  EXPECT_NEAR(h.op.u[quad->InputIndex("lon")], 0.0, 1e-9);
  EXPECT_NEAR(h.op.u[quad->InputIndex("ped")], 0.0, 1e-9);
  // The collective reproduces Ω through the mixer: Ω = 620 + 100 col (same
  // effector-row accuracy, 1e-11 relative; compared at 1e-9).
  EXPECT_NEAR(620.0 + quadrotor::kCollectivePerUnit * h.op.u[quad->InputIndex("col")],
              omega_expected, 1e-9 * omega_expected);
}

TEST(TrimHover, ClockwiseStandRotorHasTheSameThrustCoefficient) {
  // The cw rotor is the mirror image of the ccw one (rotor_common.hpp): same
  // thrust at the same speed. Both trims at ε = 1e-11 → thrusts agree to ~1e-11
  // relative; compared at 1e-9.
  TrimSpec tight;
  tight.tolerance = 1e-11;
  auto ccw = Stand(600.0, RotationSense::kCcw);
  auto cw = Stand(600.0, RotationSense::kCw);
  const TrimResult a = Trim(*ccw, tight), b = Trim(*cw, tight);
  const double ta = X(*ccw, a.op, "rotor1.thrust"), tb = X(*cw, b.op, "rotor1.thrust");
  EXPECT_NEAR(tb / ta - 1.0, 0.0, 1e-9);
  EXPECT_NEAR(X(*cw, b.op, "rotor1.torque") / X(*ccw, a.op, "rotor1.torque") - 1.0, 0.0, 1e-9);
  // Drive reaction about body z: +Q for ccw (nose right), −Q for cw. In hover
  // the in-plane hub forces vanish, so the arm term x F_y − y F_x adds nothing.
  // The moment row is balanced to ε · mref (mref ≈ 1 N m, ε = 1e-11) and the
  // torque row to ε · 0.05 N m; compared at 1e-8 N m.
  EXPECT_NEAR(X(*ccw, a.op, "rotor1.Mz"), X(*ccw, a.op, "rotor1.torque"), 1e-8);
  EXPECT_NEAR(X(*cw, b.op, "rotor1.Mz"), -X(*cw, b.op, "rotor1.torque"), 1e-8);
}

// ---------------------------------------------------------------------------
// 2. Bookkeeping per flight condition.
// ---------------------------------------------------------------------------

// Hover. Given: ψ (= condition.heading), x, y, z (held at the guess);
// ẋ_trim = 0 everywhere. Unknowns: the other 52 states and the 4 pilot inputs.
// Equations: all 56 rows of F.
TEST(TrimBookkeeping, Hover) {
  auto ac = quadrotor::Build();
  OperatingPoint guess = ac->DefaultOperatingPoint();
  guess.x[ac->StateIndex("body.x")] = 12.0;
  guess.x[ac->StateIndex("body.y")] = -3.0;
  guess.x[ac->StateIndex("body.z")] = -5.0;
  TrimSpec spec;
  spec.condition.heading = 0.7;
  const TrimResult r = Trim(*ac, spec, &guess);
  ASSERT_TRUE(r.converged) << r.message;
  // Given states come back exactly as given (they are not unknowns).
  EXPECT_EQ(X(*ac, r.op, "body.x"), 12.0);
  EXPECT_EQ(X(*ac, r.op, "body.y"), -3.0);
  EXPECT_EQ(X(*ac, r.op, "body.z"), -5.0);
  EXPECT_EQ(X(*ac, r.op, "body.psi"), 0.7);  // the heading of the condition, not the guess's 0
  EXPECT_EQ(r.op.xdot.lpNorm<Eigen::Infinity>(), 0.0);
  // At rest: body velocity rows allow 1e-8 m/s; compared at 1e-7.
  EXPECT_NEAR(EarthVelocity(*ac, r.op).norm(), 0.0, 1e-7);
  EXPECT_EQ(static_cast<int>(r.unknown_names.size()), ac->num_states());
  EXPECT_FALSE(Has(r.unknown_names, "body.psi"));
  EXPECT_FALSE(Has(r.unknown_names, "body.z"));
  EXPECT_TRUE(Has(r.unknown_names, "col"));
  EXPECT_EQ(r.equation_names.size(), r.unknown_names.size());
  EXPECT_TRUE(r.active_limits.empty());
}

TEST(TrimBookkeeping, HoverHeadingIsAppliedEvenWithAGuess) {
  // The heading is a given of the hover condition; a guess (here: a previous
  // hover trim at heading 0) must not override it.
  auto ac = quadrotor::Build();
  const TrimResult first = Trim(*ac, TrimSpec{});
  TrimSpec spec;
  spec.condition.heading = -1.2;
  const TrimResult r = Trim(*ac, spec, &first.op);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_EQ(X(*ac, r.op, "body.psi"), -1.2);
  // Heading does not matter in still air: the rotor speeds are those of the
  // first trim (both at ε = 1e-8 → Ω to ~1e-8 relative; compared at 1e-6 rad/s).
  for (int k = 1; k <= 4; ++k)
    EXPECT_NEAR(X(*ac, r.op, Rotor(k) + ".omega"), X(*ac, first.op, Rotor(k) + ".omega"), 1e-6);
}

// Forward flight. Given: x, y, z; ẋ_trim of x, y from V along the course χ
// (= condition.heading). Unknown: ψ as well (52 + ψ + 4 inputs = 57). Equations:
// 56 rows of F + the sideslip target.
void CheckForwardFlight(double speed, double course) {
  auto ac = quadrotor::Build();
  TrimSpec spec;
  spec.condition.airspeed = speed;
  spec.condition.heading = course;
  const TrimResult r = Trim(*ac, spec);
  ASSERT_TRUE(r.converged) << r.message;
  // Airspeed from the body velocity: each earth-velocity component is held by a
  // kinematic row (scale 1 m/s) to 1e-8 m/s → 1e-7 absolute.
  EXPECT_NEAR(Y(*ac, r.op, "body.airspeed"), speed, 1e-7);
  // Sideslip target (scale 0.01 rad): |β| < 1e-10 rad; compared at 1e-9.
  EXPECT_NEAR(Y(*ac, r.op, "body.sideslip"), 0.0, 1e-9);
  // ẋ_trim of the position is V along the course (set, not solved: exact up to
  // the rounding of cos/sin)…
  EXPECT_NEAR(Xdot(*ac, r.op, "body.x"), speed * std::cos(course), 1e-14 * speed);
  EXPECT_NEAR(Xdot(*ac, r.op, "body.y"), speed * std::sin(course), 1e-14 * speed);
  EXPECT_EQ(Xdot(*ac, r.op, "body.z"), 0.0);
  EXPECT_EQ(Y(*ac, r.op, "body.climb_rate"), 0.0);
  // … and the solved body velocity produces it (kinematic rows, 1e-8 m/s).
  const Eigen::Vector3d v = EarthVelocity(*ac, r.op);
  EXPECT_NEAR(v[0], speed * std::cos(course), 1e-7);
  EXPECT_NEAR(v[1], speed * std::sin(course), 1e-7);
  EXPECT_NEAR(v[2], 0.0, 1e-7);
  // The thrust must be tilted forward against the drag: nose down.
  EXPECT_LT(X(*ac, r.op, "body.theta"), 0.0);
  EXPECT_TRUE(Has(r.unknown_names, "body.psi"));
  EXPECT_TRUE(Has(r.equation_names, "target body.sideslip"));
  EXPECT_EQ(static_cast<int>(r.unknown_names.size()), ac->num_states() + 1);
}

TEST(TrimBookkeeping, ForwardFlight5) { CheckForwardFlight(5.0, 0.0); }
TEST(TrimBookkeeping, ForwardFlight10AlongACourse) { CheckForwardFlight(10.0, 0.4); }

// Wind: the condition is air-relative; ẋ_E adds the wind (docs/trim.md).
// Air-relative 5 m/s north in a 3 m/s wind toward the east: ẋ_E = (5, 3, 0).
TEST(TrimBookkeeping, ForwardFlightInWind) {
  auto ac = quadrotor::Build();
  ac->environment().wind_ned = Eigen::Vector3d(0.0, 3.0, 0.0);
  TrimSpec spec;
  spec.condition.airspeed = 5.0;
  const TrimResult r = Trim(*ac, spec);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_EQ(Xdot(*ac, r.op, "body.x"), 5.0);  // set: 5 cos 0 + 0
  EXPECT_EQ(Xdot(*ac, r.op, "body.y"), 3.0);  // set: 5 sin 0 + 3
  // Solved body velocity is the ground velocity (kinematic rows, 1e-8 m/s) …
  const Eigen::Vector3d v = EarthVelocity(*ac, r.op);
  EXPECT_NEAR(v[0], 5.0, 1e-7);
  EXPECT_NEAR(v[1], 3.0, 1e-7);
  // … while the air data are relative to the moving air mass.
  EXPECT_NEAR(Y(*ac, r.op, "body.airspeed"), 5.0, 1e-7);
  EXPECT_NEAR(Y(*ac, r.op, "body.sideslip"), 0.0, 1e-9);  // target scale 0.01 rad

  // Hover in the same wind drifts with the air: ẋ_E = wind, airspeed 0.
  const TrimResult h = Trim(*ac, TrimSpec{});
  ASSERT_TRUE(h.converged) << h.message;
  EXPECT_EQ(Xdot(*ac, h.op, "body.y"), 3.0);
  EXPECT_NEAR(EarthVelocity(*ac, h.op)[1], 3.0, 1e-7);
  EXPECT_NEAR(Y(*ac, h.op, "body.airspeed"), 0.0, 1e-7);
}

TEST(TrimBookkeeping, FasterFlightPitchesFurtherNoseDown) {
  // Drag grows with V²: the 10 m/s trim needs a larger forward tilt than 5 m/s.
  auto ac = quadrotor::Build();
  TrimSpec s5, s10;
  s5.condition.airspeed = 5.0;
  s10.condition.airspeed = 10.0;
  const TrimResult r5 = Trim(*ac, s5), r10 = Trim(*ac, s10);
  EXPECT_LT(X(*ac, r10.op, "body.theta"), X(*ac, r5.op, "body.theta"));
}

// Vertical climb. Given as in hover (ψ, x, y, z); ẋ_trim of z is −V_c.
TEST(TrimBookkeeping, VerticalClimb) {
  auto ac = quadrotor::Build();
  const TrimResult hover = Trim(*ac, TrimSpec{});
  TrimSpec spec;
  spec.condition.climb_rate = 1.0;
  const TrimResult r = Trim(*ac, spec, &hover.op);  // starting from the hover trim
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_EQ(Xdot(*ac, r.op, "body.z"), -1.0);
  EXPECT_EQ(Y(*ac, r.op, "body.climb_rate"), 1.0);
  // The body moves up at 1 m/s (kinematic rows: 1e-8 m/s).
  const Eigen::Vector3d v = EarthVelocity(*ac, r.op);
  EXPECT_NEAR(v[2], -1.0, 1e-7);
  EXPECT_NEAR(std::hypot(v[0], v[1]), 0.0, 1e-7);
  // Force balance along the vertical: the rotors carry the weight plus the
  // fuselage drag ½ ρ V_c² f_z (f_z = 0.02 m², ρ = ISA sea level, attitude level).
  // Body force row: ε m g = 1.5e-7 N; compared at 1e-6 N.
  const double rho = IsaDensity(0.0, 0.0);
  double thrust = 0.0;
  for (int k = 1; k <= 4; ++k) thrust += X(*ac, r.op, Rotor(k) + ".thrust");
  EXPECT_NEAR(thrust, 1.5 * ac->environment().gravity + 0.5 * rho * 1.0 * 0.02, 1e-6);
  // A climbing rotor sees a smaller blade angle of attack: it must turn faster
  // than in hover for (almost) the same thrust.
  EXPECT_GT(X(*ac, r.op, "rotor1.omega"), X(*ac, hover.op, "rotor1.omega"));
}

// Forward climb: V = 8 m/s along the flight path, climb 1 m/s:
// γ = asin(1/8), ẋ_trim = V (cos γ, 0, −sin γ).
TEST(TrimBookkeeping, ForwardClimb) {
  auto ac = quadrotor::Build();
  TrimSpec spec;
  spec.condition.airspeed = 8.0;
  spec.condition.climb_rate = 1.0;
  const TrimResult r = Trim(*ac, spec);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_NEAR(Y(*ac, r.op, "body.airspeed"), 8.0, 1e-7);  // kinematic rows, 1e-8 m/s each
  EXPECT_NEAR(Y(*ac, r.op, "body.climb_rate"), 1.0, 1e-14);  // −ẋ_z, set
  const Eigen::Vector3d v = EarthVelocity(*ac, r.op);
  EXPECT_NEAR(v[0], std::sqrt(64.0 - 1.0), 1e-7);
  EXPECT_NEAR(v[1], 0.0, 1e-7);
  EXPECT_NEAR(v[2], -1.0, 1e-7);
  EXPECT_NEAR(Y(*ac, r.op, "body.sideslip"), 0.0, 1e-9);  // target scale 0.01 rad
  EXPECT_LT(X(*ac, r.op, "body.theta"), 0.0);
}

// Sideslip: V = 6 m/s, β = 0.1 rad along course χ = 0.
TEST(TrimBookkeeping, Sideslip) {
  auto ac = quadrotor::Build();
  TrimSpec spec;
  spec.condition.airspeed = 6.0;
  spec.condition.sideslip = 0.1;
  const TrimResult r = Trim(*ac, spec);
  ASSERT_TRUE(r.converged) << r.message;
  // Target row scale 0.01 rad, ε = 1e-8 → |Δβ| < 1e-10; compared at 1e-9.
  EXPECT_NEAR(Y(*ac, r.op, "body.sideslip"), 0.1, 1e-9);
  EXPECT_NEAR(Y(*ac, r.op, "body.airspeed"), 6.0, 1e-7);
  const Eigen::Vector3d v = EarthVelocity(*ac, r.op);
  EXPECT_NEAR(v[0], 6.0, 1e-7);
  EXPECT_NEAR(v[1], 0.0, 1e-7);
  // Exact kinematics of the sideslip for a velocity along north:
  // V_B = R_EBᵀ (V, 0, 0) ⇒ sin β = sinφ sinθ cosψ − cosφ sinψ.
  const double ph = X(*ac, r.op, "body.phi"), th = X(*ac, r.op, "body.theta"),
               ps = X(*ac, r.op, "body.psi");
  EXPECT_NEAR(std::sin(0.1),
              std::sin(ph) * std::sin(th) * std::cos(ps) - std::cos(ph) * std::sin(ps), 1e-8);
  // So the nose points left of the course by about β (ψ ≈ −β + O(φ θ)).
  EXPECT_LT(ps, 0.0);
}

// Steady turn: V = 6 m/s, ψ̇ = 0.3 rad/s, zero sideslip, course north.
// Given: x, y, z; ẋ_trim = (V, 0, 0) for the position and 0.3 for ψ.
TEST(TrimBookkeeping, SteadyTurn) {
  auto ac = quadrotor::Build();
  const double speed = 6.0, turn = 0.3;
  TrimSpec spec;
  spec.condition.airspeed = speed;
  spec.condition.turn_rate = turn;
  const TrimResult r = Trim(*ac, spec);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_EQ(Xdot(*ac, r.op, "body.psi"), turn);
  EXPECT_NEAR(Y(*ac, r.op, "body.sideslip"), 0.0, 1e-9);
  const double g = ac->environment().gravity;
  const double ph = X(*ac, r.op, "body.phi"), th = X(*ac, r.op, "body.theta"),
               ps = X(*ac, r.op, "body.psi");

  // Body rates of a steady turn (φ̇ = θ̇ = 0): ω_B = R_EBᵀ (0, 0, ψ̇), i.e.
  // p = −ψ̇ sinθ, q = ψ̇ sinφ cosθ, r = ψ̇ cosφ cosθ (Euler rows, scale 1: 1e-8).
  EXPECT_NEAR(X(*ac, r.op, "body.p"), -turn * std::sin(th), 1e-7);
  EXPECT_NEAR(X(*ac, r.op, "body.q"), turn * std::sin(ph) * std::cos(th), 1e-7);
  EXPECT_NEAR(X(*ac, r.op, "body.r"), turn * std::cos(ph) * std::cos(th), 1e-7);

  // Exact force balance. With V̇ = 0 the body rows say F/m = ω × V − g_B, so in
  // earth axes R_EB F = m (ω_E × v_E − g_E) = m (0, V ψ̇, −g): the aerodynamic
  // force F (rotor loads + fuselage drag) supplies the centripetal force.
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  for (int k = 1; k <= 4; ++k)
    for (int i = 0; i < 3; ++i)
      force[i] += X(*ac, r.op, Rotor(k) + ".F" + std::string(1, "xyz"[i]));
  const Eigen::Vector3d vb(X(*ac, r.op, "body.u"), X(*ac, r.op, "body.v"), X(*ac, r.op, "body.w"));
  const Eigen::Vector3d f_area(0.01, 0.01, 0.02);  // quadrotor::Options{}.drag_area
  const double rho = IsaDensity(0.0, 0.0);
  force -= 0.5 * rho * vb.norm() * f_area.cwiseProduct(vb);  // still air: V_a = V
  const Eigen::Matrix3d reb = RotationEarthFromBody(ph, th, ps);
  const double m = 1.5;
  const Eigen::Vector3d fe = reb * force / m;
  // Body force rows balanced to ε g = 1e-7 m/s² per component; compared at 1e-6.
  EXPECT_NEAR(fe[0], 0.0, 1e-6);
  EXPECT_NEAR(fe[1], speed * turn, 1e-6);
  EXPECT_NEAR(fe[2], -g, 1e-6);

  // The bank angle. Writing R_EB = R_z(ψ) R_y(θ) R_x(φ) and taking the y and z
  // components of R_x(φ) F/m = R_y(θ)ᵀ R_z(ψ)ᵀ (0, Vψ̇, −g) gives exactly
  //     tan(φ + δ) = V ψ̇ cosψ / (g cosθ − V ψ̇ sinθ sinψ),
  // δ = atan2(F_y, −F_z) the tilt of the aerodynamic force from the body −z axis
  // in the body y-z plane (rotor side forces). Checked to the force-row accuracy
  // (1e-7 relative on F → ~1e-7 rad):
  const double delta = std::atan2(force[1], -force[2]);
  const double exact =
      std::atan2(speed * turn * std::cos(ps), g * std::cos(th) - speed * turn * std::sin(th) *
                                                                   std::sin(ps)) - delta;
  EXPECT_NEAR(ph, exact, 1e-6);
  // The textbook tan φ = V ψ̇ / g neglects δ, θ and ψ:
  //  - δ: a rigid rotor with uniform inflow and no precone has no side force in
  //    straight edgewise flow (classical blade-element result: the side force
  //    comes from coning and lateral inflow variation, neither present here), so
  //    δ only comes from the small body rates of the turn (≤ 0.3 rad/s against
  //    Ω R ≈ 80 m/s at the tips): |δ| < 1e-4 rad;
  //  - θ (nose down against the drag, |θ| < 0.05 rad): tan φ grows by 1/cosθ,
  //    moving φ by (θ²/2) sinφ cosφ ≤ 2.2e-4 rad;
  //  - ψ (≈ φ θ at zero sideslip, < 0.01 rad): cosψ − 1 and V ψ̇ sinθ sinψ / g
  //    change tan φ by < 1e-4 relative, i.e. < 2e-5 rad.
  // Total < 3.5e-4 rad: tolerance 5e-4 rad against the textbook formula, and
  // 1.5e-4 rad (δ and ψ only) once its 1/cosθ factor is kept.
  EXPECT_LT(std::abs(delta), 1e-4);
  EXPECT_LT(std::abs(th), 0.05);
  EXPECT_LT(std::abs(ps), 0.01);
  EXPECT_NEAR(ph, std::atan(speed * turn / g), 5e-4);
  EXPECT_NEAR(ph, std::atan(speed * turn / (g * std::cos(th))), 1.5e-4);
  EXPECT_GT(ph, 0.0);  // right turn, right bank
}

// Altitude: condition.altitude = 1000 m sets z = datum − h = −1000 m (given).
// In hover C_T is fixed (uniform inflow) and T = ρ A (ΩR)² C_T = m g / 4, so
// Ω ∝ 1/√ρ: Ω(1000 m)/Ω(0) = √(ρ(0)/ρ(1000 m)).
TEST(TrimBookkeeping, Altitude) {
  auto ac = quadrotor::Build();
  TrimSpec tight;
  tight.tolerance = 1e-11;  // as in the hover-speed test: Ω to ~1e-11 relative
  const TrimResult sea = Trim(*ac, tight);
  TrimSpec spec = tight;
  spec.condition.altitude = 1000.0;
  const TrimResult r = Trim(*ac, spec);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_EQ(X(*ac, r.op, "body.z"), -1000.0);
  EXPECT_NEAR(Y(*ac, r.op, "body.altitude"), 1000.0, 1e-12);
  const double ratio = std::sqrt(IsaDensity(0.0, 0.0) / IsaDensity(1000.0, 0.0));
  EXPECT_GT(ratio, 1.04);  // ρ drops ~9.3 % in the first kilometre: a real effect
  for (int k = 1; k <= 4; ++k)
    EXPECT_NEAR(X(*ac, r.op, Rotor(k) + ".omega") / X(*ac, sea.op, Rotor(k) + ".omega"), ratio,
                1e-9);
}

// Test stand: the clamped body has no flight condition; its twelve states are
// algebraic (x − x₀ = 0) and solved with the rotor's nine algebraic states.
// Given: nothing; ẋ_trim = 0.
TEST(TrimBookkeeping, TestStand) {
  auto ac = Stand(620.0);
  const TrimResult r = Trim(*ac, TrimSpec{});
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_EQ(static_cast<int>(r.unknown_names.size()), 21);  // 12 body + 9 rotor
  EXPECT_EQ(r.equation_names.size(), 21u);
  // The body stays at its clamped values: the rows x − x₀ are linear in their
  // own unknown and uncoupled, so the first Gauss-Newton step solves them to
  // round-off (~1e-16); 1e-9 is a generous bound.
  for (const char* s : {"body.u", "body.p", "body.phi", "body.z"})
    EXPECT_NEAR(X(*ac, r.op, s), 0.0, 1e-9) << s;
  EXPECT_GT(X(*ac, r.op, "rotor1.thrust"), 0.0);
  // The stand transmits the thrust as a body −z force (level ccw rotor).
  EXPECT_NEAR(X(*ac, r.op, "rotor1.Fz"), -X(*ac, r.op, "rotor1.thrust"), 1e-7);
  const std::string d = DescribeTrimProblem(*ac, TrimSpec{});
  const auto unknowns = Listed(d, "unknowns"), equations = Listed(d, "equations");
  EXPECT_EQ(unknowns.size(), 21u);
  EXPECT_TRUE(Has(unknowns, "body.z"));
  EXPECT_TRUE(Has(unknowns, "rotor1.lambda_i"));
  EXPECT_TRUE(Has(equations, "F(rotor1.thrust)"));
  // A flight condition needs a free body.
  TrimSpec fly;
  fly.condition.airspeed = 5.0;
  COLIBRI_EXPECT_THROW_WITH(Trim(*ac, fly), ConfigError, "needs a free rigid body", "clamped");
}

TEST(TrimBookkeeping, DescribeListsUnknownsAndEquations) {
  auto ac = quadrotor::Build();
  const std::string hover = DescribeTrimProblem(*ac, TrimSpec{});
  const auto u = Listed(hover, "unknowns"), e = Listed(hover, "equations");
  // 56 states − 4 given (ψ, x, y, z) + 4 inputs; 56 rows of F.
  EXPECT_EQ(static_cast<int>(u.size()), ac->num_states());
  EXPECT_EQ(static_cast<int>(e.size()), ac->num_states());
  for (const char* s : {"body.u", "body.theta", "rotor3.omega", "rotor2.lambda_i", "sas.ped", "lat",
                        "lon", "col", "ped"})
    EXPECT_TRUE(Has(u, s)) << s;
  for (const char* s : {"body.psi", "body.x", "body.y", "body.z"}) EXPECT_FALSE(Has(u, s)) << s;
  for (int i = 0; i < ac->num_states(); ++i)
    EXPECT_TRUE(Has(e, "F(" + ac->state(i).name + ")")) << ac->state(i).name;
  EXPECT_NE(hover.find("given: body.psi=0 body.x=0 body.y=0 body.z=0"), std::string::npos) << hover;

  TrimSpec fwd;
  fwd.condition.airspeed = 5.0;
  fwd.condition.turn_rate = 0.1;
  const std::string f = DescribeTrimProblem(*ac, fwd);
  EXPECT_TRUE(Has(Listed(f, "unknowns"), "body.psi"));
  EXPECT_TRUE(Has(Listed(f, "equations"), "body.sideslip"));  // "target body.sideslip"
  EXPECT_NE(f.find("xdot_trim: body.psi=0.1 body.x=5"), std::string::npos) << f;

  TrimSpec climb;
  climb.free_climb_rate = true;
  climb.fixed = {"col"};
  const auto ce = Listed(DescribeTrimProblem(*ac, climb), "equations");
  EXPECT_FALSE(Has(ce, "F(body.z)"));  // the dropped vertical-position row
  EXPECT_EQ(static_cast<int>(ce.size()), ac->num_states() - 1);
}

// ---------------------------------------------------------------------------
// 3. User targets and free parameters.
// ---------------------------------------------------------------------------

TEST(TrimTargets, StandThrustWithFreeCollectivePitch) {
  auto ac = Stand(620.0);
  const TrimResult base = Trim(*ac, TrimSpec{});
  const double t_base = X(*ac, base.op, "rotor1.thrust");
  TrimSpec spec;
  spec.free = {"rotor1.theta0"};
  spec.targets = {{"rotor1.thrust", 3.0}};
  const TrimResult r = Trim(*ac, spec);
  ASSERT_TRUE(r.converged) << r.message;
  // Target scale max(1, 3)·1e-3 → |ΔT| < 3e-11 N.
  EXPECT_NEAR(X(*ac, r.op, "rotor1.thrust"), 3.0, 1e-9);
  const double theta0 = P(*ac, r.op, "rotor1.theta0");
  // Thrust grows with pitch: less thrust than at the default 0.35 rad needs less pitch.
  EXPECT_EQ(theta0 < 0.35, 3.0 < t_base) << theta0 << " " << t_base;
  // Independent check: set the solved pitch and trim without a target.
  OperatingPoint guess = ac->DefaultOperatingPoint();
  guess.p[ac->ParamIndex("rotor1.theta0")] = theta0;
  const TrimResult check = Trim(*ac, TrimSpec{}, &guess);
  // Thrust row ε force_ref ≈ 4e-8 N; compared at 1e-7 N.
  EXPECT_NEAR(X(*ac, check.op, "rotor1.thrust"), 3.0, 1e-7);
}

TEST(TrimTargets, OutputTarget) {
  auto ac = Stand(620.0);
  TrimSpec spec;
  spec.free = {"rotor1.theta0"};
  spec.targets = {{"rotor1.ct_over_sigma", 0.08}};
  const TrimResult r = Trim(*ac, spec);
  ASSERT_TRUE(r.converged) << r.message;
  // Target scale 1e-3 → |Δ(C_T/σ)| < 1e-11; compared at 1e-9.
  EXPECT_NEAR(Y(*ac, r.op, "rotor1.ct_over_sigma"), 0.08, 1e-9);
  // The same number by hand: C_T/σ = T / (ρ π R² (ΩR)² σ), σ = N_b c / (π R).
  const double radius = 0.127, sigma = 2 * 0.02 / (M_PI * radius);
  const double tip = 620.0 * radius;
  const double ct = X(*ac, r.op, "rotor1.thrust") /
                    (IsaDensity(0.0, 0.0) * M_PI * radius * radius * tip * tip);
  EXPECT_NEAR(ct / sigma, 0.08, 1e-9);
}

TEST(TrimTargets, FreeClimbRateWithFixedCollective) {
  auto ac = quadrotor::Build();
  const TrimResult hover = Trim(*ac, TrimSpec{});
  OperatingPoint guess = hover.op;
  const int icol = ac->InputIndex("col");
  const double col = hover.op.u[icol] + 0.2;  // +20 rad/s on every rotor
  guess.u[icol] = col;
  TrimSpec spec;
  spec.fixed = {"col"};
  spec.free_climb_rate = true;
  const TrimResult r = Trim(*ac, spec, &guess);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_EQ(r.op.u[icol], col);  // fixed at its guess
  EXPECT_FALSE(Has(r.unknown_names, "col"));
  EXPECT_FALSE(Has(r.equation_names, "F(body.z)"));
  const double climb = Y(*ac, r.op, "body.climb_rate");
  EXPECT_EQ(climb, -Xdot(*ac, r.op, "body.z"));
  EXPECT_GT(climb, 0.1);  // more collective climbs
  // The reported ẋ_z closes the dropped row too: the whole of F is zero.
  EXPECT_LT(ScaledResidualNorm(*ac, r.op), spec.tolerance);
  // Consistency: trimming the climb rate found as a condition needs the same
  // collective. The col error is ΔΩ/100 with ΔΩ ≈ ε Ω ~ 1e-5 rad/s → 1e-7; 1e-6.
  TrimSpec cond;
  cond.condition.climb_rate = climb;
  const TrimResult c = Trim(*ac, cond, &hover.op);
  ASSERT_TRUE(c.converged) << c.message;
  EXPECT_NEAR(c.op.u[icol], col, 1e-6);
}

// ---------------------------------------------------------------------------
// 4. Converged means the scaled residual is below the tolerance.
// ---------------------------------------------------------------------------

TEST(TrimConvergence, ResidualNormIsTheScaledResidualOfTheTrimmedPoint) {
  auto ac = quadrotor::Build();
  for (double speed : {0.0, 7.0}) {
    TrimSpec spec;
    spec.condition.airspeed = speed;
    const TrimResult r = Trim(*ac, spec);
    ASSERT_TRUE(r.converged) << r.message;
    EXPECT_LT(r.residual_norm, spec.tolerance);
    // Recompute ‖ε‖∞ at the returned point, with the SAS engaged again (its
    // references are the trimmed states, so its term vanishes): rows of F over
    // residual_scale, plus the sideslip target over its 0.01 rad scale.
    const Eigen::VectorXd f = ac->Residual(r.op);
    double worst = 0.0;
    for (int i = 0; i < ac->num_states(); ++i) {
      const double e = f[i] / ac->state(i).residual_scale;
      worst = std::max(worst, std::abs(e));
      // The reported per-equation residuals are these rows, in state order.
      EXPECT_NEAR(r.residuals[i], e, 1e-3 * spec.tolerance) << ac->state(i).name;
    }
    if (speed > 0.0) {
      const double beta = (Y(*ac, r.op, "body.sideslip") - 0.0) / 0.01;
      worst = std::max(worst, std::abs(beta));
      EXPECT_NEAR(r.residuals[ac->num_states()], beta, 1e-3 * spec.tolerance);
    }
    // Same number, computed twice: agreement far below the tolerance.
    EXPECT_NEAR(worst, r.residual_norm, 1e-3 * spec.tolerance);
    EXPECT_NE(r.message.find("trim converged"), std::string::npos);
  }
}

TEST(TrimConvergence, StoppingIsNotConverging) {
  auto ac = quadrotor::Build();
  // One iteration from the default guess cannot reach 1e-8 at 7 m/s.
  TrimSpec few;
  few.condition.airspeed = 7.0;
  few.max_iterations = 1;
  few.throw_on_failure = false;
  const TrimResult a = Trim(*ac, few);
  EXPECT_FALSE(a.converged);
  EXPECT_GE(a.residual_norm, few.tolerance);
  EXPECT_NE(a.message.find("did not converge"), std::string::npos);
  // Ceres converges (its own tolerances) but the residual cannot reach 1e-30:
  // machine precision on rows of order one is ~1e-16.
  TrimSpec strict;
  strict.tolerance = 1e-30;
  strict.throw_on_failure = false;
  const TrimResult b = Trim(*ac, strict);
  EXPECT_FALSE(b.converged);
  EXPECT_LT(b.residual_norm, 1e-8);  // a good trim by the default standard …
  EXPECT_NE(b.message.find("did not converge"), std::string::npos);  // … but not this one
}

// ---------------------------------------------------------------------------
// 5. Failures.
// ---------------------------------------------------------------------------

TEST(TrimFailure, TooHeavyToHoverWithinTheEffectorLimits) {
  // 15 kg needs Ω ≈ 620 √10 ≈ 1960 rad/s, beyond the mixer's 1200 rad/s limit.
  quadrotor::Options o;
  o.mass = 15.0;
  auto ac = quadrotor::Build(o);
  std::string thrown;
  try {
    Trim(*ac, TrimSpec{});
    ADD_FAILURE() << "the trim converged";
  } catch (const SolverError& e) {
    thrown = e.what();
  }
  EXPECT_NE(thrown.find("did not converge"), std::string::npos) << thrown;
  EXPECT_NE(thrown.find("upper limit"), std::string::npos) << thrown;
  EXPECT_NE(thrown.find(".omega at upper limit 1200"), std::string::npos) << thrown;
  EXPECT_NE(thrown.find("F(body."), std::string::npos) << thrown;

  TrimSpec quiet;
  quiet.throw_on_failure = false;
  const TrimResult r = Trim(*ac, quiet);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.message, thrown);
  bool omega_at_limit = false;
  for (const auto& a : r.active_limits)
    for (int k = 1; k <= 4; ++k)
      omega_at_limit |= a.rfind(Rotor(k) + ".omega at upper limit", 0) == 0;
  EXPECT_TRUE(omega_at_limit);
  // The limited speeds really are at the limit (Ceres honours the bounds).
  for (int k = 1; k <= 4; ++k) EXPECT_LE(X(*ac, r.op, Rotor(k) + ".omega"), 1200.0);
}

TEST(TrimFailure, NonSquareProblems) {
  auto ac = quadrotor::Build();
  TrimSpec extra_free;
  extra_free.free = {"rotor1.theta0"};  // an unknown without an equation
  // 56 equations before issue 9, plus the speed-loop rows of the four
  // control-mode rotors (rotor_common.hpp): 60; the unknowns likewise.
  COLIBRI_EXPECT_THROW_WITH(Trim(*ac, extra_free), ConfigError, "not square", "61 unknowns",
                            "60 equations", "Add targets or fix unknowns");
  TrimSpec extra_fixed;
  extra_fixed.fixed = {"col"};  // an equation without an unknown
  COLIBRI_EXPECT_THROW_WITH(Trim(*ac, extra_fixed), ConfigError, "not square", "59 unknowns",
                            "60 equations", "Free more unknowns");
  TrimSpec extra_target;
  extra_target.targets = {{"rotor1.thrust", 3.0}};
  COLIBRI_EXPECT_THROW_WITH(Trim(*ac, extra_target), ConfigError, "not square");
  // Describing a problem that is not square explains it instead of throwing:
  // the fixed collective leaves an equation without an unknown, and undoing
  // that is the first remedy offered.
  const std::string described = DescribeTrimProblem(*ac, extra_fixed);
  EXPECT_NE(described.find("not square: 59 unknowns but 60 equations"), std::string::npos)
      << described;
  EXPECT_NE(described.find("to make the problem square, one of:\n    drop --fix col"),
            std::string::npos)
      << described;
}

TEST(TrimFailure, UnknownNames) {
  auto ac = quadrotor::Build();
  TrimSpec a;
  a.free = {"rotor9.theta0"};
  COLIBRI_EXPECT_THROW_WITH(Trim(*ac, a), ConfigError, "'rotor9.theta0'");
  TrimSpec b;
  b.fixed = {"colective"};
  COLIBRI_EXPECT_THROW_WITH(Trim(*ac, b), ConfigError, "'colective'");
  TrimSpec c;
  c.free = {"rotor1.theta0"};
  c.targets = {{"rotor1.thrustt", 3.0}};
  COLIBRI_EXPECT_THROW_WITH(Trim(*ac, c), ConfigError, "'rotor1.thrustt'");
  TrimSpec d;
  d.body = "fuselage";
  d.condition.airspeed = 3.0;
  COLIBRI_EXPECT_THROW_WITH(Trim(*ac, d), ConfigError, "'fuselage'");
}

// ---------------------------------------------------------------------------
// 6. SAS references.
// ---------------------------------------------------------------------------

TEST(TrimSas, ReferencesAreTheTrimmedStatesAndEngagementIsKept) {
  auto ac = quadrotor::Build();
  TrimSpec turn;
  turn.condition.airspeed = 6.0;
  turn.condition.turn_rate = 0.3;  // every fed-back state is non-zero in a turn
  const TrimResult r = Trim(*ac, turn);
  ASSERT_TRUE(r.converged) << r.message;
  for (const char* s : {"body.p", "body.q", "body.r", "body.phi", "body.theta"}) {
    EXPECT_NE(X(*ac, r.op, s), 0.0) << s;
    EXPECT_EQ(P(*ac, r.op, std::string("sas.ref.") + s), X(*ac, r.op, s)) << s;
  }
  EXPECT_EQ(P(*ac, r.op, "sas.engage"), 1.0);
  // With the SAS term zero the augmented signals equal the pilot inputs.
  for (const char* in : {"lat", "lon", "col", "ped"})
    EXPECT_NEAR(X(*ac, r.op, std::string("sas.") + in), r.op.u[ac->InputIndex(in)], 1e-9) << in;

  // A guess with the SAS off keeps it off.
  OperatingPoint off = ac->DefaultOperatingPoint();
  off.p[ac->ParamIndex("sas.engage")] = 0.0;
  const TrimResult r_off = Trim(*ac, turn, &off);
  EXPECT_EQ(P(*ac, r_off.op, "sas.engage"), 0.0);

  // The trim is solved with the SAS term zero: the same states as the aircraft
  // without a SAS (both at ε = 1e-8; rotor speeds to ~1e-8 · 620; 1e-5 rad/s).
  quadrotor::Options bare;
  bare.sas = false;
  auto ac_bare = quadrotor::Build(bare);
  const TrimResult b = Trim(*ac_bare, turn);
  for (int k = 1; k <= 4; ++k)
    EXPECT_NEAR(X(*ac, r.op, Rotor(k) + ".omega"), X(*ac_bare, b.op, Rotor(k) + ".omega"), 1e-5);
  EXPECT_NEAR(X(*ac, r.op, "body.phi"), X(*ac_bare, b.op, "body.phi"), 1e-7);
}

// ---------------------------------------------------------------------------
// 7. Free derivatives (TrimSpec::free_derivatives).
// ---------------------------------------------------------------------------

// A battery's state of charge s (dimensionless, 0…1): a first-order state
// drained by the current it delivers, Q_c ṡ = −I, with
//     I = I_0 + Σ_k Q_k Ω_k / (η V)
// (a constant base current I_0 for the avionics plus the electrical power of
// each rotor's shaft power Q_k Ω_k at efficiency η, at pack voltage V). Q_k
// and Ω_k are read by name (a rotor's torque state and its speed, a state or
// a parameter). Its row cannot vanish at ṡ = 0 while I > 0, and does not
// depend on s: the state that a trim must leave drifting.
class Battery final : public Block {
 public:
  struct Load {
    std::string torque, speed;
  };
  Battery(std::vector<Load> loads, double capacity, double voltage, double efficiency,
          double base_current)
      : Block("battery"), n_(static_cast<int>(loads.size())) {
    StateSpec s;
    s.name = "battery.soc";
    s.unit = "-";
    s.initial = 0.8;
    s.scale = 1.0;
    s.residual_scale = 1e-5;  // 1/s: a typical drain rate (hours per charge)
    DeclareState(s);
    DeclareParam({"battery.capacity", "C", capacity, "charge when full"});
    DeclareParam({"battery.voltage", "V", voltage, "pack voltage"});
    DeclareParam({"battery.efficiency", "-", efficiency, "motor and ESC efficiency"});
    DeclareParam({"battery.base_current", "A", base_current, "avionics current"});
    for (const Load& l : loads) {
      DeclareRef(l.torque);
      DeclareRef(l.speed);
    }
  }
  std::string type_name() const override { return "Battery"; }
  template <typename T>
  void Residual(const EvalContext&, const LocalView<T>& in, T* r) const {
    T current = in.p(3);
    for (int k = 0; k < n_; ++k) current += in.ref(2 * k) * in.ref(2 * k + 1) / (in.p(2) * in.p(1));
    r[0] = in.xdot(0) + current / in.p(0);
  }
  template <typename T>
  void Outputs(const EvalContext&, const LocalView<T>&, T*) const {}
  COLIBRI_AUTODIFF_BLOCK()
  int n_;
};
COLIBRI_DEFINE_AUTODIFF_BLOCK(Battery)

// Battery of the tests: 5 Ah = 18000 C, 14.8 V (4 cells), η = 0.8, I_0 = 0.5 A.
constexpr double kCapacity = 18000.0, kVoltage = 14.8, kEfficiency = 0.8, kBaseCurrent = 0.5;

// The test stand (Stand above) with that battery powering its rotor.
std::unique_ptr<Aircraft> StandWithBattery(double omega) {
  auto ac = std::make_unique<Aircraft>();
  RigidBodyConfig body;
  body.mass = 1.5;
  body.inertia = Eigen::Vector3d(0.029, 0.029, 0.055).asDiagonal();
  body.clamped = true;
  body.load_sources = {"rotor1"};
  ac->Add(std::make_unique<RigidBody>(body));
  DiskRotorConfig rotor = quadrotor::RotorConfig("rotor1", quadrotor::kArm, quadrotor::kArm,
                                                 RotationSense::kCcw, quadrotor::Options{});
  rotor.speed = SpeedSource::Constant(omega);
  ac->Add(std::make_unique<DiskRotor>(rotor));
  ac->Add(std::make_unique<Battery>(std::vector<Battery::Load>{{"rotor1.torque", "rotor1.omega"}},
                                    kCapacity, kVoltage, kEfficiency, kBaseCurrent));
  ac->Finalize();
  return ac;
}

TEST(TrimFreeDerivatives, StateOfChargeDrainsAtTheCurrentOverTheCapacity) {
  auto ac = StandWithBattery(600.0);
  // Without a free derivative there is no trim: F(battery.soc) = I/Q_c ≠ 0
  // whatever s is (scaled by 1e-5 1/s: about 17).
  TrimSpec plain;
  plain.throw_on_failure = false;
  const TrimResult fails = Trim(*ac, plain);
  EXPECT_FALSE(fails.converged);
  EXPECT_NE(fails.message.find("F(battery.soc)"), std::string::npos) << fails.message;

  TrimSpec spec;
  spec.free_derivatives = {"battery.soc"};
  const TrimResult r = Trim(*ac, spec);
  ASSERT_TRUE(r.converged) << r.message;
  // The state is held at its guess (the declared 0.8) and its derivative is
  // an unknown; the problem is square with the state's own row kept.
  EXPECT_EQ(X(*ac, r.op, "battery.soc"), 0.8);
  EXPECT_FALSE(Has(r.unknown_names, "battery.soc"));
  EXPECT_TRUE(Has(r.unknown_names, "d/dt(battery.soc)"));
  EXPECT_TRUE(Has(r.equation_names, "F(battery.soc)"));
  EXPECT_EQ(r.unknown_names.size(), r.equation_names.size());
  // ṡ = −I/Q_c, I = I_0 + Q Ω/(η V) with the trimmed rotor torque Q (the
  // stand's constant 600 rad/s). The battery row is held to ε · 1e-5 1/s =
  // 1e-13 1/s of this balance at the trimmed Q; |ṡ| ≈ 1.7e-4 1/s, compared
  // at 1e-12 1/s.
  const double q = X(*ac, r.op, "rotor1.torque");
  EXPECT_GT(q, 0.0);
  const double current = kBaseCurrent + q * 600.0 / (kEfficiency * kVoltage);
  const double expected = -current / kCapacity;
  ASSERT_EQ(r.free_derivatives.size(), 1u);
  EXPECT_EQ(r.free_derivatives[0].first, "battery.soc");
  EXPECT_NEAR(r.free_derivatives[0].second, expected, 1e-12);
  EXPECT_EQ(r.free_derivatives[0].second, Xdot(*ac, r.op, "battery.soc"));  // the same number
  // The rotor's trim is untouched by the battery (it only reads the rotor):
  // the thrust and torque of the stand without one, to the trims' 1e-8.
  auto bare = Stand(600.0);
  const TrimResult b = Trim(*bare, TrimSpec{});
  ASSERT_TRUE(b.converged) << b.message;
  EXPECT_NEAR(q, X(*bare, b.op, "rotor1.torque"), 1e-9);
  // The trimmed point is consistent: F(ẋ_trim, x, u, p) = 0 with the
  // reported ẋ, every row to the trim tolerance.
  EXPECT_LT(ScaledResidualNorm(*ac, r.op), spec.tolerance);
  // The message and the problem description name it.
  EXPECT_NE(r.message.find("d/dt(battery.soc) = "), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("1/s"), std::string::npos) << r.message;
  const std::string text = DescribeTrimProblem(*ac, spec);
  EXPECT_EQ(Listed(text, "free derivatives"), std::vector<std::string>{"battery.soc"}) << text;
  EXPECT_TRUE(Has(Listed(text, "unknowns"), "d/dt(battery.soc)")) << text;
  EXPECT_NE(text.find("battery.soc=0.8"), std::string::npos) << text;  // among the given
}

TEST(TrimFreeDerivatives, ABaseCurrentAloneGivesMinusCurrentOverCapacity) {
  // A battery that only feeds a 2 A base load, on no airframe at all:
  // ṡ = −2/18000 = −1/9000 1/s exactly (one linear row; ε · 1e-5 1/s = 1e-13).
  auto ac = std::make_unique<Aircraft>();
  ac->Add(std::make_unique<Battery>(std::vector<Battery::Load>{}, kCapacity, kVoltage,
                                    kEfficiency, 2.0));
  ac->Finalize();
  TrimSpec spec;
  spec.free_derivatives = {"battery.soc"};
  const TrimResult r = Trim(*ac, spec);
  ASSERT_TRUE(r.converged) << r.message;
  ASSERT_EQ(r.free_derivatives.size(), 1u);
  EXPECT_NEAR(r.free_derivatives[0].second, -1.0 / 9000.0, 1e-13);
}

TEST(TrimFreeDerivatives, ClimbRateThroughBodyZWithAVerticalSpeedTarget) {
  // Hover with body.z's derivative free and the vertical body speed given as a
  // target, w = −2 m/s: ż_d is solved from the kinematic row
  //     ż_d = −sin θ u + sin φ cos θ v + cos φ cos θ w,
  // and by the X layout's symmetry u = v = 0 and φ = θ = 0, so ż_d = w = −2 m/s
  // (a 2 m/s climb). The collective is an unknown (the target's equation
  // replaces the dropped ż_trim).
  auto ac = quadrotor::Build();
  const TrimResult hover = Trim(*ac, TrimSpec{});
  TrimSpec spec;
  spec.free_derivatives = {"body.z"};
  spec.targets = {{"body.w", -2.0}};
  const TrimResult r = Trim(*ac, spec, &hover.op);
  ASSERT_TRUE(r.converged) << r.message;
  // Kinematic row (scale 1 m/s) to 1e-8, target w to 1e-8 · 2e-3, attitude
  // to ~1e-9 rad: ż_d = −2 m/s to 1e-7.
  ASSERT_EQ(r.free_derivatives.size(), 1u);
  EXPECT_NEAR(r.free_derivatives[0].second, -2.0, 1e-7);
  EXPECT_NEAR(Y(*ac, r.op, "body.climb_rate"), 2.0, 1e-7);
  EXPECT_EQ(X(*ac, r.op, "body.z"), hover.op.x[ac->StateIndex("body.z")]);  // held
  EXPECT_LT(ScaledResidualNorm(*ac, r.op), spec.tolerance);
  // The same climb trimmed as a flight condition (climb_rate = 2 m/s) needs the
  // same collective: col to ΔΩ/100 with ΔΩ ≈ ε · 620 rad/s → 1e-7; at 1e-6.
  TrimSpec cond;
  cond.condition.climb_rate = 2.0;
  const TrimResult c = Trim(*ac, cond, &hover.op);
  ASSERT_TRUE(c.converged) << c.message;
  EXPECT_NEAR(r.op.u[ac->InputIndex("col")], c.op.u[ac->InputIndex("col")], 1e-6);
}

TEST(TrimFreeDerivatives, FixedCollectiveAboveHoverClimbsAsFreeClimbRateSays) {
  // The collective fixed 0.2 above hover (+20 rad/s on every rotor) and the
  // vertical speed left free through body.z's derivative: the aircraft climbs
  // steadily with ż_d = w (level, by symmetry; body.w is not zero in body
  // axes), where the rotors carry the weight plus the fuselage drag
  // ½ ρ V_c² f_z (f_z = 0.02 m², ISA sea level at z = 0). free_climb_rate
  // reaches the same point another way (it drops F(body.z) instead of adding
  // an unknown): the two must agree.
  auto ac = quadrotor::Build();
  const TrimResult hover = Trim(*ac, TrimSpec{});
  OperatingPoint guess = hover.op;
  const int icol = ac->InputIndex("col");
  guess.u[icol] = hover.op.u[icol] + 0.2;
  TrimSpec spec;
  spec.fixed = {"col"};
  spec.free_derivatives = {"body.z"};
  const TrimResult r = Trim(*ac, spec, &guess);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_TRUE(Has(r.equation_names, "F(body.z)"));  // kept, unlike free_climb_rate
  EXPECT_TRUE(Has(r.unknown_names, "d/dt(body.z)"));
  const double zdot = Xdot(*ac, r.op, "body.z");
  EXPECT_LT(zdot, -0.1);  // more collective climbs
  // ż_d = w at level attitude (kinematic row to 1e-8, φ, θ ~1e-9 rad): 1e-7.
  EXPECT_NEAR(zdot, X(*ac, r.op, "body.w"), 1e-7);
  EXPECT_NEAR(EarthVelocity(*ac, r.op)[2], zdot, 1e-7);
  // Vertical force balance: Σ T = m g + ½ ρ ż² f_z (body force row ε m g =
  // 1.5e-7 N; compared at 1e-6 N).
  double thrust = 0.0;
  for (int k = 1; k <= 4; ++k) thrust += X(*ac, r.op, Rotor(k) + ".thrust");
  EXPECT_NEAR(thrust, 1.5 * ac->environment().gravity + 0.5 * IsaDensity(0.0, 0.0) * zdot * zdot * 0.02,
              1e-6);
  EXPECT_LT(ScaledResidualNorm(*ac, r.op), spec.tolerance);
  // free_climb_rate: both trims hold their rows to 1e-8; the climb rates agree
  // to ~1e-8 / (∂F/∂V_c) — compared at 1e-6 m/s.
  TrimSpec other;
  other.fixed = {"col"};
  other.free_climb_rate = true;
  const TrimResult o = Trim(*ac, other, &guess);
  ASSERT_TRUE(o.converged) << o.message;
  EXPECT_NEAR(zdot, Xdot(*ac, o.op, "body.z"), 1e-6);
}

TEST(TrimFreeDerivatives, BadNamesAreConfigErrorsSayingWhy) {
  auto ac = StandWithBattery(600.0);
  auto with = [](std::vector<std::string> names) {
    TrimSpec s;
    s.free_derivatives = std::move(names);
    return s;
  };
  COLIBRI_EXPECT_THROW_WITH(Trim(*ac, with({"battery.charge"})), ConfigError,
                            "'battery.charge'", "no state has that name");
  COLIBRI_EXPECT_THROW_WITH(Trim(*ac, with({"rotor1.thrust"})), ConfigError, "'rotor1.thrust'",
                            "algebraic");
  COLIBRI_EXPECT_THROW_WITH(Trim(*ac, with({"battery.voltage"})), ConfigError,
                            "'battery.voltage'", "parameter, not a state");
  COLIBRI_EXPECT_THROW_WITH(Trim(*ac, with({"battery.soc", "battery.soc"})), ConfigError,
                            "'battery.soc'", "twice");
  // A clamped body's states are algebraic.
  COLIBRI_EXPECT_THROW_WITH(Trim(*ac, with({"body.z"})), ConfigError, "'body.z'", "algebraic");
  TrimSpec fixed = with({"battery.soc"});
  fixed.fixed = {"battery.soc"};
  COLIBRI_EXPECT_THROW_WITH(Trim(*ac, fixed), ConfigError, "'battery.soc'", "also fixed");
  TrimSpec freed = with({"battery.soc"});
  freed.free = {"battery.soc"};
  COLIBRI_EXPECT_THROW_WITH(Trim(*ac, freed), ConfigError, "'battery.soc'", "also freed");
  TrimSpec target = with({"battery.soc"});
  target.targets = {{"battery.soc", 0.5}};
  COLIBRI_EXPECT_THROW_WITH(Trim(*ac, target), ConfigError, "'battery.soc'", "also a target");
  // Describing the problem checks the same.
  COLIBRI_EXPECT_THROW_WITH(DescribeTrimProblem(*ac, with({"battery.charge"})), ConfigError,
                            "'battery.charge'");

  auto quad = quadrotor::Build();
  COLIBRI_EXPECT_THROW_WITH(Trim(*quad, with({"col"})), ConfigError, "'col'",
                            "pilot input, not a state");
  TrimSpec climb = with({"body.z"});
  climb.fixed = {"col"};
  climb.free_climb_rate = true;
  COLIBRI_EXPECT_THROW_WITH(Trim(*quad, climb), ConfigError, "'body.z'", "free_climb_rate");
  // A free derivative adds an unknown: without a matching fixed input or
  // target the problem is not square, and the count says so (60 + 1).
  COLIBRI_EXPECT_THROW_WITH(Trim(*quad, with({"body.z"})), ConfigError, "not square",
                            "61 unknowns", "60 equations");
}

// ---------------------------------------------------------------------------
// 8. Progress (TrimSpec::progress).
// ---------------------------------------------------------------------------

// The iteration number in a report's detail "iteration k, ...", or -1.
int IterationOf(const ProgressReport& r) {
  int k = -1;
  return std::sscanf(r.detail.c_str(), "iteration %d", &k) == 1 ? k : -1;
}

TEST(TrimProgress, EachIterationIsReportedThenTheEnd) {
  auto ac = quadrotor::Build();
  TrimSpec spec;
  spec.condition.airspeed = 7.0;  // a few iterations from the default guess
  std::vector<ProgressReport> reports;
  spec.progress = [&](const ProgressReport& r) { reports.push_back(r); };
  const TrimResult r = Trim(*ac, spec);
  ASSERT_TRUE(r.converged) << r.message;
  // One report per Ceres iteration (0 … iterations: the initial point and
  // each step), numbered in order, then one `finished` report.
  ASSERT_EQ(reports.size(), static_cast<size_t>(r.iterations) + 2);
  for (size_t k = 0; k + 1 < reports.size(); ++k) {
    EXPECT_EQ(reports[k].task, "trim");
    EXPECT_FALSE(reports[k].finished);
    EXPECT_LT(reports[k].fraction, 0.0);  // an iteration count is no fraction
    EXPECT_EQ(IterationOf(reports[k]), static_cast<int>(k)) << reports[k].detail;
    EXPECT_NE(reports[k].detail.find("|eps|inf"), std::string::npos) << reports[k].detail;
  }
  EXPECT_TRUE(reports.back().finished);
  EXPECT_EQ(reports.back().task, "trim");
  EXPECT_EQ(reports.back().fraction, 1.0);
  EXPECT_NE(reports.back().detail.find("converged"), std::string::npos);
  // The last iteration's |eps|inf is the result's (same evaluation, printed
  // with 3 digits: compared at 1 % of it).
  double last = -1.0;
  ASSERT_EQ(std::sscanf(reports[reports.size() - 2].detail.c_str(),
                        "iteration %*d, |eps|inf %lf", &last), 1);
  EXPECT_NEAR(last, r.residual_norm, 0.01 * r.residual_norm);
  // Watching changes nothing: the same trim without a callback (null, the
  // default) gives the same point, bit for bit.
  spec.progress = nullptr;
  const TrimResult quiet = Trim(*ac, spec);
  EXPECT_EQ(quiet.iterations, r.iterations);
  EXPECT_EQ(quiet.op.x, r.op.x);
  EXPECT_EQ(quiet.op.u, r.op.u);
}

TEST(TrimProgress, AFailedTrimStillEndsItsReports) {
  quadrotor::Options heavy;
  heavy.mass = 15.0;  // cannot hover within the speed limits (TrimFailure above)
  auto ac = quadrotor::Build(heavy);
  TrimSpec spec;
  int finished = 0;
  std::string last;
  spec.progress = [&](const ProgressReport& r) {
    finished += r.finished ? 1 : 0;
    last = r.detail;
  };
  EXPECT_THROW(Trim(*ac, spec), SolverError);
  EXPECT_EQ(finished, 1);
  EXPECT_NE(last.find("did not converge"), std::string::npos) << last;
}

}  // namespace
}  // namespace colibri
