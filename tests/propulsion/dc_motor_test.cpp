// The DC-motor propulsion plugins (plugins/malpica_dc_motor,
// plugins/dc_motor_inductance): the motor alone in a BlockHarness, and the
// motor driving the TRV-80 rotor on the clamped stand
// (examples/trv80_rotor_stand). Physical form (SPEC):
//
//     (I_r + J r²) Ω̇ = (K_e r/R_a)(V − K_e r Ω) − B r² Ω − Q_A
//
// The printed report's eq. (1) has the back-EMF and friction terms feeding the
// speed back positively and the voltage lowering the speed; tests 2 and 3 pin
// the physical signs.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "colibri/core/errors.hpp"
#include "colibri/description/aircraft_description.hpp"
#include "colibri/plugin/plugin_loader.hpp"
#include "colibri/solvers/input_signal.hpp"
#include "colibri/solvers/linearize.hpp"
#include "colibri/solvers/simulate.hpp"
#include "colibri/solvers/trim.hpp"
#include "colibri/testing/block_harness.hpp"
#include "support/matchers.hpp"

namespace {

using colibri::BlockPtr;
using colibri::ConfigError;
using colibri::PluginRegistry;
using colibri::PropulsionConfig;
using colibri::testing::BlockHarness;

// ----- the motor alone ---------------------------------------------------------
// Notional parameters (those of the stand's motor, but geared r = 2 so that
// every r of the closed forms is exercised).
constexpr double kKe = 0.05;     // V s/rad
constexpr double kRa = 0.05;     // ohm
constexpr double kB = 1e-5;      // N m s/rad
constexpr double kJ = 1e-4;      // kg m²
constexpr double kGear = 2.0;    // -
constexpr double kIr = 0.0038;   // kg m², rotor
constexpr double kOmegaNominal = 2500.0 * M_PI / 30.0;  // rad/s
// I_tot = I_r + J r² = 0.0038 + 1e-4·4 = 0.0042 kg m² (hand calculation).
constexpr double kItot = 0.0042;

PropulsionConfig MotorConfig(std::map<std::string, double> params) {
  PropulsionConfig c;
  c.name = "motor1";
  c.rotor = "rotor1";
  c.rotor_inertia = kIr;
  c.omega_nominal = kOmegaNominal;
  c.params = std::move(params);
  return c;
}

std::map<std::string, double> MalpicaParams() {
  return {{"Ke", kKe}, {"Ra", kRa}, {"B", kB}, {"J", kJ}, {"gear_ratio", kGear}};
}

const PluginRegistry& Registry() {
  static const PluginRegistry reg(PluginRegistry::DefaultSearchPath());
  return reg;
}

BlockPtr Malpica() { return Registry().Create("malpica_dc_motor", MotorConfig(MalpicaParams())); }

BlockPtr Inductance(double la) {
  auto p = MalpicaParams();
  p["La"] = la;
  return Registry().Create("dc_motor_inductance", MotorConfig(p));
}

// Local column of a reference in the harness's [ẋ | x | p | refs] vector.
int RefColumn(const colibri::Block& b, const BlockHarness& h, const std::string& ref) {
  return 2 * b.num_states() + b.num_params() + h.RefIndex(ref);
}

// Steady operating point of the harness tests: V = 14 V, Q_A = 1 N m. Hand
// calculation with K_e r = 0.1 V s/rad:
//   Ω = (K_e r V/R_a − Q)/(K_e² r²/R_a + B r²) = (28 − 1)/(0.2 + 4e-5)
//     = 27/0.20004 = 134.97300539892018 rad/s,
//   i = (V − K_e r Ω)/R_a = (14 − 13.497300539892018)/0.05 = 10.053989202159634 A,
//   V i = 140.75584883023487 W.
constexpr double kV = 14.0;
constexpr double kQ = 1.0;
constexpr double kOmegaSteady = 134.97300539892018;
constexpr double kCurrentSteady = 10.053989202159634;
constexpr double kPowerSteady = 140.75584883023487;

TEST(MalpicaDcMotor, DeclaresItsStateReferencesAndDriveInertia) {
  const BlockPtr m = Malpica();
  ASSERT_EQ(m->num_states(), 1);
  EXPECT_EQ(m->states()[0].name, "motor1.omega");
  EXPECT_EQ(m->states()[0].kind, colibri::StateKind::kDifferential);
  BlockHarness h(*m);
  EXPECT_NO_THROW(h.RefIndex("motor1.voltage"));
  EXPECT_NO_THROW(h.RefIndex("rotor1.torque"));
  // drive_inertia = J r² = 1e-4 · 2² = 4e-4 kg m² (hand): the reflected
  // inertia of the speed equation; drive_momentum = s J r = 1e-4 · 2 = 2e-4
  // kg m² (s = +1 by default): the motor's angular momentum per unit rotor
  // speed, J (s r Ω)/Ω, which the rotor reads for h. One or two
  // multiplications of decimals, so rounding only (1e-18 kg m²).
  // Then every model parameter as a tunable parameter "motor1.<name>" (SI), so
  // that a trim may free one: Ke, Ra, B, J, gear_ratio, motor_sense (the
  // plugin's table).
  ASSERT_EQ(m->num_params(), 8);
  EXPECT_EQ(m->params()[0].name, "motor1.drive_inertia");
  EXPECT_NEAR(m->params()[0].value, 4e-4, 1e-18);
  EXPECT_EQ(m->params()[1].name, "motor1.drive_momentum");
  EXPECT_NEAR(m->params()[1].value, 2e-4, 1e-18);
  EXPECT_EQ(m->params()[2].name, "motor1.Ke");
  EXPECT_EQ(m->params()[6].name, "motor1.gear_ratio");
  EXPECT_EQ(m->params()[6].value, 2.0);  // the configured gear ratio, exactly
  EXPECT_EQ(m->params()[7].name, "motor1.motor_sense");
  EXPECT_EQ(m->params()[7].value, 1.0);  // the default sense, exactly

  // The opposite sense (one external spur mesh): the momentum changes sign,
  // s J r = −2e-4 kg m², the reflected inertia does not (J r² = 4e-4), and nor
  // does the speed row: ∂r/∂Ω̇ = I_r + J r² = 0.0042 kg m² (hand), rounding only.
  for (const char* model : {"malpica_dc_motor", "dc_motor_inductance"}) {
    auto p = MalpicaParams();
    p["motor_sense"] = -1.0;
    if (std::string(model) == "dc_motor_inductance") p["La"] = 1e-3;
    const BlockPtr b = Registry().Create(model, MotorConfig(p));
    BlockHarness hb(*b);
    EXPECT_NEAR(b->params()[hb.ParamIndex("motor1.drive_inertia")].value, 4e-4, 1e-18) << model;
    EXPECT_NEAR(b->params()[hb.ParamIndex("motor1.drive_momentum")].value, -2e-4, 1e-18) << model;
    EXPECT_NEAR(hb.Jacobian()(0, hb.StateIndex("motor1.omega")), kItot, 1e-15) << model;
  }
}

TEST(MalpicaDcMotor, SenseOtherThanPlusOrMinusOneNamesModelAndParameter) {
  // Only the two senses a parallel-shaft drive can have; 0, fractions and
  // other magnitudes are configuration errors, in both shipped models.
  for (const char* model : {"malpica_dc_motor", "dc_motor_inductance"})
    for (double bad : {0.0, 0.5, -2.0}) {
      auto p = MalpicaParams();
      p["motor_sense"] = bad;
      if (std::string(model) == "dc_motor_inductance") p["La"] = 1e-3;
      COLIBRI_EXPECT_THROW_WITH(Registry().Create(model, MotorConfig(p)), ConfigError, model,
                                "'motor1'", "parameter 'motor_sense'", "must be +1", "or -1");
    }
}

TEST(MalpicaDcMotor, SteadySpeedAndCurrentMatchTheClosedForm) {
  const BlockPtr m = Malpica();
  BlockHarness h(*m);
  h.SetRef("motor1.voltage", kV);
  h.SetRef("rotor1.torque", kQ);
  h.SetStateDot("motor1.omega", 0.0);
  h.SetState("motor1.omega", kOmegaSteady);
  // Residual at the closed-form steady speed: zero up to the rounding of its
  // terms (each ≤ 28 N m, so ~28·ε·few ≈ 1e-14 N m); 1e-12 N m allows that.
  EXPECT_NEAR(h.Residual()[0], 0.0, 1e-12);
  // Outputs: hand values above; relative 1e-12 covers the rounding of
  // (V − K_e r Ω) (cancellation 14 − 13.5 loses ~5 bits: ≈ 1e-15 relative).
  EXPECT_NEAR(h.Output("motor1.current"), kCurrentSteady, 1e-12 * kCurrentSteady);
  EXPECT_NEAR(h.Output("motor1.electrical_power"), kPowerSteady, 1e-12 * kPowerSteady);
  EXPECT_DOUBLE_EQ(h.Output("motor1.voltage"), kV);  // passed through unchanged

  // Away from steady speed, the residual is I_tot Ω̇ − (net torque): at
  // Ω = Ω_ss + 10 rad/s the net torque is −(0.2 + 4e-5)·10 = −2.0004 N m (the
  // closed form is linear in Ω), so Ω̇ = 5 rad/s² leaves
  // r = 0.0042·5 + 2.0004 = 2.0214 N m (hand); rounding only, 1e-12 N m.
  h.SetState("motor1.omega", kOmegaSteady + 10.0);
  h.SetStateDot("motor1.omega", 5.0);
  EXPECT_NEAR(h.Residual()[0], 2.0214, 1e-12);
}

TEST(MalpicaDcMotor, SpeedRisesWithVoltageAndIsDampedBySpeed) {
  // The signs eq. (1) of the printed report gets wrong, from the block's own
  // (Jet) Jacobian: r = I_tot Ω̇ − f(Ω, V, Q) ⇒ ∂Ω̇/∂• = −(∂r/∂•)/(∂r/∂Ω̇).
  const BlockPtr m = Malpica();
  BlockHarness h(*m);
  h.SetRef("motor1.voltage", kV);
  h.SetRef("rotor1.torque", kQ);
  h.SetState("motor1.omega", kOmegaSteady);
  const Eigen::MatrixXd jac = h.Jacobian();
  const double dr_dxdot = jac(0, h.StateIndex("motor1.omega"));
  const double dr_dx = jac(0, m->num_states() + h.StateIndex("motor1.omega"));
  const double dr_dv = jac(0, RefColumn(*m, h, "motor1.voltage"));
  const double dr_dq = jac(0, RefColumn(*m, h, "rotor1.torque"));
  const double domegadot_dv = -dr_dv / dr_dxdot;
  const double domegadot_domega = -dr_dx / dr_dxdot;
  const double domegadot_dq = -dr_dq / dr_dxdot;
  EXPECT_GT(domegadot_dv, 0.0);
  EXPECT_LT(domegadot_domega, 0.0);
  EXPECT_LT(domegadot_dq, 0.0);
  // Magnitudes (hand): ∂r/∂Ω̇ = I_tot = 0.0042 kg m²;
  // ∂Ω̇/∂V = (K_e r/R_a)/I_tot = 2/0.0042 = 476.19047619047619 rad/(V s²);
  // ∂Ω̇/∂Ω = −(K_e² r²/R_a + B r²)/I_tot = −0.20004/0.0042 = −47.628571428571 1/s;
  // ∂Ω̇/∂Q = −1/I_tot = −238.09523809523810 1/(kg m² s²... ) (rad/(N m s²)).
  // Exact derivatives of a linear expression: rounding only, relative 1e-12.
  EXPECT_NEAR(dr_dxdot, kItot, 1e-12 * kItot);
  EXPECT_NEAR(domegadot_dv, 476.19047619047619, 1e-12 * 476.2);
  EXPECT_NEAR(domegadot_domega, -47.628571428571429, 1e-12 * 47.63);
  EXPECT_NEAR(domegadot_dq, -238.09523809523810, 1e-12 * 238.1);
}

// ----- the stand -----------------------------------------------------------------
// examples/trv80_rotor_stand: K_e = 0.05 V s/rad, R_a = 0.05 ohm, B = 1e-5 N m s/rad,
// J = 1e-4 kg m², r = 1, I_r = 0.0038 kg m²; I_tot = 0.0039 kg m² (hand).
constexpr double kStandKe = 0.05, kStandRa = 0.05, kStandB = 1e-5;
constexpr double kStandItot = 0.0039;
// K_e² r²/R_a + B r² = 0.0025/0.05 + 1e-5 = 0.05001 N m s/rad (hand).
constexpr double kStandMotorDamping = 0.05001;
constexpr double kRpm2500 = 2500.0 * M_PI / 30.0;  // 261.79938779914943 rad/s

std::string StandPath() {
  return std::string(COLIBRI_SOURCE_DIR) + "/examples/trv80_rotor_stand/trv80_rotor_stand.urdf";
}

colibri::TrimResult TrimAt2500(const colibri::Aircraft& ac) {
  colibri::TrimSpec spec;
  spec.targets = {{"rotor1.rpm", 2500.0}};
  return colibri::Trim(ac, spec);
}

// Trim at a given (fixed) voltage: the speed balancing the torques there.
colibri::TrimResult TrimAtVoltage(const colibri::Aircraft& ac, const colibri::OperatingPoint& guess,
                                  double volts) {
  colibri::TrimSpec spec;
  spec.fixed = {"motor1.voltage"};
  spec.tolerance = 1e-11;
  colibri::OperatingPoint g = guess;
  g.u[ac.InputIndex("motor1.voltage")] = volts;
  return colibri::Trim(ac, spec, &g);
}

int Column(const std::vector<std::string>& names, const std::string& n) {
  const auto it = std::find(names.begin(), names.end(), n);
  EXPECT_NE(it, names.end()) << n;
  return static_cast<int>(it - names.begin());
}

struct StepResponse {
  std::unique_ptr<colibri::Aircraft> ac;
  colibri::TrimResult trim;
  double v0 = 0.0, dv = 0.0, t0 = 0.0;
  colibri::TimeHistory th;
};

// A voltage step of `fraction` of the trim voltage at t0 = 0.01 s from the
// 2500 RPM trim, sampled every 1e-4 s for 1 s (≈ 14 time constants).
StepResponse VoltageStep(const std::string& path, double fraction, double rtol = 1e-9) {
  StepResponse s;
  s.ac = colibri::LoadAircraft(path);
  s.trim = TrimAt2500(*s.ac);
  s.v0 = s.trim.op.u[s.ac->InputIndex("motor1.voltage")];
  s.dv = fraction * s.v0;
  s.t0 = 0.01;
  colibri::InputSignal step;
  step.channel = "motor1.voltage";
  step.kind = colibri::InputSignal::Kind::kStep;
  step.amplitude = s.dv;
  step.start = s.t0;
  colibri::SimulationOptions opt;
  opt.duration = 1.0;
  opt.output_interval = 1e-4;
  opt.relative_tolerance = rtol;
  opt.absolute_tolerance = rtol;
  for (const char* o : {"motor1.current", "motor1.electrical_power"})
    if (s.ac->FindOutput(o) >= 0) opt.outputs.push_back(o);
  s.th = colibri::Simulate(*s.ac, s.trim.op, {step}, opt);
  return s;
}

TEST(MalpicaDcMotorStand, TrimsAt2500RpmWithAbout14Volts) {
  const auto ac = colibri::LoadAircraft(StandPath());
  const colibri::TrimResult t = TrimAt2500(*ac);
  ASSERT_TRUE(t.converged);
  const double omega = t.op.x[ac->StateIndex("motor1.omega")];
  const double v = t.op.u[ac->InputIndex("motor1.voltage")];
  const double q = t.op.x[ac->StateIndex("rotor1.torque")];
  // Target 2500 RPM; trim tolerance 1e-8 on scaled residuals: 1e-6 rad/s.
  EXPECT_NEAR(omega, kRpm2500, 1e-6);
  // The description says "about 14 V holds 2500 RPM": K_e Ω = 13.09 V plus R_a i.
  EXPECT_GT(v, 13.0);
  EXPECT_LT(v, 15.0);
  // Steady torque balance of the closed form, solved for V:
  // V = K_e Ω + R_a (Q_A + B Ω)/K_e (r = 1). Trim residual 1e-8 (scaled by the
  // electrical torque K_e²Ω/R_a ≈ 13 N m) ⇒ V to ~1e-7·R_a/K_e V; 1e-6 V.
  EXPECT_NEAR(v, kStandKe * omega + kStandRa * (q + kStandB * omega) / kStandKe, 1e-6);
  // The drive inertia parameter the rotor reads: J r² = 1e-4 kg m².
  EXPECT_NEAR(t.op.p[ac->ParamIndex("motor1.drive_inertia")], 1e-4, 1e-18);
}

TEST(MalpicaDcMotorStand, VoltageStepGivesAStableFirstOrderRiseToTheBalancingSpeed) {
  const StepResponse s = VoltageStep(StandPath(), 0.005);
  const colibri::Aircraft& ac = *s.ac;
  const int iw = Column(s.th.state_names, "motor1.omega");
  const int iq = Column(s.th.state_names, "rotor1.torque");
  const Eigen::VectorXd omega = s.th.Series("motor1.omega");
  const double omega0 = s.trim.op.x[ac.StateIndex("motor1.omega")];
  const colibri::TrimResult fin = TrimAtVoltage(ac, s.trim.op, s.v0 + s.dv);
  const double omega_inf = fin.op.x[ac.StateIndex("motor1.omega")];
  // Higher voltage, higher speed (the report's eq. (1) would give lower).
  ASSERT_GT(omega_inf, omega0);
  const double d_omega = omega_inf - omega0;
  // Integration error bound used below: IDA at rtol = atol·scale = 1e-9 keeps the
  // global error of Ω within ~100·rtol·Ω ≈ 3e-5 rad/s (~2.5e-5 of ΔΩ ≈ 1.2 rad/s).
  const double eps_int = 100.0 * 1e-9 * omega0;
  const int n = static_cast<int>(s.th.time.size());
  double prev = omega[0];
  for (int k = 0; k < n; ++k) {
    if (s.th.time[k] < s.t0) {
      // Before the step the trim holds: Ω stays at Ω₀.
      EXPECT_NEAR(omega[k], omega0, eps_int) << "t = " << s.th.time[k];
    } else {
      // Monotone rise without overshoot (first order: no oscillation).
      EXPECT_GE(omega[k], prev - eps_int) << "t = " << s.th.time[k];
      EXPECT_LE(omega[k], omega_inf + eps_int) << "t = " << s.th.time[k];
    }
    prev = omega[k];
  }
  // After ≈ 14 τ (τ ≈ 0.0714 s, test below) the residual deviation is
  // e^{-14} ΔΩ ≈ 1e-6 ΔΩ: Ω sits at the balancing speed within eps_int.
  EXPECT_NEAR(omega[n - 1], omega_inf, eps_int + 1e-6 * d_omega);
  // There the torques balance: K_e r i = Q_A + B r² Ω (r = 1), and Ω̇ → 0:
  // residual deviation I_tot Ω̇ ≈ I_tot·ΔΩ/τ·e^{-14} ≈ 6e-8 N m; 1e-6 N m.
  const double i_end = s.th.Series("motor1.current")[n - 1];
  const double q_end = s.th.x(n - 1, iq);
  EXPECT_NEAR(kStandKe * i_end, q_end + kStandB * omega[n - 1], 1e-6);
  EXPECT_NEAR(s.th.xdot(n - 1, iw), 0.0, 1e-3);  // ΔΩ/τ·e^{-14} ≈ 1.5e-5 rad/s²
  // Just after the step Ω has not moved, so neither has Q_A:
  // Ω̇(t₀⁺) = (K_e r/R_a) ΔV / I_tot (hand) = 1·ΔV/0.0039. The first sample after
  // t₀ is 1e-4 s later: the rate has decayed by e^{-1e-4/τ} ≈ 0.9986 (τ ≈ 0.0714 s),
  // so it lies in [0.998, 1] of that value.
  const int k1 = static_cast<int>(std::lower_bound(s.th.time.begin(), s.th.time.end(),
                                                   s.t0 + 0.5e-4) - s.th.time.begin());
  const double rate0 = (kStandKe / kStandRa) * s.dv / kStandItot;
  EXPECT_LT(s.th.xdot(k1, iw), rate0 * (1.0 + 1e-6));
  EXPECT_GT(s.th.xdot(k1, iw), 0.998 * rate0);
}

TEST(MalpicaDcMotorStand, TimeConstantMatchesTheSmallPerturbationFormula) {
  const auto ac = colibri::LoadAircraft(StandPath());
  const colibri::TrimResult t = TrimAt2500(*ac);
  // dQ_A/dΩ as a TOTAL derivative (inflow re-solved): the linear model's
  // algebraic elimination, C = Z_x for the output rotor1.torque.
  colibri::LinearizeOptions lo;
  lo.outputs = {"rotor1.torque"};
  const colibri::LinearModel lm = colibri::Linearize(*ac, t.op, lo);
  ASSERT_EQ(lm.states, std::vector<std::string>{"motor1.omega"});
  const double dq_domega = lm.C(0, 0);
  // Hover: Q_A ≈ k Ω² (fixed pitch) so dQ_A/dΩ ≈ 2 Q_A/Ω > 0.
  const double q0 = t.op.x[ac->StateIndex("rotor1.torque")];
  const double omega0 = t.op.x[ac->StateIndex("motor1.omega")];
  EXPECT_GT(dq_domega, 0.0);
  // With the inflow re-solved, Q_A ∝ Ω² exactly for an ideal hovering rotor at
  // fixed pitch (C_Q independent of Ω): dQ/dΩ = 2Q/Ω. The disk model's
  // Gauss/azimuth quadrature keeps that scaling, so 1e-6 relative.
  EXPECT_NEAR(dq_domega, 2.0 * q0 / omega0, 1e-6 * 2.0 * q0 / omega0);

  // Cross-check with two stand trims at V₀(1 ± 1e-3): central difference,
  // truncation ~ (ΔΩ/Ω)² ≈ 1e-6 relative, trim residuals 1e-11 (scaled) ⇒ ≪ 1e-6;
  // tolerance 1e-5 relative.
  const double v0 = t.op.u[ac->InputIndex("motor1.voltage")];
  const colibri::TrimResult up = TrimAtVoltage(*ac, t.op, v0 * (1.0 + 1e-3));
  const colibri::TrimResult dn = TrimAtVoltage(*ac, t.op, v0 * (1.0 - 1e-3));
  const int iw = ac->StateIndex("motor1.omega"), iq = ac->StateIndex("rotor1.torque");
  const double dq_fd = (up.op.x[iq] - dn.op.x[iq]) / (up.op.x[iw] - dn.op.x[iw]);
  EXPECT_NEAR(dq_fd, dq_domega, 1e-5 * dq_domega);

  const double tau_formula = kStandItot / (kStandMotorDamping + dq_domega);
  // The linear model's own pole: A = −(K_e²r²/R_a + B r² + C)/I_tot, the same
  // Jacobian entries rearranged: rounding only, 1e-9 relative.
  EXPECT_NEAR(lm.A(0, 0), -1.0 / tau_formula, 1e-9 / tau_formula);

  // The response to a 0.5 % voltage step.
  const StepResponse s = VoltageStep(StandPath(), 0.005);
  const Eigen::VectorXd omega = s.th.Series("motor1.omega");
  const double omega_inf = TrimAtVoltage(*s.ac, s.trim.op, s.v0 + s.dv).op.x[iw];
  const double d_omega = omega_inf - omega0;
  // (a) Time to 63.2 % (1 − 1/e) of ΔΩ, linearly interpolated between samples
  // (interpolation error ≈ dt²/(8τ) ≈ 2e-8 s, negligible).
  const double level = omega0 + (1.0 - std::exp(-1.0)) * d_omega;
  double t63 = NAN;
  for (size_t k = 1; k < s.th.time.size(); ++k)
    if (s.th.time[k] > s.t0 && omega[k] >= level) {
      const double a = (level - omega[k - 1]) / (omega[k] - omega[k - 1]);
      t63 = s.th.time[k - 1] + a * (s.th.time[k] - s.th.time[k - 1]) - s.t0;
      break;
    }
  ASSERT_TRUE(std::isfinite(t63));
  // (b) Least-squares fit of ln(Ω∞ − Ω(t)) = c − (t − t₀)/τ over
  // t − t₀ ∈ [0.5, 4] τ_formula (away from the step's sample and from the tail,
  // where Ω∞ − Ω approaches the integration error).
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int m = 0;
  for (size_t k = 0; k < s.th.time.size(); ++k) {
    const double dt = s.th.time[k] - s.t0;
    if (dt < 0.5 * tau_formula || dt > 4.0 * tau_formula) continue;
    const double y = std::log(omega_inf - omega[k]);
    sx += dt, sy += y, sxx += dt * dt, sxy += dt * y, ++m;
  }
  const double slope = (m * sxy - sx * sy) / (m * sxx - sx * sx);
  const double tau_fit = -1.0 / slope;
  std::printf("stand: dQ/dOmega = %.9g (trims %.9g) N m s/rad, tau formula %.9g s, "
              "t63 %.9g s, log-fit %.9g s, dOmega %.6g rad/s\n",
              dq_domega, dq_fd, tau_formula, t63, tau_fit, d_omega);
  // Tolerance: the system has one differential state (the rotor's states are
  // algebraic), so it is exactly first order; the only departure from the
  // linear τ is the Ω-dependence of dQ_A/dΩ across the step:
  // Δτ/τ ≈ (d²Q_A/dΩ²) ΔΩ / (damping) = (2Q/Ω²)·ΔΩ/(0.05 + 2Q/Ω) ≈ 4e-4 for
  // ΔΩ ≈ 1.25 rad/s, Q ≈ 0.6 N m (2Q/Ω ≈ 0.0046), Q_A ∝ Ω². Integration error
  // (rtol 1e-9) moves t63 by ~eps/slope ≈ 1e-6 τ. 2e-3 relative leaves a
  // factor 5 over the estimate.
  EXPECT_NEAR(t63, tau_formula, 2e-3 * tau_formula);
  EXPECT_NEAR(tau_fit, tau_formula, 2e-3 * tau_formula);
}

TEST(MalpicaDcMotorStand, PowerBalancesAlongAVoltageStep) {
  // V i = Q_A Ω + i² R_a + B r² Ω² + d/dt(½ I_tot Ω²) with d/dt(½ I Ω²) = I Ω Ω̇
  // (Ω̇ from the time history's ẋ). Algebraically, (left − right) = −Ω·r_motor,
  // so the balance holds to the motor residual at each output sample, i.e. to
  // I_tot·Ω·δΩ̇ with δΩ̇ the error of the sampled ẋ (IDA's interpolant).
  //
  // Tolerance from the integration tolerance: IDA's error weight for Ω is
  // w = rtol·|Ω| + atol·scale ≈ 2·rtol·Ω (atol = rtol, scale = Ω_nominal). After
  // the re-initialization at the step IDA restarts at order 1, where the local
  // error ½h²|Ω̈| ≤ w bounds the step, h ≤ √(2w/|Ω̈|), and the first-order
  // interpolant's slope is off by ≈ ½h|Ω̈| = √(rtol·Ω·|Ω̈|). |Ω̈| is largest just
  // after the step: Ω̇(t₀⁺)/τ with Ω̇(t₀⁺) = (K_e/R_a)ΔV/I_tot and τ ≈ 0.0714 s
  // (previous test). Hence |imbalance| ≤ I_tot·Ω·√(rtol·Ω·Ω̇(t₀⁺)/τ):
  // ≈ 0.083 W at rtol 1e-8 (V i ≈ 370 W, kinetic term up to ≈ 180 W).
  double worst_at[2] = {0.0, 0.0};
  const double rtols[2] = {1e-8, 1e-10};
  for (int run = 0; run < 2; ++run) {
    const double rtol = rtols[run];
    const StepResponse s = VoltageStep(StandPath(), 0.05, rtol);
    const int iw = Column(s.th.state_names, "motor1.omega");
    const Eigen::VectorXd omega = s.th.Series("motor1.omega");
    const Eigen::VectorXd q = s.th.Series("rotor1.torque");
    const Eigen::VectorXd i = s.th.Series("motor1.current");
    const Eigen::VectorXd pe = s.th.Series("motor1.electrical_power");
    const int jv = Column(s.th.input_names, "motor1.voltage");
    const double rate0 = (kStandKe / kStandRa) * s.dv / kStandItot;  // Ω̇(t₀⁺), rad/s²
    const double omega_ddot_max = rate0 / 0.0714;
    double worst = 0.0, worst_kinetic = 0.0;
    for (int k = 0; k < static_cast<int>(s.th.time.size()); ++k) {
      if (std::abs(s.th.time[k] - s.t0) < 1e-9) continue;  // the step's own sample
      const double v = s.th.u(k, jv);
      // The output is V i itself (rounding only).
      EXPECT_NEAR(pe[k], v * i[k], 1e-12 * std::abs(v * i[k]));
      const double kinetic = kStandItot * omega[k] * s.th.xdot(k, iw);
      const double rhs = q[k] * omega[k] + i[k] * i[k] * kStandRa +
                         kStandB * omega[k] * omega[k] + kinetic;
      worst = std::max(worst, std::abs(pe[k] - rhs));
      worst_kinetic = std::max(worst_kinetic, std::abs(kinetic));
      const double tol =
          kStandItot * omega[k] * std::sqrt(rtol * omega[k] * omega_ddot_max);
      EXPECT_NEAR(pe[k], rhs, tol) << "t = " << s.th.time[k] << ", rtol " << rtol;
    }
    std::printf("power balance, rtol %g (%ld steps): worst |V i - sum| = %.3g W, "
                "max |d/dt(I W^2/2)| = %.3g W\n", rtol, s.th.stats.steps, worst, worst_kinetic);
    // The kinetic term is not negligible here (the balance needs it): its peak
    // is I_tot·Ω·Ω̇(t₀⁺) ≈ 0.0039·262·180 ≈ 180 W.
    EXPECT_GT(worst_kinetic, 100.0);
    worst_at[run] = worst;
  }
  // The imbalance is integration error, not a modelling term: it shrinks with
  // the tolerance (the estimate above: by √100 = 10 from 1e-8 to 1e-10).
  EXPECT_LT(worst_at[1], 0.1 * worst_at[0]);
}
// ----- dc_motor_inductance -------------------------------------------------------

TEST(DcMotorInductance, OwnsTheArmatureCurrentAsASecondState) {
  const BlockPtr m = Inductance(1e-3);
  ASSERT_EQ(m->num_states(), 2);
  EXPECT_EQ(m->states()[0].name, "motor1.omega");
  EXPECT_EQ(m->states()[1].name, "motor1.current");
  EXPECT_EQ(m->states()[1].unit, "A");
  EXPECT_EQ(m->states()[1].kind, colibri::StateKind::kDifferential);
  // Same drive parameters as malpica: J r² = 4e-4 kg m² and s J r = 2e-4 kg m²
  // (hand, rounding only), then its seven model parameters (Ke, Ra, La, B, J,
  // gear_ratio, motor_sense) as tunable parameters.
  ASSERT_EQ(m->num_params(), 9);
  EXPECT_NEAR(m->params()[0].value, 4e-4, 1e-18);
  EXPECT_NEAR(m->params()[1].value, 2e-4, 1e-18);
  EXPECT_EQ(m->params()[4].name, "motor1.La");
}

TEST(DcMotorInductance, SteadyStateEqualsMalpicas) {
  // L has no steady effect: at Ω̇ = i̇ = 0 the current row gives
  // i = (V − K_e r Ω)/R_a and the speed row the malpica balance.
  for (double la : {1e-6, 1e-3, 1.0}) {
    const BlockPtr m = Inductance(la);
    BlockHarness h(*m);
    h.SetRef("motor1.voltage", kV);
    h.SetRef("rotor1.torque", kQ);
    h.SetState("motor1.omega", kOmegaSteady);
    h.SetState("motor1.current", kCurrentSteady);
    const Eigen::VectorXd r = h.Residual();
    // Rounding only (terms ≤ 14 V and ≤ 1.01 N m): 1e-12.
    EXPECT_NEAR(r[0], 0.0, 1e-12) << "L = " << la;
    EXPECT_NEAR(r[1], 0.0, 1e-12) << "L = " << la;
    EXPECT_NEAR(h.Output("motor1.electrical_power"), kPowerSteady, 1e-12 * kPowerSteady);
    // The current row is L i̇ − (V − R_a i − K_e r Ω): i̇ = 2 A/s adds 2L V.
    h.SetStateDot("motor1.current", 2.0);
    EXPECT_NEAR(h.Residual()[1], 2.0 * la, 1e-12);
  }
}

TEST(DcMotorInductance, JacobiansMatchFiniteDifferences) {
  // Both residuals are linear in their local vector except I_tot·Ω̇ (the
  // parameter times ẋ), which is bilinear: central differences have no
  // truncation error, only roundoff ≈ ε·|terms|/step ≈ 2e-16·30/1e-6·… ≤ 1e-8
  // (step = 1e-6·max(1, |z|)). Tolerance 1e-7 absolute.
  auto check = [](const colibri::Block& b, bool two_states) {
    BlockHarness h(b);
    h.SetRef("motor1.voltage", 13.7);
    h.SetRef("rotor1.torque", 0.83);
    h.SetState("motor1.omega", 150.0);
    h.SetStateDot("motor1.omega", -12.0);
    if (two_states) {
      h.SetState("motor1.current", 7.5);
      h.SetStateDot("motor1.current", 300.0);
    }
    for (bool outputs : {false, true}) {
      const Eigen::MatrixXd exact = h.Jacobian(outputs);
      const Eigen::MatrixXd fd = h.FiniteDifferenceJacobian(1e-6, outputs);
      ASSERT_EQ(exact.rows(), fd.rows());
      ASSERT_EQ(exact.cols(), fd.cols());
      // The parameter columns (Ke, Ra, ... are tunable) are not bilinear: the
      // current (V − Ke r Ω)/Ra is 1/Ra, so the truncation error of a central
      // difference is |f|·(h/Ra)², with h = 1e-6 and Ra = 0.05: ≈ 4e-10 of the
      // entry (entries reach ~7e3). Hence 1e-7 absolute, or 1e-8 relative for
      // the large entries.
      for (int i = 0; i < exact.rows(); ++i)
        for (int j = 0; j < exact.cols(); ++j)
          EXPECT_NEAR(exact(i, j), fd(i, j), std::max(1e-7, 1e-8 * std::abs(fd(i, j))))
              << b.type_name() << (outputs ? " output " : " row ") << i << " column " << j;
      // Not trivially zero: the Jacobian has the I_tot and the voltage entries.
      EXPECT_GT(exact.cwiseAbs().maxCoeff(), 1e-3);
    }
  };
  const BlockPtr a = Malpica();
  check(*a, false);
  const BlockPtr b = Inductance(2e-3);
  check(*b, true);
  // And the exact entries of the inductance model's current row (hand):
  // ∂/∂i̇ = L = 2e-3, ∂/∂i = R_a = 0.05, ∂/∂Ω = K_e r = 0.1, ∂/∂V = −1.
  BlockHarness h(*b);
  const Eigen::MatrixXd j = h.Jacobian();
  EXPECT_NEAR(j(1, 1), 2e-3, 1e-15);
  EXPECT_NEAR(j(1, 2 + 1), 0.05, 1e-15);
  EXPECT_NEAR(j(1, 2 + 0), 0.1, 1e-15);
  EXPECT_NEAR(j(1, RefColumn(*b, h, "motor1.voltage")), -1.0, 1e-15);
}

// The stand with the inductance motor (written next to a copy of nothing else:
// the plugin is found in the build's plugin folder).
std::string InductanceStand(double la) {
  std::ifstream in(StandPath());
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::string from = "model=\"malpica_dc_motor\" input=\"motor1.voltage\">";
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos);
  std::ostringstream param;
  param.precision(17);
  param << "model=\"dc_motor_inductance\" input=\"motor1.voltage\">\n"
        << "    <colibri:param name=\"La\" value=\"" << la << "\" unit=\"H\"/>";
  text.replace(at, from.size(), param.str());
  std::ostringstream name;
  name << ::testing::TempDir() << "trv80_stand_inductance_" << la << ".urdf";
  std::ofstream(name.str()) << text;
  return name.str();
}

TEST(DcMotorInductanceStand, TrimMatchesMalpicaAndSmallLStepApproachesIt) {
  const StepResponse ref = VoltageStep(StandPath(), 0.005);
  const StepResponse small = VoltageStep(InductanceStand(1e-6), 0.005);
  const StepResponse large = VoltageStep(InductanceStand(1e-4), 0.005);
  // Steady state: same trim voltage (L has no steady effect); trim tolerance
  // 1e-8 scaled ⇒ V to ~1e-7 V.
  EXPECT_NEAR(small.v0, ref.v0, 1e-6);
  EXPECT_NEAR(large.v0, ref.v0, 1e-6);
  // The current state at trim equals malpica's current output:
  // i = (V − K_e Ω)/R_a, to the trim tolerance (1e-8·scale / R_a ≈ 1e-5 A).
  const double i_ref = ref.th.Series("motor1.current")[0];
  EXPECT_NEAR(small.th.Series("motor1.current")[0], i_ref, 1e-5);
  EXPECT_NEAR(large.th.Series("motor1.current")[0], i_ref, 1e-5);

  ASSERT_EQ(ref.th.time.size(), small.th.time.size());
  ASSERT_EQ(ref.th.time.size(), large.th.time.size());
  const Eigen::VectorXd w_ref = ref.th.Series("motor1.omega");
  const double d_omega = w_ref[w_ref.size() - 1] - w_ref[0];
  const double dev_small = (small.th.Series("motor1.omega") - w_ref).cwiseAbs().maxCoeff();
  const double dev_large = (large.th.Series("motor1.omega") - w_ref).cwiseAbs().maxCoeff();
  std::printf("inductance: max |Omega_L - Omega_malpica| = %.3g (L=1e-6), %.3g (L=1e-4) rad/s, "
              "dOmega %.4g rad/s\n", dev_small, dev_large, d_omega);
  // A fast electrical pole τ_e = L/R_a beside the mechanical τ ≈ 0.0714 s (test above): the
  // step response differs from the first-order one by
  // ΔΩ·τ_e (e^{-t/τ_e} − e^{-t/τ})/(τ − τ_e) ≤ ΔΩ·τ_e/(τ − τ_e). For L = 1e-6 H,
  // τ_e = 2e-5 s: ≤ 2.9e-4·ΔΩ. Factor 2 for the pole shifts (order τ_e/τ) plus the
  // two integrations' error (2·100·rtol·Ω ≈ 5e-5 rad/s).
  const double tau = 0.0714, tau_e = 1e-6 / kStandRa;
  EXPECT_LT(dev_small, 2.0 * d_omega * tau_e / (tau - tau_e) + 5e-5);
  // It approaches: the larger L departs more, and its departure is of the
  // order of its own bound (τ_e = 2e-3 s: ≈ 3e-2·ΔΩ).
  EXPECT_GT(dev_large, 10.0 * dev_small);
  EXPECT_LT(dev_large, 2.0 * d_omega * (1e-4 / kStandRa) / (tau - 1e-4 / kStandRa));
}

// ----- parameter errors ------------------------------------------------------------

TEST(MalpicaDcMotor, MissingKeNamesModelParameterAndUnit) {
  auto p = MalpicaParams();
  p.erase("Ke");
  COLIBRI_EXPECT_THROW_WITH(Registry().Create("malpica_dc_motor", MotorConfig(p)), ConfigError,
                            "malpica_dc_motor", "'motor1'", "missing required parameter 'Ke'",
                            "[V*s/rad]");
}

TEST(MalpicaDcMotor, UnknownParameterListsTheAcceptedOnes) {
  auto p = MalpicaParams();
  p["Kv"] = 1.0;
  COLIBRI_EXPECT_THROW_WITH(Registry().Create("malpica_dc_motor", MotorConfig(p)), ConfigError,
                            "malpica_dc_motor", "unknown parameter 'Kv'",
                            "accepted: Ke, Ra, B, J, gear_ratio");
}

TEST(MalpicaDcMotor, ZeroResistanceIsRejected) {
  auto p = MalpicaParams();
  p["Ra"] = 0.0;
  COLIBRI_EXPECT_THROW_WITH(Registry().Create("malpica_dc_motor", MotorConfig(p)), ConfigError,
                            "malpica_dc_motor", "Ra must be > 0 ohm");
  auto q = MalpicaParams();
  q["La"] = 0.0;
  COLIBRI_EXPECT_THROW_WITH(Registry().Create("dc_motor_inductance", MotorConfig(q)), ConfigError,
                            "dc_motor_inductance", "La must be > 0 H");
  q["La"] = 1e-3;
  q["Ra"] = 0.0;
  COLIBRI_EXPECT_THROW_WITH(Registry().Create("dc_motor_inductance", MotorConfig(q)), ConfigError,
                            "dc_motor_inductance", "Ra must be > 0 ohm");
}

}  // namespace
