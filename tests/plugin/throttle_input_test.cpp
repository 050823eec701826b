// The input a propulsion model declares (PropulsionInputSpec, ABI 3) and what
// the description parser does with it: the unit of the effector that drives
// it, the range its limits must lie in, and the unit of the aircraft input.
//
// The models are those of tests/plugin/throttle/throttle_motor.cpp, built into
// COLIBRI_INPUT_PLUGIN_DIR: test_throttle_motor reads a throttle δ,
// dimensionless in [0, 1] (ThrottleInput()), and drives its rotor with
// I_r Ω̇ = K_e (δ V_b − K_e Ω)/R_m − Q_A; test_current_motor reads a current
// command in [0, 60] A (CurrentInput(0, 60)). Each test writes a stand
// description (one TRV-80 rotor on a clamped stand, as
// examples/trv80_rotor_stand) into a scratch folder and copies the plugin next
// to it: the description's folder is searched for the models it names.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "colibri/components/mixer.hpp"
#include "colibri/components/propulsion_model.hpp"
#include "colibri/core/aircraft.hpp"
#include "colibri/core/errors.hpp"
#include "colibri/description/aircraft_description.hpp"
#include "colibri/plugin/plugin_loader.hpp"
#include "colibri/solvers/trim.hpp"
#include "plugin/plugin_test_support.hpp"
#include "support/matchers.hpp"

namespace {

namespace fs = std::filesystem;
using colibri::ConfigError;
using colibri::Dimension;
using plugin_test::ExpectContains;
using plugin_test::PluginPathGuard;

// The stand's motor: V_b = 22.2 V (a 6S battery), K_e = 0.05 V s/rad,
// R_m = 0.05 ohm; the rotor of examples/trv80_rotor_stand (I_r = 0.0038 kg m²).
constexpr double kVb = 22.2, kKe = 0.05, kRm = 0.05;

const char* kThrottleMotor = R"(
  <colibri:propulsion name="motor1" rotor="rotor1" model="test_throttle_motor">
    <colibri:param name="Vb" value="22.2" unit="V"/>
    <colibri:param name="Ke" value="0.05" unit="V*s/rad"/>
    <colibri:param name="Rm" value="50" unit="mohm"/>
  </colibri:propulsion>)";

const char* kCurrentMotor = R"(
  <colibri:propulsion name="motor1" rotor="rotor1" model="test_current_motor">
    <colibri:param name="Kt" value="0.05" unit="N*m/A"/>
  </colibri:propulsion>)";

// A stand with `rotors` TRV-80 rotors, rotor<k> driven by motor<k>, and the
// given propulsion and mixer elements.
std::string StandXml(const std::string& propulsion, const std::string& mixer = "", int rotors = 1) {
  std::string x = R"(<?xml version="1.0"?>
<robot name="throttle_stand" xmlns:colibri="https://colibri.invalid/urdf/1">
  <link name="stand">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="5.0"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
    </inertial>
  </link>
)";
  for (int k = 1; k <= rotors; ++k) {
    const std::string n = std::to_string(k);
    x += "  <link name=\"rotor_link" + n + "\"/>\n  <joint name=\"mount" + n +
         "\" type=\"fixed\">\n    <parent link=\"stand\"/>\n    <child link=\"rotor_link" + n +
         "\"/>\n    <origin xyz=\"" + std::to_string(k - 1) +
         " 0 -0.5\" rpy=\"0 0 0\"/>\n  </joint>\n";
  }
  x += R"(  <colibri:aircraft frame="FRD" base_link="stand">
    <colibri:environment>
      <colibri:param name="density" value="1.225" unit="kg/m^3"/>
    </colibri:environment>
    <colibri:test_stand/>
  </colibri:aircraft>
)";
  for (int k = 1; k <= rotors; ++k) {
    const std::string n = std::to_string(k);
    x += "  <colibri:rotor name=\"rotor" + n + "\" link=\"rotor_link" + n +
         "\" sense=\"ccw\" model=\"disk\">\n"
         "    <colibri:speed mode=\"state\" propulsion=\"motor" +
         n + "\">\n" +
         R"(      <colibri:param name="omega" value="2500" unit="rpm"/>
    </colibri:speed>
    <colibri:param name="blades" value="2"/>
    <colibri:param name="radius" value="0.33782" unit="m"/>
    <colibri:param name="chord" value="0.055474" unit="m"/>
    <colibri:param name="twist" value="-12.35" unit="deg"/>
    <colibri:param name="root_cutout" value="0.15"/>
    <colibri:param name="theta0" value="18" unit="deg"/>
    <colibri:param name="lift_slope" value="5.73"/>
    <colibri:param name="drag0" value="0.01"/>
    <colibri:param name="rotor_inertia" value="0.0038" unit="kg*m^2"/>
  </colibri:rotor>
)";
  }
  return x + propulsion + "\n" + mixer + "\n</robot>\n";
}

// Writes the description into a fresh folder `name`, with the input plugin
// next to it; returns the file's path.
std::string WriteStand(const std::string& name, const std::string& xml) {
  const std::string dir = plugin_test::ScratchDir("throttle_" + name);
  plugin_test::CopyPlugin(plugin_test::InputPluginLib(), dir + "/libcolibri_test_input_motors.so");
  const std::string path = dir + "/stand.urdf";
  std::ofstream(path) << xml;
  return path;
}

// A mixer with one pilot input "col" and one effector row.
std::string Mixer(const std::string& effector_attributes) {
  return "  <colibri:mixer name=\"mixer\" inputs=\"col\">\n    <colibri:effector " +
         effector_attributes + "/>\n  </colibri:mixer>";
}

// The built mixer's configuration (effectors in SI, K, bias: made at the build).
const colibri::MixerConfig& MixerOf(const colibri::Aircraft& ac) {
  const colibri::Block* b = ac.FindBlock("mixer");
  if (b == nullptr) throw std::runtime_error("the aircraft has no block 'mixer'");
  return dynamic_cast<const colibri::Mixer&>(*b).config();
}

const colibri::EffectorSpec* Effector(const colibri::Aircraft& ac, const std::string& n) {
  for (const auto& e : MixerOf(ac).effectors)
    if (e.name == n) return &e;
  return nullptr;
}

const colibri::InputSpec* Input(const colibri::Aircraft& ac, const std::string& n) {
  for (int i = 0; i < ac.num_inputs(); ++i)
    if (ac.input(i).name == n) return &ac.input(i);
  return nullptr;
}

// ----- the declaration -----------------------------------------------------------

TEST(PropulsionInput, ModelsDeclareTheirInputInTheManifest) {
  const colibri::PluginRegistry reg({std::string(COLIBRI_INPUT_PLUGIN_DIR)});
  ASSERT_TRUE(reg.problems().empty()) << reg.problems().front();
  // ThrottleInput(): "throttle", dimensionless, [0, 1] (propulsion_model.hpp).
  const colibri::PluginModelInfo t = reg.Find("test_throttle_motor");
  EXPECT_EQ(t.input.name, "throttle");
  EXPECT_EQ(t.input.dimension, Dimension::kNone);
  EXPECT_EQ(t.input.min, 0.0);
  EXPECT_EQ(t.input.max, 1.0);
  EXPECT_EQ(t.input.description, "ESC throttle: the motor sees throttle x Vb");
  EXPECT_EQ(t.input.Describe(), "throttle [-] in [0, 1]");
  // CurrentInput(0, 60): "current_command" in A, [0, 60] (throttle_motor.cpp).
  const colibri::PluginModelInfo c = reg.Find("test_current_motor");
  EXPECT_EQ(c.input.name, "current_command");
  EXPECT_EQ(c.input.dimension, Dimension::kCurrent);
  EXPECT_EQ(c.input.Describe(), "current_command [A] in [0, 60]");
}

TEST(PropulsionInput, CreateNamesTheDefaultInputAfterTheDeclaration) {
  const colibri::PluginRegistry reg({std::string(COLIBRI_INPUT_PLUGIN_DIR)});
  colibri::PropulsionConfig c;
  c.name = "motor1";
  c.rotor = "rotor1";
  c.rotor_inertia = 0.0038;
  c.omega_nominal = 261.8;
  c.params = {{"Vb", kVb}, {"Ke", kKe}, {"Rm", kRm}};
  const colibri::BlockPtr b = reg.Create("test_throttle_motor", c);
  const auto* m = dynamic_cast<const colibri::PropulsionModel*>(b.get());
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->InputName(), "motor1.throttle");  // not "motor1.voltage"
  c.input = "esc1.command";                      // a given input is kept
  const colibri::BlockPtr b2 = reg.Create("test_throttle_motor", c);
  EXPECT_EQ(dynamic_cast<const colibri::PropulsionModel*>(b2.get())->InputName(), "esc1.command");
}

// ----- the parser: effector units and limits -----------------------------------------

TEST(PropulsionInput, ThrottleEffectorWithDimensionlessUnitIsAccepted) {
  const std::string path = WriteStand(
      "accepted", StandXml(kThrottleMotor, Mixer("name=\"motor1.throttle\" unit=\"-\" bias=\"0.5\" "
                                                 "min=\"0.05\" max=\"0.95\" gains=\"0.4\"")));
  colibri::AircraftDescription d;
  ASSERT_NO_THROW(d = colibri::ParseAircraftFile(path));
  ASSERT_EQ(d.All<colibri::PropulsionElement>().size(), 1u);
  EXPECT_EQ(d.All<colibri::PropulsionElement>()[0]->config.input,
            "motor1.throttle");  // the declared default name
  std::unique_ptr<colibri::Aircraft> ac;
  ASSERT_NO_THROW(ac = colibri::BuildAircraft(d));
  const colibri::EffectorSpec* e = Effector(*ac, "motor1.throttle");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->unit, "-");    // not "V"
  EXPECT_EQ(e->lower, 0.05);  // as written: dimensionless, no conversion
  EXPECT_EQ(e->upper, 0.95);
  EXPECT_EQ(MixerOf(*ac).k(0, 0), 0.4);
  // The aircraft's mixer state for the throttle is dimensionless too.
  EXPECT_EQ(ac->state(ac->StateIndex("motor1.throttle")).unit, "-");
  // An empty unit is the SI unit of the dimension: accepted likewise.
  const std::string bare = WriteStand(
      "accepted_bare", StandXml(kThrottleMotor, Mixer("name=\"motor1.throttle\" bias=\"0.5\" "
                                                      "gains=\"0.4\"")));
  EXPECT_NO_THROW(colibri::LoadAircraft(bare));
}

TEST(PropulsionInput, ThrottleEffectorInVoltsIsRefusedNamingTheModelsDimension) {
  const std::string path = WriteStand(
      "volts", StandXml(kThrottleMotor, Mixer("name=\"motor1.throttle\" unit=\"V\" bias=\"11\" "
                                              "gains=\"5\"")));
  COLIBRI_EXPECT_THROW_WITH(colibri::LoadAircraft(path), ConfigError, path.c_str(),
                            "<colibri:effector name='motor1.throttle'>",
                            "unit 'V' is not a unit of this effector",
                            "the propulsion model 'test_throttle_motor' of 'motor1'",
                            "declared dimensionless", "throttle [-] in [0, 1]", "(accepted: -)");
}

TEST(PropulsionInput, EffectorLimitsOutsideTheDeclaredRangeAreRefused) {
  // max 1.5 > 1: the effector could command a throttle of 1.5.
  const std::string high = WriteStand(
      "high", StandXml(kThrottleMotor, Mixer("name=\"motor1.throttle\" unit=\"-\" bias=\"0.5\" "
                                             "min=\"0\" max=\"1.5\" gains=\"0.4\"")));
  COLIBRI_EXPECT_THROW_WITH(colibri::LoadAircraft(high), ConfigError, high.c_str(),
                            "<colibri:effector name='motor1.throttle'>",
                            "effector 'motor1.throttle' can command 1.5 (its max)",
                            "the propulsion model 'test_throttle_motor' of 'motor1'",
                            "throttle [-] in [0, 1]");
  // min -0.1 < 0, likewise.
  const std::string low = WriteStand(
      "low", StandXml(kThrottleMotor, Mixer("name=\"motor1.throttle\" unit=\"-\" bias=\"0.5\" "
                                            "min=\"-0.1\" max=\"1\" gains=\"0.4\"")));
  COLIBRI_EXPECT_THROW_WITH(colibri::LoadAircraft(low), ConfigError,
                            "effector 'motor1.throttle' can command -0.1 (its min)",
                            "throttle [-] in [0, 1]");
}

TEST(PropulsionInput, EffectorLimitsLeftOutAreTheDeclaredRange) {
  const std::string path = WriteStand(
      "default_limits", StandXml(kThrottleMotor, Mixer("name=\"motor1.throttle\" unit=\"-\" "
                                                       "bias=\"0.5\" gains=\"0.4\"")));
  const auto ac = colibri::LoadAircraft(path);
  const colibri::EffectorSpec* e = Effector(*ac, "motor1.throttle");
  ASSERT_NE(e, nullptr);
  // ThrottleInput()'s [0, 1]: the mixer saturates the command there.
  EXPECT_EQ(e->lower, 0.0);
  EXPECT_EQ(e->upper, 1.0);
  // Only one given: the other is the declared end.
  const std::string half = WriteStand(
      "half_limits", StandXml(kThrottleMotor, Mixer("name=\"motor1.throttle\" unit=\"-\" "
                                                    "bias=\"0.5\" max=\"0.8\" gains=\"0.4\"")));
  const auto h = colibri::LoadAircraft(half);
  const colibri::EffectorSpec* he = Effector(*h, "motor1.throttle");
  ASSERT_NE(he, nullptr);
  EXPECT_EQ(he->lower, 0.0);
  EXPECT_EQ(he->upper, 0.8);
}

TEST(PropulsionInput, CurrentInputTakesCurrentUnitsAndItsRange) {
  // 500 mA per unit col, 1000 mA bias, max 50000 mA: 0.5 A, 1 A, 50 A in SI.
  const std::string path = WriteStand(
      "current", StandXml(kCurrentMotor, Mixer("name=\"motor1.current_command\" unit=\"mA\" "
                                               "bias=\"1000\" max=\"50000\" gains=\"500\"")));
  const auto ac = colibri::LoadAircraft(path);
  const colibri::EffectorSpec* e = Effector(*ac, "motor1.current_command");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->unit, "A");
  EXPECT_NEAR(MixerOf(*ac).k(0, 0), 0.5, 1e-15);  // 500 mA, conversion rounding only
  EXPECT_NEAR(MixerOf(*ac).bias[0], 1.0, 1e-15);  // 1000 mA
  EXPECT_NEAR(e->upper, 50.0, 1e-12);        // 50000 mA
  EXPECT_EQ(e->lower, 0.0);                  // CurrentInput(0, 60)'s lower end
  // Volts refused, naming the dimension; 70 A beyond the declared 60 A refused.
  const std::string volts = WriteStand(
      "current_volts", StandXml(kCurrentMotor, Mixer("name=\"motor1.current_command\" unit=\"V\" "
                                                     "bias=\"1\" gains=\"1\"")));
  COLIBRI_EXPECT_THROW_WITH(colibri::LoadAircraft(volts), ConfigError,
                            "unit 'V' is not a unit of this effector", "declared in A",
                            "(accepted: A, mA)");
  const std::string over = WriteStand(
      "current_over", StandXml(kCurrentMotor, Mixer("name=\"motor1.current_command\" unit=\"A\" "
                                                    "bias=\"1\" max=\"70\" gains=\"1\"")));
  COLIBRI_EXPECT_THROW_WITH(colibri::LoadAircraft(over), ConfigError,
                            "effector 'motor1.current_command' can command 70 A (its max)",
                            "current_command [A] in [0, 60]");
}

TEST(PropulsionInput, VoltageModelsKeepTheirVolts) {
  // The shipped malpica_dc_motor declares a voltage of any value: an effector
  // for it takes V or mV as before, and keeps open limits.
  const std::string xml = StandXml(R"(
  <colibri:propulsion name="motor1" rotor="rotor1" model="malpica_dc_motor">
    <colibri:param name="Ke" value="0.05" unit="V*s/rad"/>
    <colibri:param name="Ra" value="0.05" unit="ohm"/>
  </colibri:propulsion>)",
                                   Mixer("name=\"motor1.voltage\" unit=\"mV\" bias=\"14000\" "
                                         "gains=\"1000\""));
  const std::string path = WriteStand("volts_ok", xml);
  const auto ac = colibri::LoadAircraft(path);
  const colibri::EffectorSpec* e = Effector(*ac, "motor1.voltage");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->unit, "V");
  EXPECT_NEAR(MixerOf(*ac).bias[0], 14.0, 1e-12);  // 14000 mV
  EXPECT_EQ(e->lower, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(e->upper, std::numeric_limits<double>::infinity());
}

TEST(PropulsionInput, OneSignalReadAsTwoDimensionsIsRefused) {
  // Two motors on one input signal "shared": a throttle model and a voltage model.
  const std::string xml = StandXml(R"(
  <colibri:propulsion name="motor1" rotor="rotor1" model="test_throttle_motor" input="shared">
    <colibri:param name="Vb" value="22.2" unit="V"/>
    <colibri:param name="Ke" value="0.05" unit="V*s/rad"/>
    <colibri:param name="Rm" value="0.05" unit="ohm"/>
  </colibri:propulsion>
  <colibri:propulsion name="motor2" rotor="rotor2" model="malpica_dc_motor" input="shared">
    <colibri:param name="Ke" value="0.05" unit="V*s/rad"/>
    <colibri:param name="Ra" value="0.05" unit="ohm"/>
  </colibri:propulsion>)",
                                   "", 2);
  const std::string path = WriteStand("two_dimensions", xml);
  COLIBRI_EXPECT_THROW_WITH(colibri::LoadAircraft(path), ConfigError,
                            "<colibri:propulsion name='motor2'>", "input 'shared'",
                            "'test_throttle_motor' of 'motor1' as throttle [-] in [0, 1]",
                            "'malpica_dc_motor' of 'motor2' as voltage [V], any value",
                            "one signal cannot have two dimensions");
}

// ----- the aircraft input and a trim through it -----------------------------------------

TEST(PropulsionInput, UnmixedThrottleIsADimensionlessAircraftInputAndTrims) {
  const std::string path = WriteStand("trim", StandXml(kThrottleMotor));
  const colibri::AircraftDescription d = colibri::ParseAircraftFile(path);
  const auto ac = colibri::BuildAircraft(d);
  const colibri::InputSpec* in = Input(*ac, "motor1.throttle");
  ASSERT_NE(in, nullptr);
  EXPECT_EQ(in->unit, "-");
  ExpectContains(in->description, {"test_throttle_motor", "throttle [-] in [0, 1]"});
  EXPECT_EQ(ac->input(ac->InputIndex("motor1.throttle")).unit, "-");

  colibri::TrimSpec spec;
  spec.targets = {{"rotor1.rpm", 2500.0}};
  const colibri::TrimResult t = colibri::Trim(*ac, spec);
  ASSERT_TRUE(t.converged) << t.message;
  const double omega = t.op.x[ac->StateIndex("motor1.omega")];
  const double q = t.op.x[ac->StateIndex("rotor1.torque")];
  const double delta = t.op.u[ac->InputIndex("motor1.throttle")];
  // Target 2500 rpm = 261.799 rad/s; trim tolerance 1e-8 on scaled residuals.
  EXPECT_NEAR(omega, 2500.0 * M_PI / 30.0, 1e-6);
  // Steady state of I_r Ω̇ = K_e (δ V_b − K_e Ω)/R_m − Q_A (throttle_motor.cpp):
  // δ = (K_e Ω + R_m Q_A / K_e)/V_b. The Ω row is scaled by K_e² Ω/R_m ≈ 13 N m,
  // so a 1e-8 scaled residual is ~1.3e-7 N m, i.e. ~6e-9 in δ; 1e-7.
  EXPECT_NEAR(delta, (kKe * omega + kRm * q / kKe) / kVb, 1e-7);
  // A throttle, not volts: about 14 V of 22.2 V (the stand's "about 14 V holds
  // 2500 rpm", examples/trv80_rotor_stand), i.e. ≈ 0.63.
  EXPECT_GT(delta, 0.55);
  EXPECT_LT(delta, 0.70);
}

// ----- the CLI --------------------------------------------------------------------------

TEST(PropulsionInput, CliShowsTheThrottleDimensionless) {
  PluginPathGuard guard;
  unsetenv("COLIBRI_PLUGIN_PATH");
  // `colibri plugins` with the input plugin's folder on COLIBRI_PLUGIN_PATH.
  const plugin_test::CliRun p = plugin_test::RunCli(
      "plugins", std::string("COLIBRI_PLUGIN_PATH='") + COLIBRI_INPUT_PLUGIN_DIR + "'");
  ASSERT_EQ(p.status, 0) << p.out;
  ExpectContains(p.out, {"  test_throttle_motor  (test_input_motors 1.0.0, ",
                         "input: <name>.throttle [-] in [0, 1]: ESC throttle",
                         "input: <name>.current_command [A] in [0, 60]"});
  // `colibri info` of a stand whose mixer drives the throttle: the effector
  // and the mixer's state are in "-", not V. (The plugin is found in the
  // description's folder.)
  const std::string path = WriteStand(
      "cli_info", StandXml(kThrottleMotor, Mixer("name=\"motor1.throttle\" unit=\"-\" bias=\"0.5\" "
                                                 "gains=\"0.4\"")));
  const plugin_test::CliRun i = plugin_test::RunCli("info '" + path + "'");
  ExpectContains(i.out, {"effectors: motor1.throttle [-]", "motor1.throttle [-] algebraic"});
  EXPECT_EQ(i.out.find("motor1.throttle [V]"), std::string::npos) << i.out;
}

}  // namespace
