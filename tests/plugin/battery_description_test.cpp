// The battery example used by descriptions, end to end (the plugin built in
// tree into COLIBRI_BATTERY_PLUGIN_DIR, found through COLIBRI_PLUGIN_PATH or a
// description's folder): examples/battery_plugin/two_rotor_stand.urdf trimmed
// with the derivative of pack.soc free, checked against the closed forms of
// battery_pack.hpp (1)-(4) and esc_dc_motor.hpp (1)-(2); a motor no battery
// feeds reads its supply as an aircraft input; an element no kind reads stays
// an error listing the plugin's element among the accepted ones; a battery
// load that is not a block is an error at the battery's element; a description
// folder provides the element it uses; and a description that uses only the
// shipped malpica motor does not load the battery library.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "colibri/core/errors.hpp"
#include "colibri/description/aircraft_description.hpp"
#include "colibri/plugin/plugin_manifest.hpp"
#include "plugin/plugin_test_support.hpp"
#include "support/matchers.hpp"

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using plugin_test::ExpectContains;
using plugin_test::PluginPathGuard;
using plugin_test::RunCli;
using plugin_test::ScratchDir;

const std::string kStand =
    std::string(COLIBRI_SOURCE_DIR) + "/examples/battery_plugin/two_rotor_stand.urdf";
const std::string kWithBattery = std::string("COLIBRI_PLUGIN_PATH='") + COLIBRI_BATTERY_PLUGIN_DIR + "'";
// K_e = 5.263 V/krpm in V s/rad (1 krpm = 1000 pi/30 rad/s), R_m = 50 mohm:
// the motors of two_rotor_stand.urdf.
const double kKe = 5.263 * 30.0 / (1000.0 * M_PI);
const double kRm = 0.05;

Json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return Json::parse(in);
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const Json& Entry(const Json& array, const std::string& name) {
  for (const Json& e : array)
    if (e.value("name", std::string()) == name) return e;
  static const Json none;
  ADD_FAILURE() << "no entry '" << name << "' in " << array.dump();
  return none;
}

// Whether a file is mapped into this process (/proc/self/maps).
bool IsMapped(const std::string& path) {
  const std::string want = fs::weakly_canonical(path).string();
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line)) {
    const size_t at = line.find('/');
    if (at != std::string::npos && line.compare(at, std::string::npos, want) == 0) return true;
  }
  return false;
}

TEST(BatteryDescription, TrimWithTheStateOfChargeDriftingMatchesTheClosedForms) {
  const std::string out = ScratchDir("battery_trim");
  const plugin_test::CliRun r =
      RunCli("trim '" + kStand + "' --target rotor1.rpm=2500 --target rotor2.rpm=2200 "
             "--free-derivative pack.soc --out '" + out + "'",
             kWithBattery);
  ASSERT_EQ(r.status, 0) << r.out;
  ExpectContains(r.out, {"trim converged"});
  const Json t = ReadJson(out + "/trim.json");
  ASSERT_TRUE(t["converged"].get<bool>());
  const Json& x = t["states"];
  const Json& u = t["inputs"];
  const Json& p = t["parameters"];
  // The description's values in SI: Q = 5 A h = 18000 C, R_int = 20 mohm.
  EXPECT_EQ(p["pack.capacity"].get<double>(), 18000.0);
  EXPECT_EQ(p["pack.internal_resistance"].get<double>(), 0.02);
  // soc is held at its initial value (it left the unknowns).
  EXPECT_EQ(x["pack.soc"].get<double>(), 0.9);
  ASSERT_TRUE(t["free_derivatives"].contains("pack.soc")) << t["free_derivatives"].dump();
  const double soc_dot = t["free_derivatives"]["pack.soc"].get<double>();
  const double d1 = u["motor1.throttle"].get<double>(), d2 = u["motor2.throttle"].get<double>();
  const double i1 = x["motor1.current"].get<double>(), i2 = x["motor2.current"].get<double>();
  const double v = x["pack.voltage"].get<double>();
  // Tolerances: the trim converges to a scaled residual below 1e-8 (TrimSpec::
  // tolerance); the rows' scales are 5 A (the soc row: the 1C current),
  // 16.8 V (the voltages), K_e Omega_nom ~ 13 V and ~13 N m (the motors'):
  // every row is within 2e-7 of zero in its own unit, taken as 1e-6 below.
  const double i_bus = d1 * i1 + d2 * i2;                     // (4)
  EXPECT_NEAR(18000.0 * soc_dot, -i_bus, 1e-6);                // (3): Q soc' = -I_bus
  EXPECT_NEAR(v, 13.2 + 3.6 * 0.9 - 0.02 * i_bus, 1e-6);      // (1), (2)
  for (int k : {1, 2}) {
    const std::string m = "motor" + std::to_string(k);
    // Each ESC's supply is the bus.
    EXPECT_NEAR(x[m + ".supply_voltage"].get<double>(), v, 1e-6) << m;
    // The motor's rows: K_e i = Q_A (steady speed, r = 1) and
    // R_m i = throttle V - K_e Omega (esc_dc_motor.hpp (1), (2)).
    const Json& rotor = Entry(t["rotors"], "rotor" + std::to_string(k));
    const double i = x[m + ".current"].get<double>();
    const double omega = x[m + ".omega"].get<double>();
    const double delta = u[m + ".throttle"].get<double>();
    EXPECT_NEAR(kKe * i, rotor["torque"].get<double>(), 1e-6) << m;
    EXPECT_NEAR(kRm * i, delta * v - kKe * omega, 1e-6) << m;
    EXPECT_GT(delta, 0.0) << m;  // a throttle, in its range [0, 1]
    EXPECT_LT(delta, 1.0) << m;
  }
  // The targets: 2500 and 2200 rpm (to the target rows' tolerance, 1e-8 of
  // their scale, the nominal speed).
  EXPECT_NEAR(Entry(t["rotors"], "rotor1")["rpm"].get<double>(), 2500.0, 1e-4);
  EXPECT_NEAR(Entry(t["rotors"], "rotor2")["rpm"].get<double>(), 2200.0, 1e-4);
  // Energy: the power at the terminals, V I_bus, is what the motors draw
  // through their ESCs, sum throttle_k V i_k — the motors' own output
  // electrical_power (exact with (4) and v_k = V; rounding only).
  double drawn = 0.0;
  for (const Json& m : t["motors"]) drawn += m["electrical_power"].get<double>();
  EXPECT_NEAR(v * i_bus, drawn, 1e-9 * std::abs(drawn));
  EXPECT_NEAR(v * i_bus, d1 * v * i1 + d2 * v * i2, 1e-9 * std::abs(drawn));
}

TEST(BatteryDescription, AMotorNoBatteryFeedsReadsItsSupplyAsAnAircraftInput) {
  // two_rotor_stand without the battery: motorN.supply_voltage is nobody's
  // state, so it is an input of the aircraft in V (the command the motor
  // declares, input_if_unmixed), which a trim holds at the value set (--fix:
  // the throttles are the unknowns the speed targets determine).
  const std::string dir = ScratchDir("battery_unfed");
  std::string text = ReadText(kStand);
  const size_t from = text.find("  <colibri:battery name=");
  const size_t to = text.find("</colibri:battery>") + std::string("</colibri:battery>").size();
  ASSERT_NE(from, std::string::npos);
  text.erase(from, to - from);
  const std::string urdf = dir + "/unfed.urdf";
  std::ofstream(urdf) << text;
  const plugin_test::CliRun info = RunCli("info '" + urdf + "'", kWithBattery);
  ASSERT_EQ(info.status, 0) << info.out;
  ExpectContains(info.out, {"motor1.supply_voltage", "motor2.supply_voltage"});
  const plugin_test::CliRun r =
      RunCli("trim '" + urdf + "' --set motor1.supply_voltage=15 --set motor2.supply_voltage=15 "
             "--fix motor1.supply_voltage --fix motor2.supply_voltage "
             "--target rotor1.rpm=2500 --target rotor2.rpm=2200 --out '" + dir + "/out'",
             kWithBattery);
  ASSERT_EQ(r.status, 0) << r.out;
  const Json t = ReadJson(dir + "/out/trim.json");
  ASSERT_TRUE(t["converged"].get<bool>());
  EXPECT_EQ(t["inputs"]["motor1.supply_voltage"].get<double>(), 15.0);
  // R_m i = throttle 15 V - K_e Omega (1e-6: the trim's tolerance, as above).
  const double i = t["states"]["motor1.current"].get<double>();
  EXPECT_NEAR(kRm * i, t["inputs"]["motor1.throttle"].get<double>() * 15.0 -
                           kKe * t["states"]["motor1.omega"].get<double>(),
              1e-6);
}

TEST(BatteryDescription, AnElementNoKindReadsStaysAnErrorListingThePluginsElement) {
  const std::string dir = ScratchDir("battery_unknown");
  std::string text = ReadText(kStand);
  const size_t at = text.find("<colibri:battery name");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, std::string("<colibri:battery").size(), "<colibri:batery");
  text.replace(text.find("</colibri:battery>"), std::string("</colibri:battery>").size(),
               "</colibri:batery>");
  const std::string urdf = dir + "/typo.urdf";
  std::ofstream(urdf) << text;
  int line = 1;
  for (size_t k = 0; k < at; ++k) line += text[k] == '\n';
  const plugin_test::CliRun r = RunCli("info '" + urdf + "'", kWithBattery);
  EXPECT_NE(r.status, 0) << r.out;
  ExpectContains(r.out, {urdf + ":" + std::to_string(line) + ":", "<colibri:batery name='pack'>",
                         "unknown colibri element", "accepted under <robot>:", "colibri:battery",
                         "colibri:rotor"});
  // Without the plugin, the battery itself is such an element.
  const plugin_test::CliRun bare = RunCli("info '" + kStand + "'");
  EXPECT_NE(bare.status, 0) << bare.out;
  ExpectContains(bare.out, {"<colibri:propulsion name='motor1'>", "no plugin provides the propulsion model 'esc_dc_motor'"});
}

TEST(BatteryDescription, ALoadThatIsNoBlockIsAnErrorAtTheBattery) {
  const std::string dir = ScratchDir("battery_bad_load");
  std::string text = ReadText(kStand);
  const size_t at = text.find("loads=\"motor1 motor2\"");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, std::string("loads=\"motor1 motor2\"").size(), "loads=\"motor1 motor9\"");
  int line = 1;
  for (size_t k = 0; k < at; ++k) line += text[k] == '\n';
  const std::string urdf = dir + "/bad_load.urdf";
  std::ofstream(urdf) << text;
  const plugin_test::CliRun r = RunCli("info '" + urdf + "'", kWithBattery);
  EXPECT_NE(r.status, 0) << r.out;
  ExpectContains(r.out, {urdf + ":" + std::to_string(line) + ": <colibri:battery name='pack'>",
                         "loads names 'motor9', which is no block of this description",
                         "propulsion blocks: motor1, motor2"});
}

TEST(BatteryDescription, ADescriptionsFolderProvidesTheElementItUses) {
  // The stand, the library and its manifest in one folder, no COLIBRI_PLUGIN_PATH.
  PluginPathGuard guard;
  unsetenv("COLIBRI_PLUGIN_PATH");
  const std::string dir = ScratchDir("battery_beside");
  const std::string urdf = dir + "/two_rotor_stand.urdf";
  fs::copy_file(kStand, urdf);
  const std::string lib = plugin_test::CopyPlugin(plugin_test::BatteryPluginLib(),
                                                  dir + "/libcolibri_battery.so");
  const plugin_test::CliRun listing = RunCli("plugins '" + urdf + "'");
  EXPECT_EQ(listing.status, 0) << listing.out;
  ExpectContains(listing.out,
                 {dir + "  [the description's folder; only for the models it names: esc_dc_motor; "
                        "and the elements: <colibri:battery>]",
                  "<colibri:battery>  (battery 1.0.0, " + lib + ")", "found: the description's folder"});
  const plugin_test::CliRun info = RunCli("info '" + urdf + "'");
  EXPECT_EQ(info.status, 0) << info.out;
  ExpectContains(info.out, {"pack", "pack.soc"});
}

TEST(BatteryDescription, ADescriptionLoadsOnlyTheLibrariesItUses) {
  // The battery plugin (a private copy) on COLIBRI_PLUGIN_PATH, the shipped
  // malpica next to libcolibri. The TRV-80 stand uses malpica only.
  PluginPathGuard guard;
  const std::string dir = ScratchDir("battery_not_loaded");
  const std::string lib =
      plugin_test::CopyPlugin(plugin_test::BatteryPluginLib(), dir + "/libcolibri_battery.so");
  setenv("COLIBRI_PLUGIN_PATH", dir.c_str(), 1);
  {
    const colibri::AircraftDescription d = colibri::ParseAircraftFile(
        std::string(COLIBRI_SOURCE_DIR) + "/examples/trv80_rotor_stand/trv80_rotor_stand.urdf");
    const std::unique_ptr<colibri::Aircraft> ac = colibri::BuildAircraft(d);
    ASSERT_NE(d.plugins, nullptr);
    // Its registry saw the battery (in the manifests) but opened malpica only.
    ASSERT_EQ(d.plugins->Kinds().size(), 1u);
    ASSERT_EQ(d.plugins->loaded().size(), 1u);
    EXPECT_EQ(fs::path(d.plugins->loaded()[0]).filename(), "libcolibri_malpica_dc_motor.so");
    EXPECT_FALSE(IsMapped(lib));
  }
  // The two-rotor stand uses both of the battery library's kinds: it is opened.
  const colibri::AircraftDescription d = colibri::ParseAircraftFile(kStand);
  ASSERT_NE(d.plugins, nullptr);
  EXPECT_EQ(d.plugins->loaded(), std::vector<std::string>{lib});
  EXPECT_TRUE(IsMapped(lib));
  const std::unique_ptr<colibri::Aircraft> ac = colibri::BuildAircraft(d);
  EXPECT_GE(ac->StateIndex("pack.soc"), 0);
}

}  // namespace
