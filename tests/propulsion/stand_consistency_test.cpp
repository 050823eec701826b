// Three-way consistency of speed mode `state` on the TRV-80 rotor stand
// (examples/trv80_rotor_stand): trim, time marching and linearization of the
// same rotor with the Malpica DC motor must tell one story, and the motor
// trimmed to 2500 RPM must reproduce the prescribed-speed rotor at 2500 RPM.
// colibri is compared with itself and with closed forms of the motor equation
//     (I_r + J r²) Ω̇ = (K_e r/R_a)(V − K_e r Ω) − B r² Ω − Q_A(Ω)
// (plugins/malpica_dc_motor/malpica_dc_motor.cpp); no measurements are involved.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "colibri/colibri.hpp"

namespace {

const std::string kDir = std::string(COLIBRI_SOURCE_DIR) + "/examples/trv80_rotor_stand/";
constexpr double kPi = 3.14159265358979323846;
constexpr double kRpm = 2500.0;

// Motor parameters of trv80_rotor_stand.urdf (SI, gear ratio 1).
constexpr double kKe = 0.05, kRa = 0.05, kB = 1e-5, kJ = 1e-4, kIr = 0.0038;

double Output(const colibri::Aircraft& ac, const colibri::OperatingPoint& op, const char* n) {
  return ac.Outputs(op)[ac.OutputIndex(n)];
}

colibri::TrimResult TrimAtRpm(const colibri::Aircraft& ac, colibri::OperatingPoint guess) {
  colibri::TrimSpec spec;
  spec.targets = {{"rotor1.rpm", kRpm}};
  return colibri::Trim(ac, spec, &guess);
}

colibri::TrimResult TrimAtVoltage(const colibri::Aircraft& ac, colibri::OperatingPoint guess,
                                  double volts) {
  guess.u[ac.InputIndex("motor1.voltage")] = volts;
  colibri::TrimSpec spec;
  spec.fixed = {"motor1.voltage"};
  return colibri::Trim(ac, spec, &guess);
}

colibri::OperatingPoint MotorGuess(const colibri::Aircraft& ac) {
  colibri::OperatingPoint g = ac.DefaultOperatingPoint();
  g.u[ac.InputIndex("motor1.voltage")] = 14.0;  // a start only (the file: "about 14 V")
  return g;
}

// The pole of the only differential state, the motor's Ω.
double MotorPole(const colibri::Aircraft& ac, const colibri::OperatingPoint& op) {
  const colibri::LinearModel lm = colibri::Linearize(ac, op);
  EXPECT_EQ(lm.states, std::vector<std::string>{"motor1.omega"})
      << "on the clamped stand the motor speed should be the only differential state";
  if (lm.states.size() != 1) return std::nan("");
  return lm.A(0, 0);
}

TEST(StandConsistency, TrimAt2500RpmSatisfiesTheSteadyMotorEquation) {
  const auto ac = colibri::LoadAircraft(kDir + "trv80_rotor_stand.urdf");
  const colibri::TrimResult t = TrimAtRpm(*ac, MotorGuess(*ac));
  ASSERT_TRUE(t.converged) << t.message;
  const double omega = t.op.x[ac->StateIndex("motor1.omega")];
  // The target row is (rpm − 2500)/2.5 (trim.cpp scales targets by 1e-3 max(1,|value|))
  // and converged means |row| < 1e-8: |rpm − 2500| < 2.5e-8 rpm.
  EXPECT_NEAR(Output(*ac, t.op, "rotor1.rpm"), kRpm, 2.5e-8);
  EXPECT_NEAR(omega, kRpm * 2.0 * kPi / 60.0, 2.5e-8 * 2.0 * kPi / 60.0);
  // Steady motor equation solved for V: V = K_e Ω + R_a (Q_A + B Ω)/K_e. Q_A is
  // the rotor's algebraic torque state; the motor row residual is below 1e-8 of
  // its scale K_e²/R_a Ω_nom (= 13 N m), i.e. 1.3e-7 N m → 1.3e-7 V; 1e-6 V
  // leaves room for the torque state's own trim error (same order).
  const double q = t.op.x[ac->StateIndex("rotor1.torque")];
  const double v = t.op.u[ac->InputIndex("motor1.voltage")];
  EXPECT_NEAR(v, kKe * omega + kRa * (q + kB * omega) / kKe, 1e-6);
  // The file's comment: the notional motor was chosen so that "about 14 V" holds
  // 2500 RPM. A plausibility bound of ±1 V, not a measurement.
  EXPECT_NEAR(v, 14.0, 1.0);
  // The current output is (V − K_e Ω)/R_a by definition (rounding only).
  EXPECT_NEAR(Output(*ac, t.op, "motor1.current"), (v - kKe * omega) / kRa, 1e-9);
}

TEST(StandConsistency, LinearMotorPoleMatchesTheClosedForm) {
  const auto ac = colibri::LoadAircraft(kDir + "trv80_rotor_stand.urdf");
  const colibri::TrimResult t = TrimAtRpm(*ac, MotorGuess(*ac));
  ASSERT_TRUE(t.converged) << t.message;
  const double omega = t.op.x[ac->StateIndex("motor1.omega")];
  const double q = t.op.x[ac->StateIndex("rotor1.torque")];
  // On a clamped stand in still air every blade velocity scales with ΩR (the
  // inflow is λ_i ΩR and λ_i solves an Ω-free momentum row), so C_Q does not
  // depend on Ω and Q_A = k Ω² exactly: ∂Q_A/∂Ω = 2 Q_A/Ω. Then
  //     λ = −(K_e²/R_a + B + 2 Q_A/Ω) / (I_r + J).
  const double expected = -(kKe * kKe / kRa + kB + 2.0 * q / omega) / (kIr + kJ);
  const double pole = MotorPole(*ac, t.op);
  // A comes from exact (Jet) derivatives; the only error is that of the trimmed
  // Q_A and Ω (trim tolerance 1e-8 on scaled rows), far below 1e-6 relative.
  EXPECT_NEAR(pole, expected, 1e-6 * std::abs(expected));
  // And the aerodynamic damping 2 Q_A/Ω is a real share of it: more than 1 % of
  // the electrical damping K_e²/R_a (a rotor needing ~1 N m at 262 rad/s gives
  // ~0.01 N m s against 0.05 N m s: about 20 %).
  EXPECT_LT(pole, -(kKe * kKe / kRa + kB) / (kIr + kJ) * 1.01);
}

TEST(StandConsistency, VoltageStepSettlesToTheRetrimWithTheLinearTimeConstant) {
  const auto ac = colibri::LoadAircraft(kDir + "trv80_rotor_stand.urdf");
  const colibri::TrimResult t0 = TrimAtRpm(*ac, MotorGuess(*ac));
  ASSERT_TRUE(t0.converged) << t0.message;
  const int iv = ac->InputIndex("motor1.voltage");
  const double v0 = t0.op.u[iv];
  const double dv = 0.01 * v0;  // a 1 % step: small enough for the linear pole to hold

  // Re-trim at the new voltage: the speed the response must settle to.
  const colibri::TrimResult t1 = TrimAtVoltage(*ac, t0.op, v0 + dv);
  ASSERT_TRUE(t1.converged) << t1.message;
  const double omega0 = t0.op.x[ac->StateIndex("motor1.omega")];
  const double omega1 = t1.op.x[ac->StateIndex("motor1.omega")];
  ASSERT_GT(omega1 - omega0, 0.001 * omega0) << "a higher voltage must speed the rotor up";

  // The tail of the response decays with the pole at the final point.
  const double pole = MotorPole(*ac, t1.op);
  ASSERT_LT(pole, 0.0);
  const double tau = -1.0 / pole;

  colibri::InputSignal step;
  step.channel = "motor1.voltage";
  step.kind = colibri::InputSignal::Kind::kStep;
  step.amplitude = dv;
  step.start = 0.05;
  colibri::SimulationOptions so;
  so.duration = step.start + 20.0 * tau;  // 20 τ: e^-20 = 2e-9 of the step left
  so.output_interval = tau / 50.0;
  so.relative_tolerance = 1e-10;
  so.absolute_tolerance = 1e-10;
  const colibri::TimeHistory th = colibri::Simulate(*ac, t0.op, {step}, so);
  const Eigen::VectorXd w = th.Series("motor1.omega");
  ASSERT_GT(w.size(), 100);

  // Settled speed vs re-trim: what remains of the step after 20 τ is
  // 2e-9 ΔΩ (ΔΩ ≈ 1 % of Ω): ~2e-11 relative, integration error at rtol 1e-10
  // of the same order; 1e-6 relative is the brief's bar, with a wide margin.
  EXPECT_NEAR(w[w.size() - 1], omega1, 1e-6 * omega1);

  // Fitted time constant: least squares of y = ln|Ω₁ − Ω(t)| = a + s t over
  // t − t_step in [2 τ, 8 τ] (past the start, still 3e-4 ΔΩ above the
  // integration error), τ_fit = −1/s.
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (long k = 0; k < w.size(); ++k) {
    const double s = th.time[static_cast<size_t>(k)] - step.start;
    if (s < 2.0 * tau || s > 8.0 * tau) continue;
    const double y = std::log(std::abs(omega1 - w[k]));
    n += 1, sx += s, sy += y, sxx += s * s, sxy += s * y;
  }
  ASSERT_GT(n, 100);
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  const double tau_fit = -1.0 / slope;
  // 1 %: the response is nonlinear only through ∂Q_A/∂Ω along a 1 % speed
  // change (a ~0.2 % change of the pole between start and end of the step).
  EXPECT_NEAR(tau_fit, tau, 0.01 * tau);
  std::printf("  tau from the pole %.6f s, fitted %.6f s (%.3e relative); settled %.9f vs "
              "re-trim %.9f rad/s\n",
              tau, tau_fit, tau_fit / tau - 1.0, w[w.size() - 1], omega1);
}

TEST(StandConsistency, MotorTrimmedTo2500RpmEqualsPrescribedSpeed) {
  const auto motor = colibri::LoadAircraft(kDir + "trv80_rotor_stand.urdf");
  const auto fixed = colibri::LoadAircraft(kDir + "trv80_rotor_stand_prescribed.urdf");
  // The prescribed rotor's constant speed is 2500 RPM (parameter rotor1.omega).
  ASSERT_NEAR(fixed->DefaultParams()[fixed->ParamIndex("rotor1.omega")], kRpm * 2 * kPi / 60,
              1e-12);
  colibri::OperatingPoint gm = MotorGuess(*motor);
  colibri::OperatingPoint gp = fixed->DefaultOperatingPoint();
  for (double deg : {12.0, 18.0, 24.0}) {  // 18 deg: the file's collective
    SCOPED_TRACE(deg);
    gm.p[motor->ParamIndex("rotor1.theta0")] = deg * kPi / 180.0;
    gp.p[fixed->ParamIndex("rotor1.theta0")] = deg * kPi / 180.0;
    const colibri::TrimResult rm = TrimAtRpm(*motor, gm);
    const colibri::TrimResult rp = colibri::Trim(*fixed, colibri::TrimSpec{}, &gp);
    ASSERT_TRUE(rm.converged) << rm.message;
    ASSERT_TRUE(rp.converged) << rp.message;
    // Both trims hold their load rows to 1e-8 of the force reference
    // ρπR²(ΩR)²·0.01 ≈ 34 N, about the thrust itself; the speeds agree to 1e-11.
    // 1e-7 relative allows 10x for the conditioning of the coupled rows.
    const double tp = rp.op.x[fixed->StateIndex("rotor1.thrust")];
    const double qp = rp.op.x[fixed->StateIndex("rotor1.torque")];
    const double cp = Output(*fixed, rp.op, "rotor1.ct_over_sigma");
    EXPECT_NEAR(Output(*motor, rm.op, "rotor1.ct_over_sigma"), cp, 1e-7 * std::abs(cp));
    // C_T/σ alone does not see the speed (it is Ω-free in hover): compare the
    // dimensional loads too, which scale with Ω².
    EXPECT_NEAR(rm.op.x[motor->StateIndex("rotor1.thrust")], tp, 1e-7 * std::abs(tp));
    EXPECT_NEAR(rm.op.x[motor->StateIndex("rotor1.torque")], qp, 1e-7 * std::abs(qp));
    gm = rm.op;
    gp = rp.op;
  }
}

}  // namespace
