// The battery example's blocks and kind (examples/battery_plugin), compiled
// into this test (not loaded): BatteryPack's rows and outputs against
// battery_pack.hpp's equations (1)-(4) at hand-picked points, EscDcMotor's
// against esc_dc_motor.hpp's (1)-(2), exact Jacobians against finite
// differences, and the <colibri:battery> kind reading its element and building
// the block after the motors it feeds (a BuildContext of the test's own).
// The same sources, built as the plugin, are tested through the loader in
// manifest_test.cpp.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "battery_pack.hpp"
#include "colibri/core/errors.hpp"
#include "colibri/testing/block_harness.hpp"
#include "esc_dc_motor.hpp"
#include "plugin/fake_build_context.hpp"
#include "support/matchers.hpp"

namespace {

using battery_example::BatteryConfig;
using battery_example::BatteryPack;
using battery_example::EscDcMotor;
using colibri::ConfigError;
using colibri::testing::BlockHarness;

// Two loads; Q = 5 A h = 18000 C (1 A h = 3600 C), V_oc from 13.2 V (empty)
// to 16.8 V (full), R_int = 20 mohm, soc0 = 0.9.
BatteryConfig PackConfig() {
  BatteryConfig c;
  c.name = "pack";
  for (const char* m : {"motor1", "motor2"})
    c.loads.push_back({m, std::string(m) + ".throttle", std::string(m) + ".current",
                       std::string(m) + ".supply_voltage"});
  c.capacity = 18000.0;
  c.voltage_full = 16.8;
  c.voltage_empty = 13.2;
  c.internal_resistance = 0.02;
  c.state_of_charge = 0.9;
  return c;
}

colibri::PropulsionConfig MotorConfig(const std::string& name, double gear) {
  colibri::PropulsionConfig c;
  c.name = name;
  c.rotor = "rotor1";
  c.rotor_inertia = 0.0038;
  c.omega_nominal = 261.8;
  c.input = name + ".throttle";  // what the registry names it (the declared input)
  c.params = {{"Ke", 0.05}, {"Rm", 0.05}, {"J", 1e-4}, {"gear_ratio", gear}};
  return c;
}

// Max |exact − finite differences| relative to the largest entry: both are
// exact for these bilinear rows up to rounding of the central difference.
void ExpectExactJacobian(BlockHarness& h) {
  const Eigen::MatrixXd ja = h.Jacobian(), jf = h.FiniteDifferenceJacobian();
  const double scale = std::max(1.0, ja.cwiseAbs().maxCoeff());
  EXPECT_LT((ja - jf).cwiseAbs().maxCoeff(), 1e-7 * scale) << "exact:\n" << ja << "\nFD:\n" << jf;
}

// ---- BatteryPack ----------------------------------------------------------------------

TEST(BatteryPack, DeclaresItsStatesInTheDocumentedOrder) {
  const BatteryPack b(PackConfig());
  ASSERT_EQ(b.num_states(), 4);
  EXPECT_EQ(b.states()[0].name, "pack.soc");
  EXPECT_EQ(b.states()[0].kind, colibri::StateKind::kDifferential);
  EXPECT_EQ(b.states()[0].initial, 0.9);  // state_of_charge as given
  EXPECT_EQ(b.states()[1].name, "pack.voltage");
  EXPECT_EQ(b.states()[1].kind, colibri::StateKind::kAlgebraic);
  // V_oc(0.9) = 13.2 + 3.6 * 0.9 = 16.44 V, eq. (1): the open-circuit voltage
  // (no current yet) as the guess; rounding of the sum only.
  EXPECT_NEAR(b.states()[1].initial, 16.44, 1e-12);
  EXPECT_EQ(b.states()[2].name, "motor1.supply_voltage");
  EXPECT_EQ(b.states()[3].name, "motor2.supply_voltage");
  EXPECT_EQ(b.states()[3].kind, colibri::StateKind::kAlgebraic);
  ASSERT_EQ(b.num_refs(), 4);  // per load its throttle and current, in `loads` order
  EXPECT_EQ(b.refs()[0].name, "motor1.throttle");
  EXPECT_EQ(b.refs()[1].name, "motor1.current");
  EXPECT_EQ(b.refs()[2].name, "motor2.throttle");
  EXPECT_EQ(b.refs()[3].name, "motor2.current");
  ASSERT_EQ(b.num_params(), 4);
  EXPECT_EQ(b.params()[0].name, "pack.capacity");
  EXPECT_EQ(b.params()[0].value, 18000.0);
  EXPECT_EQ(b.params()[3].name, "pack.internal_resistance");
}

TEST(BatteryPack, RowsAreTheEquationsOfItsHeader) {
  const BatteryPack b(PackConfig());
  BlockHarness h(b);
  h.SetState("pack.soc", 0.5);
  h.SetStateDot("pack.soc", -1e-4);
  h.SetState("pack.voltage", 14.9);
  h.SetState("motor1.supply_voltage", 14.9);
  h.SetState("motor2.supply_voltage", 15.0);
  h.SetRef("motor1.throttle", 0.6);
  h.SetRef("motor1.current", 10.0);
  h.SetRef("motor2.throttle", 0.4);
  h.SetRef("motor2.current", 20.0);
  const Eigen::VectorXd r = h.Residual();
  // By hand: I_bus = 0.6*10 + 0.4*20 = 14 A (4); V_oc = 13.2 + 3.6*0.5 = 15 V (1).
  // Tolerances: rounding of a few products of order 1e4 at most.
  EXPECT_NEAR(r[0], 18000.0 * -1e-4 + 14.0, 1e-11);  // (3): Q soc' + I_bus = 12.2 A
  EXPECT_NEAR(r[1], 14.9 - (15.0 - 0.02 * 14.0), 1e-12);  // (2): 0.18 V
  EXPECT_NEAR(r[2], 0.0, 1e-15);                       // v_1 - V
  EXPECT_NEAR(r[3], 15.0 - 14.9, 1e-12);               // v_2 - V = 0.1 V
  // Outputs: I_bus, V I_bus = 208.6 W, V_oc, R I_bus^2 = 3.92 W.
  EXPECT_NEAR(h.Output("pack.current"), 14.0, 1e-12);
  EXPECT_NEAR(h.Output("pack.power"), 14.9 * 14.0, 1e-12);
  EXPECT_NEAR(h.Output("pack.open_circuit_voltage"), 15.0, 1e-12);
  EXPECT_NEAR(h.Output("pack.heat"), 0.02 * 14.0 * 14.0, 1e-12);
  // A few entries of the Jacobian by hand (z = [x' (4) | x (4) | p (4) | refs (4)]):
  const Eigen::MatrixXd j = h.Jacobian();
  EXPECT_NEAR(j(0, 0), 18000.0, 1e-9);     // d r_soc / d soc' = Q
  EXPECT_NEAR(j(0, 12), 10.0, 1e-12);      // d r_soc / d throttle_1 = i_1
  EXPECT_NEAR(j(1, 4), -3.6, 1e-12);       // d r_V / d soc = -(V_full - V_empty)
  EXPECT_NEAR(j(1, 15), 0.02 * 0.4, 1e-15);  // d r_V / d i_2 = R_int throttle_2
  EXPECT_NEAR(j(0, 8), -1e-4, 1e-15);      // d r_soc / d Q = soc'
  ExpectExactJacobian(h);
}

TEST(BatteryPack, SteadyDischargeSatisfiesEveryRow) {
  // The closed form a trim with the derivative of soc free must find:
  // soc' = -I_bus/Q (3), V = V_oc(soc) - R_int I_bus (2), v_k = V.
  const BatteryPack b(PackConfig());
  BlockHarness h(b);
  const double i_bus = 0.7 * 12.0 + 0.55 * 9.0;  // 13.35 A (4)
  const double v = 13.2 + 3.6 * 0.9 - 0.02 * i_bus;
  h.SetState("pack.soc", 0.9);
  h.SetStateDot("pack.soc", -i_bus / 18000.0);
  h.SetState("pack.voltage", v);
  h.SetState("motor1.supply_voltage", v);
  h.SetState("motor2.supply_voltage", v);
  h.SetRef("motor1.throttle", 0.7);
  h.SetRef("motor1.current", 12.0);
  h.SetRef("motor2.throttle", 0.55);
  h.SetRef("motor2.current", 9.0);
  EXPECT_LT(h.Residual().cwiseAbs().maxCoeff(), 1e-12);  // rounding only
  // Energy: the power at the terminals is what the ESCs pass on,
  // V I_bus = sum_k (throttle_k V) i_k (exact with (4)).
  EXPECT_NEAR(h.Output("pack.power"), 0.7 * v * 12.0 + 0.55 * v * 9.0, 1e-12);
}

TEST(BatteryPack, RefusesConfigurationsOutOfRange) {
  auto with = [](auto change) {
    BatteryConfig c = PackConfig();
    change(c);
    return c;
  };
  COLIBRI_EXPECT_THROW_WITH(BatteryPack(with([](BatteryConfig& c) { c.capacity = 0.0; })),
                            ConfigError, "battery 'pack'", "capacity must be > 0");
  COLIBRI_EXPECT_THROW_WITH(BatteryPack(with([](BatteryConfig& c) { c.voltage_empty = 17.0; })),
                            ConfigError, "voltage_empty < voltage_full");
  COLIBRI_EXPECT_THROW_WITH(BatteryPack(with([](BatteryConfig& c) { c.state_of_charge = 0.0; })),
                            ConfigError, "state_of_charge must be in (0, 1]");
  COLIBRI_EXPECT_THROW_WITH(
      BatteryPack(with([](BatteryConfig& c) { c.internal_resistance = -1.0; })), ConfigError,
      "internal_resistance must be >= 0");
  COLIBRI_EXPECT_THROW_WITH(BatteryPack(with([](BatteryConfig& c) { c.loads.clear(); })),
                            ConfigError, "feeds no load");
}

// ---- EscDcMotor --------------------------------------------------------------------------

TEST(EscDcMotor, RowsAreTheEquationsOfItsHeader) {
  const EscDcMotor m(MotorConfig("motor1", 2.0));
  BlockHarness h(m);
  h.SetState("motor1.omega", 250.0);
  h.SetStateDot("motor1.omega", 10.0);
  h.SetState("motor1.current", 20.0);
  h.SetRef("motor1.throttle", 0.8);
  h.SetRef("motor1.supply_voltage", 15.0);
  h.SetRef("rotor1.torque", 0.9);
  const Eigen::VectorXd r = h.Residual();
  // By hand, r = 2: K_e r = 0.1 V s/rad, I_r + J r^2 = 0.0038 + 4e-4 = 0.0042 kg m^2.
  // (2): 0.0042*10 - (0.1*20 - 0.9) = -1.058 N m; (1): 0.05*20 - (0.8*15 - 0.1*250) = 14 V.
  EXPECT_NEAR(r[0], 0.0042 * 10.0 - (0.1 * 20.0 - 0.9), 1e-12);
  EXPECT_NEAR(r[1], 0.05 * 20.0 - (0.8 * 15.0 - 0.1 * 250.0), 1e-12);
  EXPECT_NEAR(h.Output("motor1.electrical_power"), 0.8 * 15.0 * 20.0, 1e-12);  // 240 W
  EXPECT_NEAR(h.Output("motor1.motor_voltage"), 12.0, 1e-12);
  ExpectExactJacobian(h);
  // The drive's inertias (propulsion_model.hpp): J r^2 = 4e-4, s J r = 2e-4 kg m^2.
  int found = 0;
  for (const auto& p : m.params()) {
    if (p.name == "motor1.drive_inertia") {
      EXPECT_NEAR(p.value, 4e-4, 1e-18);
      ++found;
    }
    if (p.name == "motor1.drive_momentum") {
      EXPECT_NEAR(p.value, 2e-4, 1e-18);
      ++found;
    }
  }
  EXPECT_EQ(found, 2);
}

TEST(EscDcMotor, SteadyStateIsTheClosedForm) {
  // i = Q_A/(K_e r) = 0.9/0.05 = 18 A; throttle = (K_e r Omega + R_m i)/v_s
  // = (0.05*120 + 0.05*18)/15 = 0.46 (direct drive, r = 1).
  const EscDcMotor m(MotorConfig("motor1", 1.0));
  BlockHarness h(m);
  h.SetState("motor1.omega", 120.0);
  h.SetState("motor1.current", 0.9 / 0.05);
  h.SetRef("motor1.throttle", (0.05 * 120.0 + 0.05 * 18.0) / 15.0);
  h.SetRef("motor1.supply_voltage", 15.0);
  h.SetRef("rotor1.torque", 0.9);
  EXPECT_LT(h.Residual().cwiseAbs().maxCoeff(), 1e-12);  // rounding only
}

TEST(EscDcMotor, DeclaresItsSupplyAsACommandAnAircraftInputWhenUnfed) {
  const EscDcMotor m(MotorConfig("motor1", 1.0));
  const colibri::CommandSpec* supply = nullptr;
  for (const auto& c : m.facts().commands)
    if (c.signal == "motor1.supply_voltage") supply = &c;
  ASSERT_NE(supply, nullptr);
  EXPECT_EQ(supply->dimension, colibri::Dimension::kVoltage);
  EXPECT_EQ(supply->min, 0.0);
  EXPECT_EQ(supply->max, std::numeric_limits<double>::infinity());
  EXPECT_TRUE(supply->input_if_unmixed);
  EXPECT_EQ(m.states()[1].name, "motor1.current");
  EXPECT_EQ(m.states()[1].kind, colibri::StateKind::kAlgebraic);
  // What a battery reads of it.
  const battery_example::BatteryLoad& load = m;
  EXPECT_EQ(load.ThrottleSignal(), "motor1.throttle");
  EXPECT_EQ(load.CurrentState(), "motor1.current");
  EXPECT_EQ(load.SupplySignal(), "motor1.supply_voltage");
}

TEST(EscDcMotor, RefusesBadParameters) {
  colibri::PropulsionConfig c = MotorConfig("motor1", 1.0);
  c.params["Rm"] = 0.0;
  COLIBRI_EXPECT_THROW_WITH(EscDcMotor{c}, ConfigError, "esc_dc_motor 'motor1'", "Rm must be > 0");
  c = MotorConfig("motor1", 1.0);
  c.params["motor_sense"] = 0.5;
  COLIBRI_EXPECT_THROW_WITH(EscDcMotor{c}, ConfigError, "motor_sense");
}

// ---- the <colibri:battery> kind ------------------------------------------------------------

const char* kElement = R"(<colibri:battery name="pack" loads="motor1 motor2">
  <colibri:param name="capacity" value="5" unit="A*h"/>
  <colibri:param name="voltage_full" value="16.8" unit="V"/>
  <colibri:param name="voltage_empty" value="13200" unit="mV"/>
  <colibri:param name="internal_resistance" value="20" unit="mohm"/>
  <colibri:param name="state_of_charge" value="0.9"/>
</colibri:battery>)";

std::unique_ptr<colibri::Component> Parse(const std::string& xml, colibri::DescriptionContext& ctx) {
  plugin_test::XmlElement e(xml);
  const colibri::ComponentKind& kind = *battery_example::BatteryKind();
  const colibri::ElementReader reader(e.element, kind.spec(), "test.urdf", ".");
  std::unique_ptr<colibri::Component> c = kind.Parse(reader, ctx);
  c->where = reader.Where();
  return c;
}

// Two esc_dc_motor blocks already built (a battery builds after the drives).
void AddMotors(plugin_test::FakeBuildContext& ctx) {
  for (const char* m : {"motor1", "motor2"})
    ctx.Add(colibri::BlockPtr(new EscDcMotor(MotorConfig(m, 1.0))), colibri::block_rank::kDrive);
}

TEST(BatteryKind, ReadsItsElementInSIAndBuildsAfterTheMotorsItFeeds) {
  const colibri::ElementSpec& spec = battery_example::BatteryKind()->spec();
  EXPECT_EQ(spec.element, "colibri:battery");
  EXPECT_EQ(spec.model, "");
  ASSERT_NE(spec.Param("capacity"), nullptr);
  EXPECT_EQ(spec.Param("capacity")->dimension, colibri::Dimension::kCharge);
  EXPECT_TRUE(spec.Param("capacity")->required);
  EXPECT_EQ(spec.Param("state_of_charge")->default_value, 1.0);

  plugin_test::FakeBuildContext ctx;
  const auto c = Parse(kElement, ctx.desc);
  EXPECT_EQ(c->block_names, std::vector<std::string>{"pack"});
  EXPECT_TRUE(ctx.desc.NameTaken("pack"));
  // After the drives, so that it can ask the motors for their signals.
  EXPECT_GT(c->build_stage(), colibri::build_order::kDrive);
  AddMotors(ctx);
  c->Build(ctx);
  ASSERT_EQ(ctx.added.size(), 3u);
  const auto* pack = dynamic_cast<const BatteryPack*>(ctx.added[2].first.get());
  ASSERT_NE(pack, nullptr);
  EXPECT_EQ(ctx.added[2].second, colibri::block_rank::kElectrical);
  // SI: 5 A h = 18000 C, 13200 mV = 13.2 V, 20 mohm = 0.02 ohm (units.hpp tables).
  EXPECT_DOUBLE_EQ(pack->config().capacity, 18000.0);
  EXPECT_DOUBLE_EQ(pack->config().voltage_empty, 13.2);
  EXPECT_DOUBLE_EQ(pack->config().internal_resistance, 0.02);
  EXPECT_DOUBLE_EQ(pack->config().state_of_charge, 0.9);
  // The motors' own signals, and the supply of each now driven by the battery.
  ASSERT_EQ(pack->num_refs(), 4);
  EXPECT_EQ(pack->refs()[0].name, "motor1.throttle");
  EXPECT_EQ(pack->refs()[3].name, "motor2.current");
  EXPECT_EQ(ctx.driven,
            (std::vector<std::string>{"motor1.supply_voltage", "motor2.supply_voltage"}));
}

TEST(BatteryKind, BadElementsAreErrorsAtTheirLine) {
  plugin_test::FakeBuildContext ctx;
  std::string soc = kElement;
  soc.replace(soc.find("value=\"0.9\""), 11, "value=\"1.5\"");
  COLIBRI_EXPECT_THROW_WITH(Parse(soc, ctx.desc), ConfigError, "test.urdf:6:", "state_of_charge",
                            "(0, 1]");
  plugin_test::FakeBuildContext ctx2;
  std::string twice = kElement;
  twice.replace(twice.find("motor1 motor2"), 13, "motor1 motor1");
  COLIBRI_EXPECT_THROW_WITH(Parse(twice, ctx2.desc), ConfigError, "test.urdf:1:", "loads",
                            "loads names 'motor1' twice");
  plugin_test::FakeBuildContext ctx3;
  std::string full = kElement;
  full.replace(full.find("value=\"16.8\""), 12, "value=\"12.0\"");
  COLIBRI_EXPECT_THROW_WITH(Parse(full, ctx3.desc), ConfigError, "voltage_full",
                            "must be > voltage_empty");
  plugin_test::FakeBuildContext ctx4;
  std::string none = kElement;
  none.erase(none.find("  <colibri:param name=\"capacity\""),
             std::string("  <colibri:param name=\"capacity\" value=\"5\" unit=\"A*h\"/>\n").size());
  COLIBRI_EXPECT_THROW_WITH(Parse(none, ctx4.desc), ConfigError, "capacity");
}

// A block that is not a battery load.
class NotAMotor final : public colibri::Block {
 public:
  explicit NotAMotor(std::string n) : Block(std::move(n)) {}
  std::string type_name() const override { return "NotAMotor"; }

 protected:
  void DoCalcResidual(const colibri::EvalContext&, const colibri::LocalView<double>&,
                      double*) const override {}
};

TEST(BatteryKind, LoadsMustBeMotorsThatTakeTheirSupplyFromIt) {
  plugin_test::FakeBuildContext ctx;
  const auto c = Parse(kElement, ctx.desc);
  ctx.Add(colibri::BlockPtr(new EscDcMotor(MotorConfig("motor1", 1.0))), colibri::block_rank::kDrive);
  COLIBRI_EXPECT_THROW_WITH(c->Build(ctx), ConfigError, "test.urdf:1:", "loads names 'motor2'",
                            "no block of this description");
  ctx.Add(colibri::BlockPtr(new NotAMotor("motor2")), colibri::block_rank::kDrive);
  COLIBRI_EXPECT_THROW_WITH(c->Build(ctx), ConfigError, "'motor2', a NotAMotor",
                            "does not take its supply from a battery");
}

}  // namespace
