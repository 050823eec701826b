// The TRV-80 rotor stand with the individual-blade rotor
// (examples/trv80_rotor_stand/trv80_rotor_stand_blades.urdf and its
// prescribed-speed twin; README.md there): the trim at exactly 2500 RPM solves
// for the voltage that an independent blade-element/momentum model
// (tests/support/hover_bemt.hpp) and the steady motor equation give, the motor-trimmed
// rotor reproduces the prescribed-speed rotor (the report's check of its
// Figure 8), trv80.md's derived check (one eighth of the TRV-80's weight at
// 2500 RPM: C_T = 0.00999, C_T/sigma = 0.0955) is reproduced, the disk-model
// stand (trv80_rotor_stand.urdf) agrees to the difference of the two lift laws,
// and the voltage-step response (report Figure 9) settles at the re-trim with
// the linear model's motor time constant, which is the closed-form motor pole. (The disk stand's own speed-mode
// tests are tests/propulsion/stand_consistency_test.cpp.)

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "colibri/colibri.hpp"
#include "colibri/components/blade_element_rotor.hpp"
#include "support/hover_bemt.hpp"

namespace {

const std::string kDir = std::string(COLIBRI_SOURCE_DIR) + "/examples/trv80_rotor_stand/";
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kRpm = 2500.0;
constexpr double kOmega = kRpm * kPi / 30.0;  // 261.799 rad/s
constexpr double kRho = 1.225, kR = 0.33782, kChord = 0.055474;  // the files, trv80.md
// The notional motor of the stand files (SI, direct drive), and the polar
// inertia of the stand's rotor (its rotor_inertia) and the motor's J.
constexpr double kKe = 0.05, kRa = 0.05, kB = 1e-5, kInertia = 0.0038 + 1e-4;
constexpr double kE = 0.10, kX0 = 0.15;  // hinge offset and root cutout (trv80_rotor.xml)

// The stand's blade (trv80.md's geometry and lift slope; the stand files'
// collective and profile drag 0.01 without the alpha^2 term) for the
// independent hover model of tests/support/hover_bemt.hpp.
colibri::testing::HoverBlade StandBlade(double theta0_deg) {
  colibri::testing::HoverBlade b;
  b.radius = kR;
  b.chord = kChord;
  b.lift_slope = 5.73;
  b.drag0 = 0.01;
  b.drag2 = 0.0;
  b.theta0 = theta0_deg * kDeg;
  b.twist = -12.35 * kDeg;
  b.root_cutout = kX0;
  b.rho = kRho;
  return b;
}

// One isolated rotor in hover with uniform momentum inflow: v such that the
// blade-element thrust at (Omega, v) is 2 rho A v^2 (Newton on v, 1e-13).
struct StandHover {
  double v = 0.0;
  colibri::testing::HoverLoads loads;
};
StandHover IsolatedHover(const colibri::testing::HoverBlade& b, double omega) {
  const double area = kPi * kR * kR;
  StandHover s;
  s.v = 5.0;
  for (int it = 0; it < 60; ++it) {
    const auto f = [&](double v) {
      return colibri::testing::BladeElementHover(b, omega, v, kE).thrust - 2 * kRho * area * v * v;
    };
    const double r = f(s.v), h = 1e-6;
    s.v -= r / ((f(s.v + h) - f(s.v - h)) / (2 * h));
    if (std::abs(r) < 1e-13) break;
  }
  s.loads = colibri::testing::BladeElementHover(b, omega, s.v, kE);
  return s;
}
// The steady motor equation for the voltage at a speed and torque.
double MotorVoltage(double omega, double q) { return kKe * omega + kRa * (q + kB * omega) / kKe; }

double Out(const colibri::Aircraft& ac, const colibri::OperatingPoint& op, const char* n) {
  return colibri::RevolutionAveragedOutputs(ac, op)[ac.OutputIndex(n)];
}
double State(const colibri::Aircraft& ac, const colibri::OperatingPoint& op, const char* n) {
  return op.x[ac.StateIndex(n)];
}

colibri::TrimResult TrimAtRpm(const colibri::Aircraft& ac, double theta0_deg,
                              const colibri::OperatingPoint* guess = nullptr) {
  colibri::OperatingPoint g = guess ? *guess : ac.DefaultOperatingPoint();
  if (!guess) g.u[ac.InputIndex("motor1.voltage")] = 14.0;  // a start only
  g.p[ac.ParamIndex("rotor1.theta0")] = theta0_deg * kDeg;
  colibri::TrimSpec spec;
  spec.targets = {{"rotor1.rpm", kRpm}};
  return colibri::Trim(ac, spec, &g);
}

class Trv80BladeStand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    blades_ = colibri::LoadAircraft(kDir + "trv80_rotor_stand_blades.urdf").release();
    disk_ = colibri::LoadAircraft(kDir + "trv80_rotor_stand.urdf").release();
    trim_ = new colibri::TrimResult(TrimAtRpm(*blades_, 18.0));
  }
  static void TearDownTestSuite() {
    delete trim_;
    delete blades_;
    delete disk_;
  }
  static colibri::Aircraft* blades_;
  static colibri::Aircraft* disk_;
  static colibri::TrimResult* trim_;
};
colibri::Aircraft* Trv80BladeStand::blades_ = nullptr;
colibri::Aircraft* Trv80BladeStand::disk_ = nullptr;
colibri::TrimResult* Trv80BladeStand::trim_ = nullptr;

TEST_F(Trv80BladeStand, UsesTheAircraftsBladeRotor) {
  // The stand's rotor is the TRV-80 example's component (offset-hinged
  // blades) with the disk stand's collective, drag and polar inertia.
  const auto* r = dynamic_cast<const colibri::BladeElementRotor*>(blades_->FindBlock("rotor1"));
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->config().flap, colibri::FlapModel::kHinged);
  EXPECT_DOUBLE_EQ(r->config().hinge_offset, 0.10);
  EXPECT_DOUBLE_EQ(r->config().blade_mass, 0.040);
  EXPECT_NEAR(r->config().theta0, 18.0 * kDeg, 1e-15);
  EXPECT_DOUBLE_EQ(r->config().drag2, 0.0);
  EXPECT_DOUBLE_EQ(r->config().rotor_inertia, 0.0038);
}

TEST_F(Trv80BladeStand, TrimAt2500RpmSolvesTheVoltage) {
  ASSERT_TRUE(trim_->converged) << trim_->message;
  const colibri::OperatingPoint& op = trim_->op;
  // The independent hover model (tests/support/hover_bemt.hpp: blade
  // elements with uniform momentum inflow, coning left out) at exactly 2500
  // RPM: its thrust and torque to 5e-4 (coning of 0.9 deg: 1 - cos beta =
  // 1.2e-4 on U_T, U_P and the thrust direction), and the voltage the steady
  // motor equation gives with its torque: dV/dQ = R_a/K_e = 1 V/(N m) times
  // 5e-4 Q (3e-4 N m): 3e-4 V. So the trim solved the voltage for 2500 RPM.
  const StandHover h = IsolatedHover(StandBlade(18.0), kOmega);
  const double v = op.u[blades_->InputIndex("motor1.voltage")];
  std::printf("[stand] 2500 rpm: %.5f V (independent %.5f), thrust %.4f N (%.4f), torque "
              "%.5f N m (%.5f)\n", v, MotorVoltage(kOmega, h.loads.torque),
              State(*blades_, op, "rotor1.thrust"), h.loads.thrust,
              State(*blades_, op, "rotor1.torque"), h.loads.torque);
  EXPECT_NEAR(State(*blades_, op, "rotor1.thrust"), h.loads.thrust, 5e-4 * h.loads.thrust);
  EXPECT_NEAR(State(*blades_, op, "rotor1.torque"), h.loads.torque, 5e-4 * h.loads.torque);
  EXPECT_NEAR(v, MotorVoltage(kOmega, h.loads.torque), 3e-4);
  // A hinged blade cones on the stand: the steady flap equation
  // (blade_element_rotor.hpp), beta0 = (M_a - S_beta g) / (I_beta nu^2 Omega^2)
  // (S_beta g: the blade's weight, which the rotor owns; 2.5 % here) to
  // (2/3) beta^2 = 1.6e-4, with the independent model's thrust moment about
  // the hinge (5e-4): 1e-3.
  const auto* rotor = dynamic_cast<const colibri::BladeElementRotor*>(blades_->FindBlock("rotor1"));
  ASSERT_NE(rotor, nullptr);
  const double ib = rotor->flap_inertia();
  const double nu2 = 1 + kE * kR * rotor->flap_moment() / ib +
                     rotor->config().flap_stiffness / (ib * kOmega * kOmega);
  const double beta =
      (h.loads.flap_moment - rotor->flap_moment() * 9.80665) / (ib * nu2 * kOmega * kOmega);
  EXPECT_GT(beta, 0.0);
  EXPECT_NEAR(Out(*blades_, op, "rotor1.beta0"), beta, 1e-3 * beta);
}

TEST_F(Trv80BladeStand, MotorTrimmedRotorIsThePrescribedSpeedRotor) {
  // The report's check of its Figure 8: the rotor trimmed to 2500 RPM by the
  // motor voltage and the rotor at a prescribed 2500 RPM carry the same loads
  // (the same equations at the same speed; both converge to 1e-8 scaled, the
  // loads to 1e-7 relative), at three collectives of the sweep.
  const auto fixed = colibri::LoadAircraft(kDir + "trv80_rotor_stand_blades_prescribed.urdf");
  for (double th : {10.0, 18.0, 26.0}) {
    SCOPED_TRACE(th);
    const colibri::TrimResult m = TrimAtRpm(*blades_, th, &trim_->op);
    colibri::OperatingPoint g = fixed->DefaultOperatingPoint();
    g.p[fixed->ParamIndex("rotor1.theta0")] = th * kDeg;
    const colibri::TrimResult p = colibri::Trim(*fixed, colibri::TrimSpec{}, &g);
    ASSERT_TRUE(m.converged && p.converged);
    const double cp = Out(*fixed, p.op, "rotor1.ct_over_sigma");
    EXPECT_NEAR(Out(*blades_, m.op, "rotor1.ct_over_sigma"), cp, 1e-7 * std::abs(cp));
    const double tq = State(*fixed, p.op, "rotor1.torque");
    EXPECT_NEAR(State(*blades_, m.op, "rotor1.torque"), tq, 1e-7 * tq);
  }
}

TEST_F(Trv80BladeStand, DiskStandDiffersByItsLiftLaw) {
  // The disk model's section lift is c_l = (a/2) sin 2 alpha, the blade model's
  // a alpha: a relative difference 1 - sin(2 alpha)/(2 alpha) ~ 2 alpha^2 / 3,
  // with the mean angle of attack alpha ~ 6 C_T / (sigma a) (0.067 rad at 18
  // deg, 0.16 rad at 26 deg): 0.3 % and 1.7 % at most; the disk's blades are
  // rigid (no coning, a 1e-4 effect). README.md: -0.20 % and -1.17 %.
  for (double th : {18.0, 26.0}) {
    SCOPED_TRACE(th);
    const colibri::TrimResult b = TrimAtRpm(*blades_, th, &trim_->op);
    const colibri::TrimResult d = TrimAtRpm(*disk_, th);
    ASSERT_TRUE(b.converged && d.converged);
    const double cb = Out(*blades_, b.op, "rotor1.ct_over_sigma");
    const double cd = Out(*disk_, d.op, "rotor1.ct_over_sigma");
    const double alpha = 6 * cb / 5.73;
    EXPECT_LT(cd, cb);  // sin 2 alpha < 2 alpha
    EXPECT_LT(cb - cd, 2 * alpha * alpha / 3 * cb);
  }
}

TEST_F(Trv80BladeStand, ReproducesTheDataFilesDerivedCheck) {
  // trv80.md: at 2500 RPM one eighth of the weight (27.99 kg x 9.80665 / 8 =
  // 34.311 N) gives C_T = 0.00999, C_T/sigma = 0.0955. Trim at that thrust and
  // speed, solving for the collective and the voltage: C_T = T / (rho pi R^2
  // (Omega R)^2) = 0.0099878 (hand), C_T/sigma with sigma = 2c/(pi R) = 0.10453:
  // 0.095547 (hand; trv80.md's 0.0955 rounds it). Both to the trim tolerance
  // (1e-8 relative) and the 5-digit hand values.
  colibri::TrimSpec spec;
  spec.targets = {{"rotor1.rpm", kRpm}, {"rotor1.thrust", 27.99 * 9.80665 / 8}};
  spec.free = {"rotor1.theta0"};
  const colibri::TrimResult t = colibri::Trim(*blades_, spec, &trim_->op);
  ASSERT_TRUE(t.converged) << t.message;
  const double ct = 27.99 * 9.80665 / 8 / (kRho * kPi * kR * kR * std::pow(kOmega * kR, 2));
  EXPECT_NEAR(ct, 0.0099878, 1e-7);
  EXPECT_NEAR(Out(*blades_, t.op, "rotor1.ct"), ct, 1e-8 * ct);
  const double sigma = 2 * kChord / (kPi * kR);
  EXPECT_NEAR(Out(*blades_, t.op, "rotor1.ct_over_sigma"), ct / sigma, 1e-8 * ct / sigma);
  EXPECT_NEAR(ct / sigma, 0.0955, 5e-5);
  // The collective it takes (README.md: 20.94 deg at the axis, 11.68 deg at
  // 0.75 R, against the files' 18 deg); the blade-element estimate for a
  // linearly twisted blade in hover with uniform inflow,
  // theta_75 = 6 C_T/(sigma a) + (3/2) sqrt(C_T/2) (Leishman, Principles of
  // Helicopter Aerodynamics, 2nd ed., section 3.3; no root cutout, no tip
  // loss): 11.81 deg; within 0.5 deg (the cutout removes ~2 % of the lift,
  // ~0.2 deg).
  const double th75 = t.op.p[blades_->ParamIndex("rotor1.theta0")] / kDeg - 0.75 * 12.35;
  const double est = (6 * ct / (sigma * 5.73) + 1.5 * std::sqrt(ct / 2)) / kDeg;
  EXPECT_NEAR(th75, est, 0.5);
  // The independent hover model's collective for that thrust (secant on
  // theta0): its 5e-4 on the thrust at dT/dtheta ~ 2.5 N/deg near 34 N is
  // 7e-3 deg; 0.01 deg.
  const auto thrust_at = [&](double th) {
    return IsolatedHover(StandBlade(th + 0.75 * 12.35), kOmega).loads.thrust - 27.99 * 9.80665 / 8;
  };
  double a = 10.0, b = 13.0, fa = thrust_at(a), fb = thrust_at(b);
  for (int it = 0; it < 30 && std::abs(fb) > 1e-10; ++it) {
    const double c = b - fb * (b - a) / (fb - fa);
    a = b, fa = fb, b = c, fb = thrust_at(c);
  }
  std::printf("[stand] theta_75 for W/8 at 2500 rpm: %.4f deg (independent %.4f)\n", th75, b);
  EXPECT_NEAR(th75, b, 0.01);
}

TEST_F(Trv80BladeStand, VoltageStepSettlesAtTheRetrimWithTheMotorTimeConstant) {
  // Report Figure 9: +5 % voltage step from the 2500 RPM trim. The speed must
  // end at the re-trim at the new voltage and rise with the time constant of
  // the linear model's motor pole (the slowest non-neutral eigenvalue; the
  // blade modes have |lambda| > 100 /s).
  const colibri::LinearModel lm = colibri::Linearize(*blades_, trim_->op);
  double pole = 0.0;
  for (const auto& m : lm.modes)
    if (m.frequency > 1e-6) {
      pole = m.eigenvalue.real();
      break;
    }
  // The motor pole in closed form: (I_r + J) dOmega/dt = -(K_e^2/R_a + B +
  // dQ/dOmega) dOmega, with dQ/dOmega = 2 Q / Omega in hover on a stand (C_Q
  // does not depend on Omega, the uniform inflow being algebraic; the root
  // spring's coning change is a 1e-4 effect), Q from the independent hover
  // model (5e-4 of the 8 % that 2Q/Omega is of the damping): 1e-3.
  const StandHover h = IsolatedHover(StandBlade(18.0), kOmega);
  const double expected_pole =
      -(kKe * kKe / kRa + kB + 2 * h.loads.torque / kOmega) / kInertia;
  EXPECT_NEAR(pole, expected_pole, 1e-3 * std::abs(expected_pole));
  const int iv = blades_->InputIndex("motor1.voltage");
  const double v0 = trim_->op.u[iv];
  colibri::InputSignal step;
  step.channel = "motor1.voltage";
  step.kind = colibri::InputSignal::Kind::kStep;
  step.amplitude = 0.05 * v0;
  step.start = 0.0;
  colibri::SimulationOptions so;
  so.duration = 1.0;  // 14 time constants
  so.output_interval = 0.005;
  so.relative_tolerance = 1e-8;
  so.absolute_tolerance = 1e-8;
  const colibri::TimeHistory th = colibri::Simulate(*blades_, trim_->op, {step}, so);
  colibri::OperatingPoint g = trim_->op;
  g.u[iv] = 1.05 * v0;
  colibri::TrimSpec spec;
  spec.fixed = {"motor1.voltage"};
  const colibri::TrimResult t1 = colibri::Trim(*blades_, spec, &g);
  const Eigen::VectorXd w = th.Series("motor1.omega");
  const double w0 = State(*blades_, trim_->op, "motor1.omega");
  const double w1 = State(*blades_, t1.op, "motor1.omega");
  // The re-trim's speed from the steady motor equation at the new voltage,
  // K_e V = K_e^2 Omega + R_a (Q(Omega) + B Omega), with the independent
  // model's torque at each trial speed (Newton): its 5e-4 on Q (3.3e-4 N m)
  // moves Omega by R_a 3.3e-4 / (K_e^2 + R_a 2Q/Omega) = 1.7e-5 / 2.73e-3 =
  // 6e-3 rad/s (2.3e-5 of the speed).
  double om1 = w0;
  for (int it = 0; it < 30; ++it) {
    const auto f = [&](double om) {
      const double q = IsolatedHover(StandBlade(18.0), om).loads.torque;
      return kKe * 1.05 * v0 - kKe * kKe * om - kRa * (q + kB * om);
    };
    const double r = f(om1);
    om1 -= r / ((f(om1 + 1e-3) - f(om1 - 1e-3)) / 2e-3);
    if (std::abs(r) < 1e-12) break;
  }
  EXPECT_NEAR(w1, om1, 6e-3);
  // After 14 time constants the remaining transient is e^-14 = 8e-7 of the
  // 12 rad/s rise: 1e-5 rad/s, plus IDA's 1e-8 relative error.
  EXPECT_NEAR(w[w.size() - 1], w1, 2e-5 * w1);
  // At one time constant (t = 1/|pole|) a first-order lag has covered 1 - 1/e
  // = 63.2 % of the rise. The motor's torque law is nearly linear in Omega
  // over the 4.8 % rise (Q_A ~ Omega^2: the pole moves by ~5 %), so 2 % points.
  const double tau = -1.0 / pole;
  const long k = std::lround(tau / so.output_interval);
  const double frac = (w[k] - w0) / (w1 - w0);
  const double t_k = th.time[static_cast<size_t>(k)];
  EXPECT_NEAR(frac, 1 - std::exp(-t_k / tau), 0.02);
}

}  // namespace
