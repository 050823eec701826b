// Verification of the time marching (src/solvers/simulate.cpp): closed-form
// rigid-body motions, the rotor drive reaction, the quadrotor's yaw response to
// differential RPM, input breakpoints, the linear-solver seam, parameter
// signals, the failure path and the CSV output.
//
// Tolerances. IDA keeps the weighted RMS norm of each step's local error below
// one, with weight 1/(rtol |x_i| + atol · scale_i) (SimulationOptions). Where a
// closed form is compared, the run uses tight tolerances (rtol = atol = 1e-10)
// and the comparison allows the global error that a few thousand such steps can
// accumulate; the number is derived next to each comparison.

#include "colibri/solvers/simulate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "colibri/colibri.hpp"
#include "quadrotor.hpp"
#include "support/matchers.hpp"

namespace colibri {
namespace {

std::string Rotor(int k) { return "rotor" + std::to_string(k); }

TrimResult HoverTrim(const Aircraft& ac) {
  TrimSpec spec;
  spec.tolerance = 1e-11;  // an equilibrium far more exact than any tolerance below
  return Trim(ac, spec);
}

// A free rigid body with no loads, optionally without gravity.
std::unique_ptr<Aircraft> BareBody(const Eigen::Matrix3d& inertia, double gravity) {
  auto ac = std::make_unique<Aircraft>();
  RigidBodyConfig body;
  body.mass = 2.0;
  body.inertia = inertia;
  ac->Add(std::make_unique<RigidBody>(body));
  ac->environment().gravity = gravity;
  ac->Finalize();
  return ac;
}

// How far a state may drift in `duration` seconds of a run that starts at an
// exact equilibrium. The exact solution is constant, so every local error
// estimate is zero up to the trim residual (1e-11) and round-off; what can move
// the states is IDA's Newton iteration, which stops once its correction is
// below the weighted tolerance rtol |x| + atol · scale (its "local tolerance").
// So each state stays within one local tolerance — except the kinematic
// integrals of rates that nothing feeds back (the SAS has no heading or
// position loop): ψ integrates r, and x, y, z integrate the velocities, each
// bounded by its own local tolerance, over the run.
double DriftBound(const Aircraft& ac, const OperatingPoint& eq, int i,
                  const SimulationOptions& o, double duration) {
  auto local = [&](int j) {
    return o.relative_tolerance * std::abs(eq.x[j]) + o.absolute_tolerance * ac.state(j).scale;
  };
  const std::string& name = ac.state(i).name;
  double bound = local(i);
  if (name == "body.psi") bound += duration * local(ac.StateIndex("body.r"));
  if (name == "body.x" || name == "body.y" || name == "body.z") {
    double v = 0.0;
    for (const char* s : {"body.u", "body.v", "body.w"}) v += local(ac.StateIndex(s));
    bound += duration * v;
  }
  return bound;
}

SimulationOptions Tight(double duration, double interval) {
  SimulationOptions o;
  o.duration = duration;
  o.output_interval = interval;
  o.relative_tolerance = 1e-10;
  o.absolute_tolerance = 1e-10;
  return o;
}

// ---------------------------------------------------------------------------
// 1. Hover from a trim stays put.
// ---------------------------------------------------------------------------

TEST(SimulateHover, TrimIsAnEquilibriumFor5Seconds) {
  auto ac = quadrotor::Build();  // SAS on: the attitude is stabilized
  const TrimResult h = HoverTrim(*ac);
  SimulationOptions o;  // default IDA tolerances rtol = atol = 1e-6
  o.duration = 5.0;
  o.output_interval = 0.1;
  const TimeHistory th = Simulate(*ac, h.op, {}, o);
  ASSERT_EQ(th.time.size(), 51u);
  EXPECT_DOUBLE_EQ(th.time.back(), 5.0);
  // Every sample within DriftBound (derived above).
  for (int i = 0; i < ac->num_states(); ++i) {
    const double drift = (th.x.col(i).array() - h.op.x[i]).abs().maxCoeff();
    EXPECT_LE(drift, DriftBound(*ac, h.op, i, o, o.duration)) << ac->state(i).name;
  }
}

// ---------------------------------------------------------------------------
// 2. Free fall from rest.
// ---------------------------------------------------------------------------

TEST(SimulateRigidBody, GravityDrop) {
  auto ac = BareBody(Eigen::Vector3d(0.1, 0.1, 0.2).asDiagonal(), 9.80665);
  const OperatingPoint rest = ac->DefaultOperatingPoint();  // at rest, level, at the origin
  const TimeHistory th = Simulate(*ac, rest, {}, Tight(2.0, 0.1));
  const double g = 9.80665;
  const Eigen::VectorXd w = th.Series("body.w"), z = th.Series("body.z"), u = th.Series("body.u");
  for (size_t k = 0; k < th.time.size(); ++k) {
    const double t = th.time[k];
    const long i = static_cast<long>(k);
    // ẇ = g, ż = w: w = g t, z = ½ g t². The solution is a polynomial of degree 2,
    // which BDF of order ≥ 2 reproduces exactly; only the first order-1 steps
    // carry a local error, held by IDA below rtol |z| + atol = 2e-9 m at z = 20 m.
    // 1e-8 relative + 1e-9 absolute allows a few such steps.
    EXPECT_NEAR(w[i], g * t, 1e-8 * g * t + 1e-9) << t;
    EXPECT_NEAR(z[i], 0.5 * g * t * t, 1e-8 * 0.5 * g * t * t + 1e-9) << t;
    EXPECT_EQ(u[i], 0.0);  // nothing drives the other axes
  }
}

// ---------------------------------------------------------------------------
// 3. Torque-free rotation.
// ---------------------------------------------------------------------------

// Euler's equations without moments, I ω̇ + ω × I ω = 0, for I = diag(I1, I1, I3):
//   ω × Iω = ((I3 − I1) q r, (I1 − I3) p r, 0), so
//   ṗ = −Λ q,  q̇ = Λ p,  ṙ = 0,  Λ = (I3 − I1) r0 / I1,
// and from (p0, 0, r0): p = p0 cos Λt, q = p0 sin Λt, r = r0.
TEST(SimulateRigidBody, TorqueFreeAxisymmetricPrecession) {
  const double i1 = 0.03, i3 = 0.05;  // oblate (I3 ≤ 2 I1: a physical body)
  auto ac = BareBody(Eigen::Vector3d(i1, i1, i3).asDiagonal(), 0.0);
  OperatingPoint op = ac->DefaultOperatingPoint();
  const double p0 = 0.5, r0 = 3.0;
  op.x[ac->StateIndex("body.p")] = p0;
  op.x[ac->StateIndex("body.r")] = r0;
  const double lambda = (i3 - i1) * r0 / i1;  // 2 rad/s: 1.6 periods in 5 s
  const TimeHistory th = Simulate(*ac, op, {}, Tight(5.0, 0.05));
  const Eigen::VectorXd p = th.Series("body.p"), q = th.Series("body.q"), r = th.Series("body.r");
  for (size_t k = 0; k < th.time.size(); ++k) {
    const double t = th.time[k];
    const long i = static_cast<long>(k);
    // Local tolerance ≈ 1e-10 · 0.5 rad/s per step; a phase error that grows by at
    // most that each of ≲ 5000 steps gives ≤ 2.5e-7 rad/s. Tolerance 1e-6 rad/s
    // (2e-6 of p0).
    EXPECT_NEAR(p[i], p0 * std::cos(lambda * t), 1e-6) << t;
    EXPECT_NEAR(q[i], p0 * std::sin(lambda * t), 1e-6) << t;
    // ṙ = 0 exactly for an axisymmetric body: only the rtol·r0 error remains.
    EXPECT_NEAR(r[i], r0, 1e-7) << t;
  }
  // The sign of Λ: for I3 > I1 the rate vector turns from +x toward +y.
  EXPECT_GT(q[5], 0.0);
}

TEST(SimulateRigidBody, TorqueFreeAsymmetricConservesEnergyAndMomentum) {
  const Eigen::Vector3d moments(0.02, 0.03, 0.04);
  auto ac = BareBody(moments.asDiagonal(), 0.0);
  OperatingPoint op = ac->DefaultOperatingPoint();
  // Spin mainly about the major axis (stable), with enough of the others for
  // the rates to exchange energy between axes.
  op.x[ac->StateIndex("body.p")] = 1.0;
  op.x[ac->StateIndex("body.q")] = 0.5;
  op.x[ac->StateIndex("body.r")] = 2.0;
  const TimeHistory th = Simulate(*ac, op, {}, Tight(5.0, 0.05));
  auto omega = [&](long k) {
    return Eigen::Vector3d(th.x(k, ac->StateIndex("body.p")), th.x(k, ac->StateIndex("body.q")),
                           th.x(k, ac->StateIndex("body.r")));
  };
  auto h_earth = [&](long k) {
    const Eigen::Matrix3d reb =
        RotationEarthFromBody(th.x(k, ac->StateIndex("body.phi")),
                              th.x(k, ac->StateIndex("body.theta")),
                              th.x(k, ac->StateIndex("body.psi")));
    return Eigen::Vector3d(reb * moments.asDiagonal() * omega(k));
  };
  const Eigen::Vector3d w0 = omega(0);
  const double e0 = 0.5 * w0.dot(moments.asDiagonal() * w0);
  const double h0 = (moments.asDiagonal() * w0).norm();
  const Eigen::Vector3d he0 = h_earth(0);
  double max_rate_change = 0.0;
  for (long k = 1; k < static_cast<long>(th.time.size()); ++k) {
    const Eigen::Vector3d w = omega(k);
    max_rate_change = std::max(max_rate_change, (w - w0).norm());
    // Energy ½ ωᵀIω and |Iω| are invariants of Euler's equations; the attitude
    // kinematics must also keep the earth-axes vector R_EB I ω fixed. With rates
    // and angles held to ~1e-10 relative per step, ≲ 5000 steps accumulate
    // < 1e-6 relative.
    EXPECT_NEAR(0.5 * w.dot(moments.asDiagonal() * w) / e0, 1.0, 1e-6) << th.time[k];
    EXPECT_NEAR((moments.asDiagonal() * w).norm() / h0, 1.0, 1e-6) << th.time[k];
    EXPECT_LT((h_earth(k) - he0).norm() / h0, 1e-6) << th.time[k];
  }
  // Not a trivial constant solution: the body rates really change.
  EXPECT_GT(max_rate_change, 0.3);
}

// ---------------------------------------------------------------------------
// 4. Drive reaction sign.
// ---------------------------------------------------------------------------

// One constant-speed rotor at the CG of a free body without gravity. The drive
// reaction −Q about z_H = −z_B yaws a ccw rotor's airframe nose right (r > 0),
// a cw one's nose left (rotor_common.hpp).
double YawRateAfter(RotationSense sense, double t_end, double* torque0) {
  auto ac = std::make_unique<Aircraft>();
  RigidBodyConfig body;
  body.mass = 1000.0;  // heavy: the thrust barely moves it, the inflow stays that of hover
  body.inertia = Eigen::Vector3d(0.029, 0.029, 0.055).asDiagonal();
  body.load_sources = {"rotor"};
  ac->Add(std::make_unique<RigidBody>(body));
  DiskRotorConfig rc = quadrotor::RotorConfig("rotor", 0.0, 0.0, sense, quadrotor::Options{});
  rc.position = Eigen::Vector3d::Zero();
  rc.speed = SpeedSource::Constant(620.0);
  ac->Add(std::make_unique<DiskRotor>(rc));
  ac->environment().gravity = 0.0;
  ac->Finalize();
  const TimeHistory th =
      Simulate(*ac, ac->DefaultOperatingPoint(), {}, Tight(t_end, t_end / 10.0));
  *torque0 = th.x(0, ac->StateIndex("rotor.torque"));
  // No roll or pitch moment: the rotor sits on the CG, its flow is axial and
  // ω ∥ h, so these stay zero up to round-off (bound 1e-9 rad/s).
  EXPECT_LT(th.Series("body.p").cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(th.Series("body.q").cwiseAbs().maxCoeff(), 1e-9);
  return th.Series("body.r")[10];
}

TEST(SimulateRotor, DriveReactionYawsCcwNoseRightAndCwNoseLeft) {
  const double t = 0.2, izz = 0.055;
  double q_ccw = 0.0, q_cw = 0.0;
  const double r_ccw = YawRateAfter(RotationSense::kCcw, t, &q_ccw);
  const double r_cw = YawRateAfter(RotationSense::kCw, t, &q_cw);
  ASSERT_GT(q_ccw, 0.0);  // Q_A ≥ 0 whatever the sense
  EXPECT_GT(r_ccw, 0.0);
  EXPECT_LT(r_cw, 0.0);
  // Magnitude: r = Q t / Izz. Q changes during the run only through the yaw
  // rate itself (the blades' speed relative to the air is Ω ∓ r, and Q ∝ Ω²:
  // ≤ 2 r/Ω ≈ 5e-4 at r ≈ 0.16 rad/s, ≈ 2.5e-4 on average over the ramp) and
  // through the climb the 3.6 N thrust gives the 1000 kg body (7e-4 m/s after
  // 0.2 s against an induced velocity of ≈ 5 m/s: ~1e-4 on Q). Tolerance 0.2 %.
  EXPECT_NEAR(r_ccw / (q_ccw * t / izz), 1.0, 2e-3);
  EXPECT_NEAR(r_cw / (-q_cw * t / izz), 1.0, 2e-3);
}

// ---------------------------------------------------------------------------
// 5. Differential RPM on the quadrotor without SAS.
// ---------------------------------------------------------------------------

TEST(SimulateQuadrotor, PedalStepYawRateFollowsTheAngularMomentumBalance) {
  quadrotor::Options opt;
  opt.sas = false;  // the bare mixer: ped drives the commanded rotor speeds directly
  auto ac = quadrotor::Build(opt);
  const TrimResult h = HoverTrim(*ac);
  const double ped = 0.2;  // ±50 · 0.2 = ±10 rad/s, far inside the 150–1200 rad/s limits
  InputSignal step;
  step.channel = "ped";
  step.kind = InputSignal::Kind::kStep;
  step.amplitude = ped;
  step.start = 0.0;  // at the initial time: the consistent initial point has it
  const double t_end = 0.05, dt = 5e-4;
  const TimeHistory th = Simulate(*ac, h.op, {step}, Tight(t_end, dt));
  const long n = static_cast<long>(th.time.size());
  ASSERT_EQ(n, 101);
  const double sense[5] = {0.0, +1.0, +1.0, -1.0, -1.0};  // rotors 1, 2 ccw; 3, 4 cw
  const double izz = 0.055, ir = opt.rotor_inertia;
  // The commanded speeds jump (mixer row, exact after IDACalcIC's Newton:
  // 1e-6 rad/s is above the Newton tolerance 1.2e-7); the rotors' own speeds
  // do not: they follow through the speed loop (rotor_common.hpp).
  for (int k = 1; k <= 4; ++k) {
    const int ic = ac->StateIndex(Rotor(k) + ".omega"), is = ac->StateIndex(Rotor(k) + ".speed");
    EXPECT_NEAR(th.x(0, ic), h.op.x[ic] + sense[k] * quadrotor::kSpeedPerUnit * ped, 1e-6);
    EXPECT_NEAR(th.x(0, is), h.op.x[is], 1e-6);
  }
  // (1) Each rotor's yaw moment about the CG is its drive reaction plus the
  // moment of its hub force: Mz_k = s_k (Q_k + I_r Ω̇_k) + x_k F_y,k − y_k F_x,k
  // (rotor_common.hpp; level rotors, so the gyroscopic −ω × h has no z part).
  // The Mz row is linear in these states and Newton solves it to its
  // tolerance (~1e-11 N m here). At an output time, though, Ω̇ is the
  // derivative of IDA's interpolating polynomial, accurate to about the local
  // error tolerance relative to the speed's rate scale Ω₀/τ = 620/0.02 =
  // 3.1e4 rad/s²: 1e-8 of it, times I_r, is 7.8e-9 N m (observed ≤ 2.4e-9).
  std::vector<double> mz_sum(n, 0.0), reaction_sum(n, 0.0);
  for (long i = 0; i < n; ++i) {
    for (int k = 1; k <= 4; ++k) {
      const std::string r = Rotor(k);
      const double xk = (k == 1 || k == 3) ? quadrotor::kArm : -quadrotor::kArm;
      const double yk = (k == 1 || k == 4) ? quadrotor::kArm : -quadrotor::kArm;
      const double q = th.x(i, ac->StateIndex(r + ".torque"));
      const double wdot = th.xdot(i, ac->StateIndex(r + ".speed"));
      const double fx = th.x(i, ac->StateIndex(r + ".Fx")), fy = th.x(i, ac->StateIndex(r + ".Fy"));
      const double mz = th.x(i, ac->StateIndex(r + ".Mz"));
      EXPECT_NEAR(mz, sense[k] * (q + ir * wdot) + xk * fy - yk * fx, 1e-9 * q + ir * 1e-8 * 3.1e4)
          << r << " " << i;
      mz_sum[i] += mz;
      reaction_sum[i] += sense[k] * ir * wdot;
    }
  }
  // (2) The airframe's yaw balance I_zz ṙ = Σ Mz_k (no yaw moment from the
  // fuselage drag at the CG, and (I_xx − I_yy) p q = 0): Δr = ∫ Σ Mz dt / I_zz.
  // Trapezoidal rule on the samples: the integrand varies on the speed loop's
  // τ = 0.02 s, so its error is about h²/12 ∫|f''| ≈ (5e-4)²/12 · |ΔM|/τ ≈ 1e-6 of
  // |ΔM| · 1 s, against ∫ ≈ |ΔM| · 0.03 s: 4e-5 relative, plus IDA's
  // global error (rtol 1e-10). Tolerance 2e-4 relative.
  const Eigen::VectorXd r = th.Series("body.r");
  double integral = 0.0, reaction = 0.0;
  for (long i = 1; i < n; ++i) {
    integral += 0.5 * dt * (mz_sum[i] + mz_sum[i - 1]);
    reaction += 0.5 * dt * (reaction_sum[i] + reaction_sum[i - 1]);
  }
  EXPECT_GT(r[n - 1], 0.0);  // +ped yaws nose right
  EXPECT_NEAR(izz * (r[n - 1] - r[0]), integral, 2e-4 * std::abs(integral));
  // (3) The drive reactions carry the rotors' angular momentum change,
  // ∫ Σ s_k I_r Ω̇_k dt = I_r Σ s_k ΔΩ_k(t_end): exactly, up to the same
  // quadrature error. With ΔΩ = 10 (1 − e^{−t/τ}) rad/s on each rotor that is
  // 4 · 2.5e-5 · 10 · (1 − e^{−2.5}) = 9.2e-4 kg m²/s, i.e. 0.0167 rad/s of
  // yaw rate — the part the code missed before issue 9, and at 50 ms most of
  // the response (the torque difference builds up only as the speeds move).
  double exchanged = 0.0;
  for (int k = 1; k <= 4; ++k) {
    const int is = ac->StateIndex(Rotor(k) + ".speed");
    exchanged += sense[k] * ir * (th.x(n - 1, is) - th.x(0, is));
  }
  EXPECT_NEAR(reaction, exchanged, 2e-4 * std::abs(exchanged));
  EXPECT_NEAR(exchanged, 4 * ir * quadrotor::kSpeedPerUnit * ped * (1.0 - std::exp(-t_end / 0.02)),
              1e-5 * std::abs(exchanged));  // the loop's exact step response; IDA's error at rtol 1e-10
  EXPECT_GT(exchanged / (izz * r[n - 1]), 0.5);
}

// ---------------------------------------------------------------------------
// 6. Input breakpoints.
// ---------------------------------------------------------------------------

TEST(SimulateBreakpoints, NothingHappensBeforeTheStepAndSomethingAfter) {
  auto ac = quadrotor::Build();
  const TrimResult h = HoverTrim(*ac);
  SimulationOptions o;
  o.duration = 1.5;
  o.output_interval = 0.05;
  const TimeHistory th = Simulate(*ac, h.op, {InputSignal::Parse("lon:step:0.05:1")}, o);
  EXPECT_EQ(th.stats.reinitializations, 1);
  const int iq = ac->StateIndex("body.q"), ilon = ac->InputIndex("lon");
  for (size_t k = 0; k < th.time.size(); ++k) {
    const long i = static_cast<long>(k);
    const double t = th.time[k];
    if (t < 1.0 - 1e-9) {
      // Before the step: the trim, within the drift bound of the hover test.
      EXPECT_EQ(th.u(i, ilon), h.op.u[ilon]) << t;
      for (int s = 0; s < ac->num_states(); ++s)
        EXPECT_NEAR(th.x(i, s), h.op.x[s], DriftBound(*ac, h.op, s, o, 1.0))
            << ac->state(s).name << " at " << t;
    } else if (t > 1.0 + 1e-9) {
      EXPECT_EQ(th.u(i, ilon), h.op.u[ilon] + 0.05) << t;
    }
  }
  // After: +lon speeds up the front rotors, pitching nose up. 0.05 of lon is
  // ±2.5 rad/s, a pitching moment of ≈ 4 · 2 k Ω · 2.5 · 0.18 ≈ 0.02 N m, so
  // q̇ ≈ 0.7 rad/s² at first, checked by the SAS within a fraction of a second:
  // q(1.2 s) is several 1e-2 rad/s, five orders above the 1e-7 rad/s drift
  // bound. Asserted: > 1e-2 rad/s, positive.
  const long k12 = 24;  // t = 1.2 s
  ASSERT_NEAR(th.time[k12], 1.2, 1e-12);
  EXPECT_GT(th.x(k12, iq) - h.op.x[iq], 1e-2);
}

TEST(SimulateBreakpoints, ReinitializationsCountTheDistinctBreakpointsInsideTheRun) {
  auto ac = quadrotor::Build();
  const TrimResult h = HoverTrim(*ac);
  SimulationOptions o;
  o.duration = 1.8;
  o.output_interval = 0.1;
  // Doublet at 1 s, τ = 0.5 s: breakpoints 1.0, 1.5, 2.0 (beyond the run).
  // A step at 1.5 s shares a breakpoint; a step at 0 s is the initial time.
  const std::vector<InputSignal> signals = {InputSignal::Parse("lon:doublet:0.02:1:0.5"),
                                            InputSignal::Parse("lat:step:0.01:1.5"),
                                            InputSignal::Parse("ped:step:0.01:0")};
  const TimeHistory th = Simulate(*ac, h.op, signals, o);
  EXPECT_EQ(th.stats.reinitializations, 2);  // 1.0 and 1.5
  EXPECT_GT(th.stats.steps, 0);
  EXPECT_GT(th.stats.residual_evaluations, th.stats.steps);
  EXPECT_EQ(th.time.size(), 19u);  // 0, 0.1, …, 1.8
}

// ---------------------------------------------------------------------------
// 7. The linear-solver seam.
// ---------------------------------------------------------------------------

TEST(SimulateLinearSolver, SundialsAndEigenDenseAgree) {
  auto ac = quadrotor::Build();
  const TrimResult h = HoverTrim(*ac);
  SimulationOptions o;
  o.duration = 3.0;
  o.output_interval = 0.05;
  const std::vector<InputSignal> doublet = {InputSignal::Parse("lon:doublet:0.05:0.5:0.5")};
  o.linear_solver = LinearSolverKind::kSundialsDense;
  const TimeHistory a = Simulate(*ac, h.op, doublet, o);
  o.linear_solver = LinearSolverKind::kEigenDense;
  const TimeHistory b = Simulate(*ac, h.op, doublet, o);
  ASSERT_EQ(a.time.size(), b.time.size());
  // Both runs meet the same local error test; their difference is at most the
  // sum of their errors. A dense LU with partial pivoting from either library
  // solves the Newton systems to round-off, so the runs differ only where that
  // round-off changes a step-size decision: within the local tolerance
  // rtol |x| + atol · scale, with a factor 10 for the accumulation over the
  // doublet's transient.
  for (int s = 0; s < ac->num_states(); ++s) {
    const double scale = ac->state(s).scale;
    for (long k = 0; k < static_cast<long>(a.time.size()); ++k) {
      const double tol =
          10.0 * (o.relative_tolerance * std::abs(a.x(k, s)) + o.absolute_tolerance * scale);
      EXPECT_NEAR(a.x(k, s), b.x(k, s), tol) << ac->state(s).name << " at " << a.time[k];
    }
  }
  // The doublet does move the aircraft (the comparison is not between constants).
  EXPECT_GT(a.Series("body.theta").cwiseAbs().maxCoeff(), 1e-3);
}

// ---------------------------------------------------------------------------
// 8. Signals on parameters.
// ---------------------------------------------------------------------------

std::unique_ptr<Aircraft> Stand() {
  auto ac = std::make_unique<Aircraft>();
  RigidBodyConfig body;
  body.mass = 1.5;
  body.inertia = Eigen::Vector3d(0.029, 0.029, 0.055).asDiagonal();
  body.clamped = true;
  body.load_sources = {"rotor1"};
  ac->Add(std::make_unique<RigidBody>(body));
  DiskRotorConfig rc = quadrotor::RotorConfig("rotor1", quadrotor::kArm, quadrotor::kArm,
                                              RotationSense::kCcw, quadrotor::Options{});
  rc.speed = SpeedSource::Constant(620.0);
  ac->Add(std::make_unique<DiskRotor>(rc));
  ac->Finalize();
  return ac;
}

TEST(SimulateSignals, StepOnAFixedPitchParameter) {
  auto ac = Stand();
  const TrimResult base = Trim(*ac, TrimSpec{});
  // The stand's states are all algebraic: after the step the rotor settles at
  // once on the trim with θ0 + 0.02 rad.
  OperatingPoint more = base.op;
  more.p[ac->ParamIndex("rotor1.theta0")] += 0.02;
  const TrimResult after = Trim(*ac, TrimSpec{}, &more);
  SimulationOptions o;
  o.duration = 1.0;
  o.output_interval = 0.1;
  const TimeHistory th =
      Simulate(*ac, base.op, {InputSignal::Parse("rotor1.theta0:step:0.02:0.5")}, o);
  const int it = ac->StateIndex("rotor1.thrust");
  const double t0 = base.op.x[it], t1 = after.op.x[it];
  EXPECT_GT(t1, t0 * 1.05);  // 0.02 rad of pitch is several per cent of thrust
  // Algebraic states solved by IDA's Newton iteration until its correction is
  // below the weighted tolerance rtol |T| + atol · force_ref ≈ 8e-6 N (the
  // remaining error is smaller than the last correction); compared at 2e-5 N.
  EXPECT_NEAR(th.x(2, it), t0, 2e-5);   // t = 0.2 s
  EXPECT_NEAR(th.x(8, it), t1, 2e-5);   // t = 0.8 s
  EXPECT_NEAR(th.x(10, it), t1, 2e-5);  // t = 1.0 s
  EXPECT_EQ(th.stats.reinitializations, 1);
}

TEST(SimulateSignals, StepOnAConstantRotorSpeed) {
  auto ac = Stand();
  const TrimResult base = Trim(*ac, TrimSpec{});
  SimulationOptions o;
  o.duration = 0.6;
  o.output_interval = 0.1;
  const TimeHistory th = Simulate(*ac, base.op, {InputSignal::Parse("rotor1.omega:step:62:0.3")}, o);
  // Hover C_T is Ω-independent (uniform inflow): T ∝ Ω², a 10 % speed step gives
  // 1.21 × the thrust. Newton tolerance as above, ≈ 8e-6 N on T ≈ 3.6–4.4 N,
  // i.e. ≤ 2.2e-6 relative; the trim of the base thrust 1e-8 relative. Compared
  // at 1e-5.
  const int it = ac->StateIndex("rotor1.thrust");
  EXPECT_NEAR(th.x(6, it) / base.op.x[it], 1.21, 1e-5);
  EXPECT_NEAR(th.x(2, it), base.op.x[it], 2e-5);  // t = 0.2 s, before the step
}

TEST(SimulateSignals, UnknownChannel) {
  auto ac = Stand();
  const TrimResult base = Trim(*ac, TrimSpec{});
  COLIBRI_EXPECT_THROW_WITH(Simulate(*ac, base.op, {InputSignal::Parse("rotor7.omega:step:1")}),
                            ConfigError, "'rotor7.omega'", "neither an input nor a parameter");
}

// ---------------------------------------------------------------------------
// 9. Failure path.
// ---------------------------------------------------------------------------

TEST(SimulateFailure, RotorBelowItsMinimumSpeed) {
  auto ac = quadrotor::Build();
  const TrimResult h = HoverTrim(*ac);
  SimulationOptions o;
  o.duration = 1.0;
  o.output_interval = 0.1;
  o.saturate_effectors = false;
  // col −10 → Ω ≈ 625 − 1000 < 0: below the 31 rad/s minimum (5 % of nominal).
  const std::vector<InputSignal> dive = {InputSignal::Parse("col:step:-10:0.5")};
  COLIBRI_EXPECT_THROW_WITH(Simulate(*ac, h.op, dive, o), SolverError,
                            "time marching failed at t = 0.5 s", "below the minimum",
                            "of the input jump");
}

TEST(SimulateFailure, SaturatingJumpIsInitializedConsistently) {
  // The same input with the effector limits active saturates at 150 rad/s: the
  // model stays defined and the run completes (the aircraft falls). IDACalcIC's
  // first Newton step from the left-limit point extrapolates the unsaturated
  // mixer row to Ω ≈ −375 rad/s, where the rotor refuses to evaluate; Simulate
  // then approaches the jump by continuation (simulate.cpp, Initialize).
  auto ac = quadrotor::Build();
  const TrimResult h = HoverTrim(*ac);
  SimulationOptions o;
  o.duration = 0.7;
  o.output_interval = 0.1;
  const TimeHistory th = Simulate(*ac, h.op, {InputSignal::Parse("col:step:-10:0.5")}, o);
  ASSERT_EQ(th.time.size(), 8u);
  EXPECT_EQ(th.stats.reinitializations, 1);  // continuation is not a breakpoint
  // The saturated mixer row is Ω − 150 = 0, solved by Newton to ~round-off (the
  // row is linear and does not depend on the other states once saturated).
  for (int k = 1; k <= 4; ++k)
    EXPECT_NEAR(th.x(7, ac->StateIndex(Rotor(k) + ".omega")), 150.0, 1e-6) << Rotor(k);
  // Before the jump, the trim (drift bound of the hover test).
  const int iw = ac->StateIndex("body.w");
  EXPECT_NEAR(th.x(5, iw), h.op.x[iw], DriftBound(*ac, h.op, iw, o, 0.5));
  // Thrust at 150 rad/s is (150/625)² ≈ 6 % of the weight: 0.2 s later the body
  // falls at ≈ 0.94 g · 0.2 s ≈ 1.8 m/s. Asserted loosely (> 1 m/s): the point is
  // that the fall happens, its rate is not the subject here.
  EXPECT_GT(th.x(7, iw), 1.0);
}

TEST(SimulateFailure, BadOptionsAndSizes) {
  auto ac = Stand();
  const OperatingPoint op = ac->DefaultOperatingPoint();
  SimulationOptions o;
  o.duration = 0.0;
  COLIBRI_EXPECT_THROW_WITH(Simulate(*ac, op, {}, o), ConfigError, "duration");
  OperatingPoint wrong = op;
  wrong.x.resize(3);
  COLIBRI_EXPECT_THROW_WITH(Simulate(*ac, wrong, {}), ConfigError, "sizes");
}

// ---------------------------------------------------------------------------
// 10. Time history: CSV and series.
// ---------------------------------------------------------------------------

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) out.push_back(c);
  return out;
}

TEST(SimulateTimeHistory, CsvAndSeries) {
  auto ac = quadrotor::Build();
  const TrimResult h = HoverTrim(*ac);
  SimulationOptions o;
  o.duration = 0.3;
  o.output_interval = 0.1;
  o.outputs = {"body.airspeed", "rotor1.rpm"};
  const TimeHistory th = Simulate(*ac, h.op, {InputSignal::Parse("lon:step:0.05:0.1")}, o);
  const std::string path = ::testing::TempDir() + "colibri_simulate_history.csv";
  th.WriteCsv(path);
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::remove(path.c_str());
  const size_t ncol = 1 + ac->num_states() + ac->num_inputs() + 2;
  ASSERT_EQ(lines.size(), 2 + th.time.size());  // names, units, one row per sample
  const auto names = SplitCsv(lines[0]), units = SplitCsv(lines[1]);
  ASSERT_EQ(names.size(), ncol);
  ASSERT_EQ(units.size(), ncol);
  EXPECT_EQ(names[0], "time");
  EXPECT_EQ(units[0], "s");
  EXPECT_EQ(names[1], "body.u");
  EXPECT_EQ(units[1], "m/s");
  EXPECT_EQ(names[1 + ac->num_states()], "lat");
  EXPECT_EQ(names[ncol - 1], "rotor1.rpm");
  EXPECT_EQ(units[ncol - 1], "rpm");
  // Rows are written with 17 significant digits: the values read back exactly.
  for (size_t k = 0; k < th.time.size(); ++k) {
    const auto row = SplitCsv(lines[2 + k]);
    ASSERT_EQ(row.size(), ncol);
    EXPECT_EQ(std::stod(row[0]), th.time[k]);
    const long i = static_cast<long>(k);
    EXPECT_EQ(std::stod(row[1 + ac->StateIndex("body.theta")]),
              th.x(i, ac->StateIndex("body.theta")));
    EXPECT_EQ(std::stod(row[1 + ac->num_states() + ac->InputIndex("lon")]),
              th.u(i, ac->InputIndex("lon")));
    EXPECT_EQ(std::stod(row[ncol - 1]), th.y(i, 1));
  }
  // Series by name: states, inputs and recorded outputs.
  EXPECT_EQ(th.Series("body.theta"), th.x.col(ac->StateIndex("body.theta")));
  EXPECT_EQ(th.Series("lon"), th.u.col(ac->InputIndex("lon")));
  EXPECT_EQ(th.Series("body.airspeed"), th.y.col(0));
  // rpm = Ω · 30/π (one multiplication and one division: a few ulps).
  EXPECT_NEAR(th.Series("rotor1.rpm")[0],
              th.x(0, ac->StateIndex("rotor1.omega")) * 30.0 / M_PI, 1e-9);
  COLIBRI_EXPECT_THROW_WITH(th.Series("body.nope"), ConfigError, "'body.nope'");
  COLIBRI_EXPECT_THROW_WITH(th.Series("rotor1.power"), ConfigError, "'rotor1.power'");  // not recorded
  COLIBRI_EXPECT_THROW_WITH(th.WriteCsv("/nonexistent/colibri/out.csv"), ConfigError,
                            "cannot write");
}

// ---------------------------------------------------------------------------
// 11. Streaming samples (SimulationOptions::observer, keep_samples) and progress.
// ---------------------------------------------------------------------------

// Collects what a SampleObserver is told, in order.
class Collector final : public SampleObserver {
 public:
  void Begin(const TimeHistory& header) override {
    ++begins;
    header_rows = header.x.rows() + static_cast<long>(header.time.size());
    state_names = header.state_names;
    state_units = header.state_units;
    input_names = header.input_names;
    output_names = header.output_names;
    output_units = header.output_units;
    samples_before_begin = static_cast<long>(time.size());
  }
  void Sample(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& xdot,
              const Eigen::VectorXd& u, const Eigen::VectorXd& y) override {
    time.push_back(t);
    xs.push_back(x);
    xdots.push_back(xdot);
    us.push_back(u);
    ys.push_back(y);
    samples_after_end += ends;
  }
  void End(const SimulationStats& s) override {
    ++ends;
    stats = s;
  }
  int begins = 0, ends = 0;
  long header_rows = -1, samples_before_begin = -1, samples_after_end = 0;
  std::vector<std::string> state_names, state_units, input_names, output_names, output_units;
  std::vector<double> time;
  std::vector<Eigen::VectorXd> xs, xdots, us, ys;
  SimulationStats stats;
};

TEST(SimulateStreaming, ObserverSeesExactlyTheRowsOfTheHistory) {
  auto ac = quadrotor::Build();
  const TrimResult h = HoverTrim(*ac);
  SimulationOptions o;
  o.duration = 1.0;
  o.output_interval = 0.02;
  o.outputs = {"body.airspeed", "rotor1.rpm"};
  // A step inside the run: a re-initialization, and samples that move.
  const std::vector<InputSignal> step = {InputSignal::Parse("lon:step:0.05:0.3")};
  Collector c;
  o.observer = &c;
  const TimeHistory th = Simulate(*ac, h.op, step, o);
  EXPECT_EQ(c.begins, 1);
  EXPECT_EQ(c.ends, 1);
  EXPECT_EQ(c.samples_before_begin, 0);
  EXPECT_EQ(c.samples_after_end, 0);
  EXPECT_EQ(c.header_rows, 0);  // the header has names and units, no samples
  EXPECT_EQ(c.state_names, th.state_names);
  EXPECT_EQ(c.state_units, th.state_units);
  EXPECT_EQ(c.input_names, th.input_names);
  EXPECT_EQ(c.output_names, th.output_names);
  EXPECT_EQ(c.output_units, th.output_units);
  // 0, 0.02, …, 1.0: 51 samples, and each is the history's row, bit for bit.
  ASSERT_EQ(th.time.size(), 51u);
  ASSERT_EQ(c.time.size(), th.time.size());
  for (size_t k = 0; k < th.time.size(); ++k) {
    const long i = static_cast<long>(k);
    EXPECT_EQ(c.time[k], th.time[k]);
    EXPECT_EQ(c.xs[k], Eigen::VectorXd(th.x.row(i).transpose())) << k;
    EXPECT_EQ(c.xdots[k], Eigen::VectorXd(th.xdot.row(i).transpose())) << k;
    EXPECT_EQ(c.us[k], Eigen::VectorXd(th.u.row(i).transpose())) << k;
    EXPECT_EQ(c.ys[k], Eigen::VectorXd(th.y.row(i).transpose())) << k;
  }
  EXPECT_EQ(c.stats.steps, th.stats.steps);
  EXPECT_EQ(c.stats.reinitializations, 1);
  // The step shows in the streamed samples (not a constant stream): lon jumps
  // by 0.05 after 0.3 s.
  EXPECT_EQ(c.us.back()[ac->InputIndex("lon")] - c.us.front()[ac->InputIndex("lon")], 0.05);

  // keep_samples = false: the same run streamed only. The history keeps its
  // names, units and statistics but no rows; the observer gets the same
  // samples as the in-memory run (same computation, bit for bit).
  Collector only;
  o.observer = &only;
  o.keep_samples = false;
  const TimeHistory streamed = Simulate(*ac, h.op, step, o);
  EXPECT_TRUE(streamed.time.empty());
  EXPECT_EQ(streamed.x.rows(), 0);
  EXPECT_EQ(streamed.xdot.rows(), 0);
  EXPECT_EQ(streamed.u.rows(), 0);
  EXPECT_EQ(streamed.y.rows(), 0);
  EXPECT_EQ(streamed.state_names, th.state_names);
  EXPECT_EQ(streamed.state_units, th.state_units);
  EXPECT_EQ(streamed.output_names, th.output_names);
  EXPECT_EQ(streamed.stats.steps, th.stats.steps);
  EXPECT_EQ(streamed.stats.residual_evaluations, th.stats.residual_evaluations);
  ASSERT_EQ(only.time.size(), th.time.size());
  for (size_t k = 0; k < th.time.size(); ++k) {
    EXPECT_EQ(only.time[k], th.time[k]);
    EXPECT_EQ(only.xs[k], c.xs[k]) << k;
    EXPECT_EQ(only.ys[k], c.ys[k]) << k;
  }
  EXPECT_EQ(only.ends, 1);
}

TEST(SimulateStreaming, NoSamplesKeptNeedsAnObserver) {
  auto ac = quadrotor::Build();
  const TrimResult h = HoverTrim(*ac);
  SimulationOptions o;
  o.duration = 0.1;
  o.keep_samples = false;
  COLIBRI_EXPECT_THROW_WITH(Simulate(*ac, h.op, {}, o), ConfigError, "keep_samples",
                            "observer");
}

TEST(SimulateProgress, ReportsAboutEveryFivePercentThenFinished) {
  auto ac = quadrotor::Build();
  const TrimResult h = HoverTrim(*ac);
  SimulationOptions o;
  o.duration = 1.0;
  o.output_interval = 0.01;  // 101 samples: a report every 101/20 → 5 samples
  std::vector<ProgressReport> reports;
  o.progress = [&](const ProgressReport& r) { reports.push_back(r); };
  const TimeHistory th = Simulate(*ac, h.op, {}, o);
  // Samples 5, 10, …, 100 (20 reports), then the final one.
  ASSERT_EQ(reports.size(), 21u);
  for (size_t k = 0; k < reports.size(); ++k) {
    EXPECT_EQ(reports[k].task, "simulate");
    EXPECT_EQ(reports[k].finished, k + 1 == reports.size());
    if (k > 0) {
      EXPECT_GT(reports[k].fraction, reports[k - 1].fraction);
    }
  }
  // Sample 5 is t = 0.04 s (the first is t = 0): 4 % of the run; the last is
  // 1.0 s (to IDA's stop at the output time, 1e-12).
  EXPECT_NEAR(reports.front().fraction, 0.04, 1e-12);
  EXPECT_NEAR(reports[19].fraction, 0.99, 1e-12);
  EXPECT_EQ(reports.back().fraction, 1.0);
  // A run without a callback (the default, null) is the same run.
  o.progress = nullptr;
  const TimeHistory quiet = Simulate(*ac, h.op, {}, o);
  EXPECT_EQ(quiet.x, th.x);
}

TEST(SimulateProgress, AFailedRunEndsItsReports) {
  // The failure of SimulateFailure.RotorBelowItsMinimumSpeed: the collective
  // step that drives the unsaturated rotor speeds below their minimum.
  auto ac = quadrotor::Build();
  const TrimResult h = HoverTrim(*ac);
  SimulationOptions o;
  o.duration = 1.0;
  o.output_interval = 0.1;
  o.saturate_effectors = false;
  int finished = 0;
  std::string last;
  o.progress = [&](const ProgressReport& r) {
    finished += r.finished ? 1 : 0;
    last = r.detail;
  };
  EXPECT_THROW(Simulate(*ac, h.op, {InputSignal::Parse("col:step:-10:0.5")}, o), SolverError);
  EXPECT_EQ(finished, 1);
  EXPECT_EQ(last.rfind("failed at 0.5 of 1 s", 0), 0u) << last;
}

}  // namespace
}  // namespace colibri
