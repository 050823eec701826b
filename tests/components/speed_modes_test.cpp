// Rotor speed modes (SPEC §3) on one aircraft: a rotor whose speed is a
// constant parameter, one whose speed is a mixer effector (control), and one
// whose speed is the state of a propulsion block (state). The propulsion block
// here is a test-only first-order speed lag written against the public Block
// API — no core change is needed for speed mode `state`, which is the point.

#include <gtest/gtest.h>

#include <algorithm>

#include "colibri/colibri.hpp"
#include "support/speed_lag.hpp"
#include "support/matchers.hpp"

namespace {

using colibri::RotationSense;
using colibri::SpeedSource;

using colibri::testing::SpeedLag;  // support/speed_lag.hpp

colibri::DiskRotorConfig Rotor(const std::string& name, double y, SpeedSource speed) {
  colibri::DiskRotorConfig c;
  c.name = name;
  c.position = Eigen::Vector3d(0.0, y, -0.05);
  c.sense = RotationSense::kCcw;
  c.speed = speed;
  c.radius = 0.127;
  c.chord = 0.02;
  c.twist = -0.2;
  c.theta0 = 0.35;
  c.root_cutout = 0.15;
  c.rotor_inertia = 2e-5;
  return c;
}

constexpr double kTau = 0.05;       // s, speed-lag time constant
constexpr double kOmega = 600.0;    // rad/s

// Builds the three-mode aircraft on a test stand (clamped body).
std::unique_ptr<colibri::Aircraft> Build() {
  auto ac = std::make_unique<colibri::Aircraft>();
  colibri::RigidBodyConfig body;
  body.mass = 2.0;
  body.inertia = Eigen::Vector3d(0.03, 0.03, 0.05).asDiagonal();
  body.load_sources = {"rc", "rm", "rs"};
  body.clamped = true;
  ac->Add(std::make_unique<colibri::RigidBody>(body));
  ac->Add(std::make_unique<colibri::DiskRotor>(Rotor("rc", -0.3, SpeedSource::Constant(kOmega))));
  ac->Add(std::make_unique<colibri::DiskRotor>(
      Rotor("rm", 0.0, SpeedSource::Control("rm.omega", kOmega))));
  ac->Add(std::make_unique<colibri::DiskRotor>(
      Rotor("rs", 0.3, SpeedSource::State("motor.omega", kOmega))));
  ac->AddInput({"col", "-", 0.0, "collective"});
  ac->AddInput({"motor.command", "rad/s", kOmega, "commanded speed of the lag"});
  colibri::MixerConfig mix;
  mix.signals = {"col"};
  mix.effectors = {{"rm.omega", "rad/s", 100.0, 1000.0}};
  mix.k = Eigen::MatrixXd::Constant(1, 1, 100.0);
  mix.bias = Eigen::VectorXd::Constant(1, kOmega);
  ac->Add(std::make_unique<colibri::Mixer>(mix));
  ac->Add(std::make_unique<SpeedLag>("motor", "motor.command", kTau, kOmega));
  ac->Finalize();
  return ac;
}

TEST(SpeedModes, ThreeModesTrimTogether) {
  auto ac = Build();
  colibri::TrimSpec spec;
  spec.fixed = {"motor.command", "col"};
  const colibri::TrimResult t = colibri::Trim(*ac, spec);
  ASSERT_TRUE(t.converged);
  // All three rotors run at 600 rad/s (constant parameter, bias with col = 0,
  // lag at its command): identical rotors give identical thrust (to the trim
  // tolerance 1e-8 on the load rows, scaled by their ~1 N reference).
  const double tc = t.op.x[ac->StateIndex("rc.thrust")];
  EXPECT_NEAR(t.op.x[ac->StateIndex("rm.thrust")], tc, 1e-8 * tc);
  EXPECT_NEAR(t.op.x[ac->StateIndex("rs.thrust")], tc, 1e-8 * tc);
  EXPECT_NEAR(t.op.x[ac->StateIndex("motor.omega")], kOmega, 1e-9 * kOmega);
}

TEST(SpeedModes, StateModeCarriesTheDriveInertia) {
  auto ac = Build();
  colibri::TrimSpec spec;
  spec.fixed = {"motor.command", "col"};
  colibri::OperatingPoint op = colibri::Trim(*ac, spec).op;
  // Spin the lag up: Ω̇ = (Ω_cmd − Ω)/τ = 100/0.05 = 2000 rad/s². The state-mode
  // rotor's yaw reaction is then Q_A + I_r Ω̇ (ccw: +N), the others Q_A alone.
  op.u[ac->InputIndex("motor.command")] = kOmega + 100.0;
  op.xdot[ac->StateIndex("motor.omega")] = 2000.0;
  const colibri::SystemJacobians j = ac->Jacobians(op);
  const int mz = ac->StateIndex("rs.Mz");
  const int wdot = ac->StateIndex("motor.omega");
  // Level ccw rotor: M_z,B = −M_z,H = Q_A + I_r Ω̇; its row is Mz_state − M_z,B,
  // so ∂F/∂Ω̇ = −I_r = −2e-5 kg m² exactly (the term is linear in Ω̇).
  EXPECT_NEAR(j.dxdot(mz, wdot), -2e-5, 1e-18);
  // Residual of that row at the trimmed states (Ω, hence Q_A, unchanged):
  // Mz_state − (Q_A + I_r Ω̇) = −I_r Ω̇ = −0.04 N m (to rounding of ~1e-17 N m).
  EXPECT_NEAR(ac->Residual(op)[mz], -2e-5 * 2000.0, 1e-14);
  // The control-mode rotor's reaction reads its own speed-loop state's
  // derivative (rotor_common.hpp), not the lag's: ∂F/∂Ω̇_rm = −I_r exactly.
  EXPECT_EQ(j.dxdot(ac->StateIndex("rm.Mz"), wdot), 0.0);
  EXPECT_NEAR(j.dxdot(ac->StateIndex("rm.Mz"), ac->StateIndex("rm.speed")), -2e-5, 1e-18);
  // The constant-speed rotor has Ω̇ = 0 by definition: no coupling.
  EXPECT_EQ(j.dxdot(ac->StateIndex("rc.Mz"), wdot), 0.0);
}

TEST(SpeedModes, LinearModelHasExactlyTheStateSpeed) {
  auto ac = Build();
  colibri::TrimSpec spec;
  spec.fixed = {"motor.command", "col"};
  const colibri::TrimResult t = colibri::Trim(*ac, spec);
  const colibri::LinearModel lm = colibri::Linearize(*ac, t.op);
  // On the stand the body is clamped: the differential states are the lag's Ω
  // and the control-mode rotor's speed-loop state (rotor_common.hpp).
  ASSERT_EQ(lm.states.size(), 2u);
  const long iw = std::find(lm.states.begin(), lm.states.end(), "motor.omega") - lm.states.begin();
  const long is = std::find(lm.states.begin(), lm.states.end(), "rm.speed") - lm.states.begin();
  ASSERT_LT(iw, 2);
  ASSERT_LT(is, 2);
  // Poles −1/τ and −1/τ_Ω (0.02 s, the default): neither row is loaded by the
  // rotor torque (the lag model has none; the speed loop has none by design),
  // and they do not couple. Exact Jacobians: to rounding.
  EXPECT_NEAR(lm.A(iw, iw), -1.0 / kTau, 1e-12);
  EXPECT_NEAR(lm.A(is, is), -1.0 / 0.02, 1e-12);
  EXPECT_EQ(lm.A(iw, is), 0.0);
  EXPECT_EQ(lm.A(is, iw), 0.0);
}

}  // namespace
