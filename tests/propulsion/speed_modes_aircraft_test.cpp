// A free-flying quadrotor whose four rotors use the three speed modes, loaded
// from a description file: rotors 1 and 2 are `control` (mixer effectors
// rotorN.omega), rotor 3 turns at a `constant` speed with its collective pitch
// mixed (effector rotor3.theta0, so that four effectors answer the four pilot
// inputs), and rotor 4 is `state`: the Malpica DC motor motor4, whose voltage
// is the mixer effector motor4.voltage. It must trim in hover, march in time
// from the trim, and linearize with exactly motor4.omega as its speed state.
// The numbers are a generic 1.5 kg quadrotor (examples/host_app/quadrotor.hpp)
// and a notional motor, not a product: the checks are self-consistency and
// closed forms.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "colibri/colibri.hpp"

namespace {

// Notional motor of rotor 4 (SI): K_e 0.017 V s/rad (≈ 560 RPM/V), R_a 0.1 ohm,
// no friction, J 1e-5 kg m², direct drive; the propeller's I_r is 2.5e-5 kg m².
constexpr double kKe = 0.017, kRa = 0.1, kJ = 1e-5, kIr = 2.5e-5;
// Mixer row of motor4.voltage [V per unit of lat lon col ped]: about K_e times
// the rad/s gains of the speed rows (50 50 100 50), since Ω ≈ V/K_e.
constexpr double kVoltGain[4] = {-0.85, -0.85, 1.7, -0.85};

constexpr const char* kRotorParams = R"(
    <colibri:param name="blades" value="2"/>
    <colibri:param name="radius" value="0.127" unit="m"/>
    <colibri:param name="chord" value="0.02" unit="m"/>
    <colibri:param name="twist" value="-0.20" unit="rad"/>
    <colibri:param name="root_cutout" value="0.15"/>
    <colibri:param name="theta0" value="0.35" unit="rad"/>
    <colibri:param name="lift_slope" value="5.73"/>
    <colibri:param name="drag0" value="0.012"/>
    <colibri:param name="drag2" value="0.6"/>
    <colibri:param name="rotor_inertia" value="2.5e-5" unit="kg*m^2"/>)";

std::string Link(int k, double x, double y) {
  const std::string n = "rotor" + std::to_string(k) + "_link";
  return "  <link name=\"" + n + "\"/>\n  <joint name=\"rotor" + std::to_string(k) +
         "_mount\" type=\"fixed\">\n    <parent link=\"base_link\"/>\n    <child link=\"" + n +
         "\"/>\n    <origin xyz=\"" + std::to_string(x) + " " + std::to_string(y) +
         " -0.03\" rpy=\"0 0 0\"/>\n  </joint>\n";
}

std::string Description() {
  std::string s = R"(<?xml version="1.0"?>
<robot name="mixed_speed_quad" xmlns:colibri="https://colibri.invalid/urdf/1">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.029" ixy="0" ixz="0" iyy="0.029" iyz="0" izz="0.055"/>
    </inertial>
  </link>
)";
  s += Link(1, 0.18, 0.18) + Link(2, -0.18, -0.18) + Link(3, 0.18, -0.18) + Link(4, -0.18, 0.18);
  s += R"(  <colibri:aircraft frame="FRD" base_link="base_link">
    <colibri:fuselage>
      <colibri:param name="drag_area_x" value="0.01" unit="m^2"/>
      <colibri:param name="drag_area_y" value="0.01" unit="m^2"/>
      <colibri:param name="drag_area_z" value="0.02" unit="m^2"/>
    </colibri:fuselage>
  </colibri:aircraft>
  <colibri:rotor name="rotor1" link="rotor1_link" sense="ccw">
    <colibri:speed mode="control"><colibri:param name="omega" value="620" unit="rad/s"/></colibri:speed>)";
  s += kRotorParams;
  s += R"(
  </colibri:rotor>
  <colibri:rotor name="rotor2" link="rotor2_link" sense="ccw">
    <colibri:speed mode="control"><colibri:param name="omega" value="620" unit="rad/s"/></colibri:speed>)";
  s += kRotorParams;
  s += R"(
  </colibri:rotor>
  <colibri:rotor name="rotor3" link="rotor3_link" sense="cw">
    <colibri:speed mode="constant"><colibri:param name="omega" value="620" unit="rad/s"/></colibri:speed>
    <colibri:controls theta0="rotor3.theta0"/>)";
  s += kRotorParams;
  s += R"(
  </colibri:rotor>
  <colibri:rotor name="rotor4" link="rotor4_link" sense="cw">
    <colibri:speed mode="state" propulsion="motor4"><colibri:param name="omega" value="620" unit="rad/s"/></colibri:speed>)";
  s += kRotorParams;
  s += R"(
  </colibri:rotor>
  <colibri:propulsion name="motor4" rotor="rotor4" model="malpica_dc_motor">
    <colibri:param name="Ke" value="0.017" unit="V*s/rad"/>
    <colibri:param name="Ra" value="0.1" unit="ohm"/>
    <colibri:param name="B" value="0" unit="N*m*s/rad"/>
    <colibri:param name="J" value="1e-5" unit="kg*m^2"/>
  </colibri:propulsion>
  <colibri:mixer name="mixer" inputs="lat lon col ped">
    <colibri:effector name="rotor1.omega" unit="rad/s" bias="620" min="150" max="1200" gains="-50 50 100 50"/>
    <colibri:effector name="rotor2.omega" unit="rad/s" bias="620" min="150" max="1200" gains="50 -50 100 50"/>
    <colibri:effector name="rotor3.theta0" unit="rad" bias="0.35" min="0" max="0.7" gains="0.04 0.04 0.08 -0.04"/>
    <colibri:effector name="motor4.voltage" bias="10.9" min="0" max="16.8" gains="-0.85 -0.85 1.7 -0.85"/>
  </colibri:mixer>
  <colibri:sas name="sas" feedback="body.p body.q body.r body.phi body.theta">
    <colibri:gains input="lat" values="0.5 0 0 2 0"/>
    <colibri:gains input="lon" values="0 0.5 0 0 2"/>
    <colibri:gains input="ped" values="0 0 3 0 0"/>
  </colibri:sas>
</robot>
)";
  return s;
}

class MixedSpeedModes : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) / "colibri_mixed_speed_modes";
    std::filesystem::create_directories(dir_);
    const std::string file = (dir_ / "mixed_speed_quad.urdf").string();
    std::ofstream(file) << Description();
    ac_ = colibri::LoadAircraft(file);
    trim_ = colibri::Trim(*ac_, colibri::TrimSpec{});
    colibri::StoreSasReferences(*ac_, &trim_.op);
  }
  std::filesystem::path dir_;
  std::unique_ptr<colibri::Aircraft> ac_;
  colibri::TrimResult trim_;
};

TEST_F(MixedSpeedModes, TrimsInHover) {
  ASSERT_TRUE(trim_.converged) << trim_.message;
  const colibri::Aircraft& ac = *ac_;
  // The three speed modes are what the file says: Ω1, Ω2 mixer effector states
  // (algebraic), Ω3 a parameter, Ω4 the motor's differential state.
  EXPECT_FALSE(ac.is_differential(ac.StateIndex("rotor1.omega")));
  EXPECT_FALSE(ac.is_differential(ac.StateIndex("rotor2.omega")));
  EXPECT_GE(ac.FindParam("rotor3.omega"), 0);
  EXPECT_LT(ac.FindState("rotor3.omega"), 0);
  EXPECT_TRUE(ac.is_differential(ac.StateIndex("motor4.omega")));
  EXPECT_LT(ac.FindInput("motor4.voltage"), 0) << "a mixed propulsion input is not a pilot input";
  // Hover: the four thrusts carry the weight, 1.5 kg × g, within the vertical
  // share of fuselage drag (zero at zero speed) and rotor tilt (none): the
  // body's z-force row is held to the trim tolerance; 1e-6 N covers it.
  double thrust = 0.0;
  for (const char* r : {"rotor1", "rotor2", "rotor3", "rotor4"})
    thrust += trim_.op.x[ac.StateIndex(std::string(r) + ".thrust")];
  EXPECT_NEAR(thrust, 1.5 * ac.environment().gravity, 1e-6);
  // The motor's steady state: V = K_e Ω + R_a Q_A/K_e (B = 0), with V the mixer's
  // effector state. Rows held to 1e-8 of their scales (K_e²/R_a Ω_nom ≈ 1.8 N m for
  // the motor row): 1e-6 V is a 100x margin over the induced voltage error.
  const double w4 = trim_.op.x[ac.StateIndex("motor4.omega")];
  const double q4 = trim_.op.x[ac.StateIndex("rotor4.torque")];
  const double v4 = trim_.op.x[ac.StateIndex("motor4.voltage")];
  EXPECT_NEAR(v4, kKe * w4 + kRa * q4 / kKe, 1e-6);
  // The trim is a real balance, not the biases: the speeds differ from 620 rad/s
  // (more than 1 rad/s) because rotor 3 is pinned at 620 and the others must
  // balance its yaw and the weight.
  EXPECT_GT(std::abs(trim_.op.x[ac.StateIndex("rotor1.omega")] - 620.0), 1.0);
  EXPECT_GT(w4, 150.0);
  EXPECT_LT(w4, 1200.0);
}

TEST_F(MixedSpeedModes, SimulatesFromTheTrim) {
  ASSERT_TRUE(trim_.converged) << trim_.message;
  const colibri::Aircraft& ac = *ac_;
  colibri::SimulationOptions so;
  so.duration = 3.0;
  so.output_interval = 0.01;
  // No input: the trim is an equilibrium, so every state stays at its trim
  // value. The scaled residual 1e-8 drives ẋ of order 1e-8 of the state scales;
  // over 3 s with the SAS stabilizing, the drift of Ω4 and of the attitude stays
  // far below 1e-4 rad/s and 1e-5 rad.
  const colibri::TimeHistory still = colibri::Simulate(ac, trim_.op, {}, so);
  const Eigen::VectorXd w_still = still.Series("motor4.omega");
  const double w0 = trim_.op.x[ac.StateIndex("motor4.omega")];
  EXPECT_LT((w_still.array() - w0).abs().maxCoeff(), 1e-4);
  EXPECT_LT(still.Series("body.phi").cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_LT(still.Series("body.theta").cwiseAbs().maxCoeff(), 1e-5);

  // A small collective pulse (0.05 for 0.5 s): the motor voltage row rises by
  // 1.7 × 0.05 = 0.085 V, so rotor 4 speeds up, and the whole response stays
  // finite and bounded.
  colibri::InputSignal pulse;
  pulse.channel = "col";
  pulse.kind = colibri::InputSignal::Kind::kPulse;
  pulse.amplitude = 0.05;
  pulse.start = 0.5;
  pulse.duration = 0.5;
  const colibri::TimeHistory th = colibri::Simulate(ac, trim_.op, {pulse}, so);
  ASSERT_TRUE(th.x.allFinite());
  const Eigen::VectorXd w = th.Series("motor4.omega");
  // Steady-state gain ≈ 1/K_e ≈ 59 rad/s per V → ≈ +5 rad/s for 0.085 V; the pulse
  // lasts many motor time constants (τ = J_tot/(K_e²/R_a + 2Q/Ω) ≈ 10 ms), so
  // the peak must clearly exceed 1 rad/s and stay below 20 rad/s.
  EXPECT_GT(w.maxCoeff() - w0, 1.0);
  EXPECT_LT(w.maxCoeff() - w0, 20.0);
  // The aircraft climbs (FRD z falls) and does not go anywhere wild in 3 s.
  const Eigen::VectorXd z = th.Series("body.z");
  EXPECT_LT(z[z.size() - 1], z[0]);
  EXPECT_LT(th.Series("body.phi").cwiseAbs().maxCoeff(), 0.1);
  EXPECT_LT(th.Series("body.theta").cwiseAbs().maxCoeff(), 0.1);
}

TEST_F(MixedSpeedModes, LinearModelHasExactlyTheStateSpeed) {
  ASSERT_TRUE(trim_.converged) << trim_.message;
  const colibri::Aircraft& ac = *ac_;
  const colibri::LinearModel lm = colibri::Linearize(ac, trim_.op);
  // 12 rigid-body states, the motor speed, and the speed-loop states of the
  // two control-mode rotors (rotor1.speed, rotor2.speed: rotor_common.hpp);
  // the constant-speed rotor adds none.
  EXPECT_EQ(lm.states.size(), 15u);
  const auto has = [&](const std::string& n) {
    return std::find(lm.states.begin(), lm.states.end(), n) != lm.states.end();
  };
  EXPECT_TRUE(has("motor4.omega"));
  int speed_states = 0;
  for (const auto& s : lm.states)
    if (s.size() >= 6 && s.compare(s.size() - 6, 6, ".omega") == 0) ++speed_states;
  EXPECT_EQ(speed_states, 1) << "only the state rotor's motor speed is an .omega state";
  EXPECT_TRUE(has("rotor1.speed"));
  EXPECT_TRUE(has("rotor2.speed"));
  EXPECT_FALSE(has("rotor3.speed"));
  EXPECT_FALSE(has("rotor1.omega"));
  EXPECT_FALSE(has("rotor2.omega"));
  EXPECT_FALSE(has("rotor3.omega"));
  // One B column per pilot input.
  EXPECT_EQ(lm.inputs, (std::vector<std::string>{"lat", "lon", "col", "ped"}));
  ASSERT_EQ(lm.B.cols(), 4);
  ASSERT_EQ(lm.B.rows(), static_cast<long>(lm.states.size()));

  // The Ω̇4 row: a pilot input reaches it only through the voltage path,
  // mixer gain → V → (K_e/R_a) V / (I_r + J) (the aerodynamic torque does not
  // depend on an input directly, and the SAS passes δ_pilot with gain 1). The
  // Jacobians are exact, so this holds to rounding; 1e-9 relative.
  const long iw = std::find(lm.states.begin(), lm.states.end(), "motor4.omega") - lm.states.begin();
  for (int j = 0; j < 4; ++j) {
    const double expected = (kKe / kRa) * kVoltGain[j] / (kIr + kJ);
    EXPECT_NEAR(lm.B(iw, j), expected, 1e-9 * std::abs(expected)) << lm.inputs[j];
  }
  // The speed's own pole: electrical plus aerodynamic damping,
  // −(K_e²/R_a + ∂Q_A/∂Ω)/(I_r + J), more negative than the electrical part alone.
  EXPECT_LT(lm.A(iw, iw), -(kKe * kKe / kRa) / (kIr + kJ));
  // The effector-input model routes the voltage directly: a column named
  // motor4.voltage with gain (K_e/R_a)/(I_r + J).
  colibri::LinearizeOptions eo;
  eo.inputs = colibri::LinearizeOptions::Inputs::kEffectors;
  const colibri::LinearModel le = colibri::Linearize(ac, trim_.op, eo);
  const auto col = std::find(le.inputs.begin(), le.inputs.end(), "motor4.voltage");
  ASSERT_NE(col, le.inputs.end());
  const long ie = std::find(le.states.begin(), le.states.end(), "motor4.omega") - le.states.begin();
  ASSERT_LT(ie, static_cast<long>(le.states.size()));
  const double g = (kKe / kRa) / (kIr + kJ);
  EXPECT_NEAR(le.B(ie, col - le.inputs.begin()), g, 1e-9 * g);
}

}  // namespace
