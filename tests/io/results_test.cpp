// The JSON result files (src/io/results.cpp) and the linear model's CSV files:
// trim.json written and read back (bit for bit, whatever the formatting), one
// test per class of bad file (the message names the file and the key's JSON
// pointer), the rule for states a trim file may lack, the totals engineers look
// for (checked against hand calculations from the file's own per-rotor
// numbers and against independent closed forms), and linear_model.json.
//
// The aircraft is the hand-built coaxial stand of coaxial_stand.hpp (two disk
// rotors, one motor with an electrical model and one without).

#include "colibri/io/results.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "colibri/description/aircraft_description.hpp"
#include "colibri/solvers/periodic.hpp"
#include "colibri/version.hpp"
#include "io/coaxial_stand.hpp"

namespace colibri {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path Scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("colibri_io_results_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

json Load(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

void Save(const json& j, const fs::path& p, int indent = 2) {
  std::ofstream out(p);
  out << j.dump(indent);
}

// The stand trimmed once for all tests of this file.
struct Stand {
  std::unique_ptr<Aircraft> ac = testing::BuildCoaxialStand();
  TrimResult trim = Trim(*ac, testing::CoaxialStandTrim());
};
const Stand& TheStand() {
  static const Stand s;
  return s;
}

// A trim.json of the stand in a fresh folder.
fs::path WriteStandTrim(const std::string& name) {
  const fs::path p = Scratch(name) / "trim.json";
  WriteTrimJson(*TheStand().ac, TheStand().trim, p.string());
  return p;
}

// The ConfigError message of reading `p` (empty if it reads).
std::string ReadError(const fs::path& p, const TrimReadOptions& opt = {}) {
  try {
    ReadTrimJson(*TheStand().ac, p.string(), opt);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// Edits the stand's trim.json with `edit`, saves it, and returns the error of
// reading it; the message must start with the file's path.
std::string ErrorAfter(const std::string& name, const std::function<void(json&)>& edit) {
  const fs::path p = WriteStandTrim(name);
  json j = Load(p);
  edit(j);
  Save(j, p);
  const std::string e = ReadError(p);
  EXPECT_EQ(e.rfind(p.string() + ": ", 0), 0u) << "the message names the file: " << e;
  return e;
}

void ExpectSamePoint(const OperatingPoint& a, const OperatingPoint& b) {
  // 17 significant digits (nlohmann's round-trip formatting) give back the same
  // double: equal, not near.
  ASSERT_EQ(a.x.size(), b.x.size());
  for (long i = 0; i < a.x.size(); ++i) {
    EXPECT_EQ(a.x[i], b.x[i]) << "x " << i;
    EXPECT_EQ(a.xdot[i], b.xdot[i]) << "xdot " << i;
  }
  ASSERT_EQ(a.u.size(), b.u.size());
  for (long i = 0; i < a.u.size(); ++i) EXPECT_EQ(a.u[i], b.u[i]) << "u " << i;
  ASSERT_EQ(a.p.size(), b.p.size());
  for (long i = 0; i < a.p.size(); ++i) EXPECT_EQ(a.p[i], b.p[i]) << "p " << i;
  EXPECT_EQ(a.periodic_harmonics, b.periodic_harmonics);
  ASSERT_EQ(a.periodic.size(), b.periodic.size());
  for (long i = 0; i < a.periodic.size(); ++i) EXPECT_EQ(a.periodic[i], b.periodic[i]) << i;
}

TEST(TrimJson, TheStandTrims) {
  ASSERT_TRUE(TheStand().trim.converged) << TheStand().trim.message;
}

TEST(TrimJson, CarriesItsSchemaAndVersion) {
  const json j = Load(WriteStandTrim("schema"));
  EXPECT_EQ(j.at("schema"), "colibri.trim");
  EXPECT_EQ(j.at("schema_version"), 1);
  EXPECT_TRUE(j.at("schema_version").is_number_integer());
  EXPECT_EQ(j.at("colibri_version"), std::string(kVersion));
}

TEST(TrimJson, RoundTripIsBitExact) {
  const fs::path p = WriteStandTrim("round_trip");
  const TrimFile f = ReadTrimJson(*TheStand().ac, p.string());
  ExpectSamePoint(f.op, TheStand().trim.op);
  EXPECT_TRUE(f.converged);
  EXPECT_EQ(f.message, TheStand().trim.message);
  EXPECT_EQ(f.colibri_version, std::string(kVersion));
  EXPECT_TRUE(f.defaulted_states.empty());
  // The trim solved no parameter and the test set none: all as the aircraft's.
  EXPECT_TRUE(f.changed_parameters.empty());
}

TEST(TrimJson, ReformattedAndKeySortedFileReadsTheSame) {
  const fs::path p = WriteStandTrim("reformatted");
  // nlohmann::json (not ordered_json) sorts the keys; indent 7 moves every line.
  Save(Load(p), p, 7);
  std::ifstream in(p);
  std::string first, second;
  std::getline(in, first);
  std::getline(in, second);
  ASSERT_EQ(second.rfind("       \"", 0), 0u) << "indent 7: " << second;
  const TrimFile f = ReadTrimJson(*TheStand().ac, p.string());
  ExpectSamePoint(f.op, TheStand().trim.op);
  // And on one line, no whitespace at all.
  Save(Load(p), p, -1);
  ExpectSamePoint(ReadTrimJson(*TheStand().ac, p.string()).op, TheStand().trim.op);
}

TEST(TrimJson, ParametersTheTrimChangedAreReadAndNamed) {
  TrimResult t = TheStand().trim;
  const int ke = TheStand().ac->ParamIndex("m_up.Ke");
  t.op.p[ke] *= 1.25;  // as if the trim had solved for it (--free m_up.Ke)
  const fs::path p = Scratch("params") / "trim.json";
  WriteTrimJson(*TheStand().ac, t, p.string());
  const TrimFile f = ReadTrimJson(*TheStand().ac, p.string());
  EXPECT_EQ(f.op.p[ke], t.op.p[ke]);
  EXPECT_EQ(f.changed_parameters, std::vector<std::string>{"m_up.Ke"});
}

TEST(TrimJson, SasReferencesAreNotNamedAsChanged) {
  // The example quadrotor has a SAS; its trim stores the trimmed attitude and
  // rates as the SAS's references (SPEC §4), which then differ from the
  // description's defaults without being worth a note.
  auto ac = LoadAircraft(std::string(COLIBRI_SOURCE_DIR) + "/examples/quadrotor/quadrotor.urdf");
  const TrimResult t = Trim(*ac, TrimSpec{});
  const fs::path p = Scratch("sas") / "trim.json";
  WriteTrimJson(*ac, t, p.string());
  const TrimFile f = ReadTrimJson(*ac, p.string());
  const Eigen::VectorXd p0 = ac->DefaultParams();
  int differing = 0;
  for (int q = 0; q < ac->num_params(); ++q) {
    EXPECT_EQ(f.op.p[q], t.op.p[q]) << ac->param(q).name;
    if (ac->param(q).name.rfind("sas.ref.", 0) == 0 && t.op.p[q] != p0[q]) ++differing;
  }
  EXPECT_GT(differing, 0) << "the test needs a SAS reference that the trim changed";
  EXPECT_TRUE(f.changed_parameters.empty()) << f.changed_parameters.front();
}

// ----- one test per class of bad file ----------------------------------------

TEST(TrimJsonErrors, NotJson) {
  const fs::path p = Scratch("not_json") / "trim.json";
  std::ofstream(p) << "{\"schema\": \"colibri.trim\",\n  \"states\": {\"body.u\" 0}}";
  const std::string e = ReadError(p);
  EXPECT_EQ(e.rfind(p.string() + ": not valid JSON: ", 0), 0u) << e;
  EXPECT_NE(e.find("line 2"), std::string::npos) << "where: " << e;
}

TEST(TrimJsonErrors, MissingFile) {
  const std::string e = ReadError("/nonexistent/trim.json");
  EXPECT_EQ(e, "/nonexistent/trim.json: cannot open the file");
}

TEST(TrimJsonErrors, FileOfColibri01WithoutSchema) {
  const std::string e = ErrorAfter("no_schema", [](json& j) {
    j.erase("schema");
    j.erase("schema_version");
    j.erase("colibri_version");
  });
  EXPECT_NE(e.find("no \"schema\" key"), std::string::npos) << e;
  EXPECT_NE(e.find("colibri 0.1"), std::string::npos) << e;
  EXPECT_NE(e.find("re-run the trim"), std::string::npos) << e;
}

TEST(TrimJsonErrors, AnotherSchema) {
  const std::string e = ErrorAfter("wrong_schema", [](json& j) { j["schema"] = "colibri.linear_model"; });
  EXPECT_NE(e.find(": /schema: expected \"colibri.trim\", got \"colibri.linear_model\""),
            std::string::npos)
      << e;
}

TEST(TrimJsonErrors, NewerSchemaVersion) {
  const std::string e = ErrorAfter("newer", [](json& j) {
    j["schema_version"] = 2;
    j["colibri_version"] = "9.0.0";
  });
  EXPECT_NE(e.find(": /schema_version: version 2 was written by a newer colibri (9.0.0)"),
            std::string::npos)
      << e;
  const std::string f = ErrorAfter("version_type", [](json& j) { j["schema_version"] = "1"; });
  EXPECT_NE(f.find(": /schema_version: expected an integer, got a string"), std::string::npos) << f;
}

TEST(TrimJsonErrors, MissingKey) {
  for (const char* key : {"inputs", "states", "state_derivatives", "parameters", "free_derivatives",
                          "periodic", "converged"}) {
    const std::string e = ErrorAfter(std::string("missing_") + key, [&](json& j) { j.erase(key); });
    EXPECT_NE(e.find(std::string(": /") + key + ": missing"), std::string::npos) << e;
  }
  const std::string h = ErrorAfter("missing_harmonics", [](json& j) { j["periodic"].erase("harmonics"); });
  EXPECT_NE(h.find(": /periodic/harmonics: missing"), std::string::npos) << h;
}

TEST(TrimJsonErrors, MistypedValue) {
  const std::string e = ErrorAfter("string", [](json& j) { j["states"]["body.u"] = "0.0"; });
  EXPECT_NE(e.find("trim.json: /states/body.u: expected a number, got a string"), std::string::npos)
      << e;
  const std::string n = ErrorAfter("null", [](json& j) { j["inputs"]["m_up.voltage"] = nullptr; });
  EXPECT_NE(n.find(": /inputs/m_up.voltage: expected a number, got null"), std::string::npos) << n;
  const std::string a = ErrorAfter("array", [](json& j) { j["states"] = json::array(); });
  EXPECT_NE(a.find(": /states: expected an object, got an array"), std::string::npos) << a;
  const std::string b = ErrorAfter("bool", [](json& j) { j["converged"] = 1; });
  EXPECT_NE(b.find(": /converged: expected true or false, got a number"), std::string::npos) << b;
}

TEST(TrimJsonErrors, NamesTheAircraftDoesNotHave) {
  const std::string s = ErrorAfter("state", [](json& j) { j["states"]["upper.thrusst"] = 1.0; });
  EXPECT_NE(s.find(": /states/upper.thrusst: no state named 'upper.thrusst'"), std::string::npos) << s;
  const std::string i = ErrorAfter("input", [](json& j) { j["inputs"]["collective"] = 1.0; });
  EXPECT_NE(i.find(": /inputs/collective: no input named 'collective'"), std::string::npos) << i;
  const std::string p = ErrorAfter("param", [](json& j) { j["parameters"]["m_up.Kv"] = 1.0; });
  EXPECT_NE(p.find(": /parameters/m_up.Kv: no parameter named 'm_up.Kv'"), std::string::npos) << p;
  const std::string d = ErrorAfter("derivative", [](json& j) { j["free_derivatives"]["battery.soc"] = -1e-4; });
  EXPECT_NE(d.find(": /free_derivatives/battery.soc: no state named 'battery.soc'"), std::string::npos)
      << d;
  // JSON pointer escaping (RFC 6901): '/' in a key is written "~1".
  const std::string q = ErrorAfter("slash", [](json& j) { j["states"]["a/b"] = 1.0; });
  EXPECT_NE(q.find(": /states/a~1b: "), std::string::npos) << q;
}

TEST(TrimJsonErrors, MissingInputOrParameter) {
  const std::string i = ErrorAfter("no_input", [](json& j) { j["inputs"].erase("m_lo.speed_command"); });
  EXPECT_NE(i.find(": /inputs/m_lo.speed_command: missing"), std::string::npos) << i;
  const std::string p = ErrorAfter("no_param", [](json& j) { j["parameters"].erase("m_up.Ra"); });
  EXPECT_NE(p.find(": /parameters/m_up.Ra: missing"), std::string::npos) << p;
  const std::string d = ErrorAfter("no_xdot", [](json& j) { j["state_derivatives"].erase("upper.v0"); });
  EXPECT_NE(d.find(": /state_derivatives/upper.v0: missing"), std::string::npos) << d;
}

// ----- states a trim file may lack ----------------------------------------------

TEST(TrimJsonMissingStates, AStateTheTrimLeftDriftingTakesItsDeclaredInitialValue) {
  // m_up.omega stands for a slowly drifting state (a battery's charge): it
  // belongs to a propulsion model, not to the body or a rotor. The file lists
  // it in free_derivatives and lacks its value.
  TrimResult t = TheStand().trim;
  t.free_derivatives = {{"m_up.omega", 0.25}};
  const fs::path p = Scratch("drifting") / "trim.json";
  WriteTrimJson(*TheStand().ac, t, p.string());
  json j = Load(p);
  EXPECT_EQ(j.at("free_derivatives"), json({{"m_up.omega", 0.25}}));
  j["states"].erase("m_up.omega");
  j["state_derivatives"].erase("m_up.omega");
  Save(j, p);
  const Aircraft& ac = *TheStand().ac;
  const TrimFile f = ReadTrimJson(ac, p.string());
  const int i = ac.StateIndex("m_up.omega");
  EXPECT_EQ(f.defaulted_states, std::vector<std::string>{"m_up.omega"});
  EXPECT_EQ(f.op.x[i], ac.state(i).initial);  // 157 rad/s, the motor's omega_nominal
  EXPECT_EQ(f.op.x[i], 157.0);
  EXPECT_EQ(f.op.xdot[i], 0.25);  // the file's free derivative
  ASSERT_EQ(f.free_derivatives.size(), 1u);
  EXPECT_EQ(f.free_derivatives[0].first, "m_up.omega");
  // Every other state as the trim had it.
  for (int k = 0; k < ac.num_states(); ++k) {
    if (k == i) continue;
    EXPECT_EQ(f.op.x[k], t.op.x[k]) << ac.state(k).name;
  }
}

TEST(TrimJsonMissingStates, OrWhenTheCallerAllowsIt) {
  const fs::path p = WriteStandTrim("allowed");
  json j = Load(p);
  j["states"].erase("m_lo.omega");
  j["state_derivatives"].erase("m_lo.omega");
  Save(j, p);
  const std::string e = ReadError(p);
  EXPECT_NE(e.find(": /states/m_lo.omega: missing; only a state the trim left drifting"),
            std::string::npos)
      << e;
  TrimReadOptions opt;
  opt.allow_missing = {"m_lo.omega"};
  const TrimFile f = ReadTrimJson(*TheStand().ac, p.string(), opt);
  EXPECT_EQ(f.defaulted_states, std::vector<std::string>{"m_lo.omega"});
  EXPECT_EQ(f.op.x[TheStand().ac->StateIndex("m_lo.omega")], 157.0);  // omega_nominal
}

TEST(TrimJsonMissingStates, BodyAndRotorStatesAreAlwaysRequired) {
  for (const char* s : {"body.u", "upper.thrust", "lower.lambda_i"}) {
    const fs::path p = WriteStandTrim(std::string("required_") + s);
    json j = Load(p);
    j["states"].erase(s);
    j["state_derivatives"].erase(s);
    j["free_derivatives"][s] = 0.0;  // even when listed as drifting
    Save(j, p);
    TrimReadOptions opt;
    opt.allow_missing = {s};  // and allowed by the caller
    const std::string e = ReadError(p, opt);
    EXPECT_NE(e.find(std::string(": /states/") + s + ": missing; a state of the rigid body or of a rotor is always required"),
              std::string::npos)
        << e;
  }
}

TEST(TrimJsonMissingStates, ADerivativeWithoutItsStateIsAnError) {
  const std::string e = ErrorAfter("orphan", [](json& j) { j["states"].erase("m_lo.omega"); });
  EXPECT_NE(e.find(": /state_derivatives/m_lo.omega: a derivative for a state that /states does not have"),
            std::string::npos)
      << e;
}

// ----- periodic aircraft: the harmonics ------------------------------------------

TEST(TrimJsonPeriodic, HarmonicsRoundTripAndMissingOnesAreAnError) {
  // The coaxial stand of tests/description/data (a disk rotor above an
  // individual-blade rotor). The point is made up, not trimmed: the file's
  // reading does not depend on it being a solution. Distinct values per
  // coefficient catch a permutation.
  auto ac = LoadAircraft(std::string(COLIBRI_SOURCE_DIR) + "/tests/description/data/coaxial.urdf");
  ASSERT_TRUE(ac->periodic());
  TrimResult t;
  t.op = ac->DefaultOperatingPoint();
  t.op.periodic_harmonics = 2;
  const std::vector<std::string> names = PeriodicCoefficientNames(*ac, 2);
  t.op.periodic = Eigen::VectorXd::LinSpaced(static_cast<long>(names.size()), 0.001, 0.5);
  for (int c : ac->clocks()) t.op.xdot[c] = 157.07963267948966;  // 1500 rpm
  const fs::path p = Scratch("periodic") / "trim.json";
  WriteTrimJson(*ac, t, p.string());
  ExpectSamePoint(ReadTrimJson(*ac, p.string()).op, t.op);

  json j = Load(p);
  j["periodic"]["coefficients"].erase(names[3]);
  Save(j, p);
  std::string e;
  try {
    ReadTrimJson(*ac, p.string());
  } catch (const ConfigError& x) {
    e = x.what();
  }
  EXPECT_NE(e.find(p.string() + ": /periodic/coefficients/" + names[3] + ": missing"),
            std::string::npos)
      << e;
  // The same harmonics in a trim.json read for the (non-periodic) disk stand.
  const fs::path q = WriteStandTrim("periodic_other");
  json k = Load(q);
  k["periodic"]["coefficients"][names[0]] = 0.1;
  Save(k, q);
  EXPECT_NE(ReadError(q).find(": /periodic/coefficients: has blade harmonics, but this aircraft has "
                              "no individual-blade rotors"),
            std::string::npos)
      << ReadError(q);
}

// ----- totals ------------------------------------------------------------------------

const json* Find(const json& array, const std::string& name) {
  for (const json& e : array)
    if (e.at("name") == name) return &e;
  return nullptr;
}

TEST(TrimJsonTotals, FromTheFilesOwnPerRotorNumbers) {
  const json j = Load(WriteStandTrim("totals"));
  const json& rotors = j.at("rotors");
  ASSERT_EQ(rotors.size(), 2u);
  const json* up = Find(rotors, "upper");
  const json* lo = Find(rotors, "lower");
  ASSERT_TRUE(up && lo);
  const double pu = up->at("power"), pl = lo->at("power");
  const double tu = up->at("mean_thrust"), tl = lo->at("mean_thrust");
  // Disk rotors have no harmonics: the mean thrust is the thrust state.
  EXPECT_EQ(tu, up->at("thrust").get<double>());
  // Shaft power: P_upper + P_lower, the same two doubles added in the same
  // order as the writer, so exactly equal.
  EXPECT_EQ(j.at("totals").at("shaft_power").get<double>(), pu + pl);
  // Electrical power: m_up's electrical_power output alone; m_lo has none.
  const json* mu = Find(j.at("motors"), "m_up");
  ASSERT_TRUE(mu);
  EXPECT_EQ(j.at("totals").at("electrical_power").get<double>(), mu->at("electrical_power").get<double>());
  EXPECT_EQ(j.at("totals").at("electrical_power_of"), json({"m_up"}));
  EXPECT_EQ(j.at("totals").at("motors_without_electrical_power"), json({"m_lo"}));
  // Energy balance of m_up in steady state (no friction in the test motor):
  // V i = Q_A Ω + i² R_a, so P_e − P_upper = i² R_a. The trim holds the motor
  // row to 1e-8 of its scale 10 N m, i.e. the torque to 1e-7 N m and the power
  // to 1e-7 × 157 ≈ 2e-5 W; 1e-4 W leaves room for the power output's rounding.
  const double i = mu->at("current");
  EXPECT_NEAR(mu->at("electrical_power").get<double>() - pu, i * i * testing::kStandRa, 1e-4);
  EXPECT_GT(i, 0.0);

  // Figure of merit from the file's own numbers, FM = T^1.5 / (sqrt(2 ρ A) P):
  // a different evaluation order than the writer's, so to a few ulp (1e-14).
  for (const json* r : {up, lo}) {
    const double t = r->at("mean_thrust"), p = r->at("power"), rho = r->at("density"),
                 a = r->at("disk_area");
    ASSERT_GT(t, 0.0);
    ASSERT_GT(p, 0.0);
    EXPECT_NEAR(r->at("figure_of_merit").get<double>(), std::pow(t, 1.5) / (std::sqrt(2.0 * rho * a) * p),
                1e-14);
    // Disk area π R², R = 0.5 m: π/4 = 0.78539816339744831 m².
    EXPECT_NEAR(a, 0.78539816339744831, 1e-16);
    // Density at the stand's altitude, 1000 m ISA, by hand: T = 288.15 − 6.5
    // = 281.65 K, p = 101325 (281.65/288.15)^5.25588 = 89874.56 Pa (exponent
    // g0/(R L) = 9.80665/(287.05287 × 0.0065)), ρ = p/(R T) = 1.111643 kg/m³;
    // the hand value is rounded to 7 digits, hence 1e-6.
    EXPECT_NEAR(rho, 1.111643, 1e-6);
    // The same FM from the rotor's own coefficients (computed by the rotor
    // model with its own ρ, A, Ω R): C_T^1.5 / (sqrt(2) C_P), algebraically
    // identical, so to rounding (1e-12 relative).
    const double ct = r->at("ct"), cp = r->at("cp");
    EXPECT_NEAR(r->at("figure_of_merit").get<double>(), std::pow(ct, 1.5) / (std::sqrt(2.0) * cp),
                1e-12 * r->at("figure_of_merit").get<double>());
    // A real rotor's FM is below the ideal 1 and, for this untwisted 10 deg
    // rotor, well above 0.3 (Leishman, Principles of Helicopter Aerodynamics,
    // 2nd ed., §2.9: 0.5–0.8 for practical rotors).
    EXPECT_GT(r->at("figure_of_merit").get<double>(), 0.3);
    EXPECT_LT(r->at("figure_of_merit").get<double>(), 1.0);
  }
  // The pair: its total thrust on one disk's area (Leishman & Ananthan 2008).
  ASSERT_EQ(j.at("coaxial_pairs").size(), 1u);
  const json& pair = j.at("coaxial_pairs")[0];
  EXPECT_EQ(pair.at("upper"), "upper");
  EXPECT_EQ(pair.at("lower"), "lower");
  EXPECT_EQ(pair.at("thrust").get<double>(), tu + tl);  // same order as the writer: exact
  EXPECT_EQ(pair.at("power").get<double>(), pu + pl);
  const double rho = up->at("density"), a = up->at("disk_area");
  EXPECT_NEAR(pair.at("figure_of_merit").get<double>(),
              std::pow(tu + tl, 1.5) / (std::sqrt(2.0 * rho * a) * (pu + pl)), 1e-14);
}

TEST(TrimJsonTotals, NoElectricalPowerWithoutMotorsThatHaveOne) {
  // The example quadrotor's rotors follow mixer effectors: no propulsion
  // models, hence no electrical total (null, not 0) and no coaxial pair.
  auto ac = LoadAircraft(std::string(COLIBRI_SOURCE_DIR) + "/examples/quadrotor/quadrotor.urdf");
  TrimResult t;
  t.op = ac->DefaultOperatingPoint();
  const fs::path p = Scratch("quad") / "trim.json";
  WriteTrimJson(*ac, t, p.string());
  const json j = Load(p);
  EXPECT_TRUE(j.at("totals").at("electrical_power").is_null());
  EXPECT_EQ(j.at("totals").at("electrical_power_of"), json::array());
  EXPECT_EQ(j.at("totals").at("motors_without_electrical_power"), json::array());
  EXPECT_EQ(j.at("coaxial_pairs"), json::array());
  EXPECT_EQ(j.at("rotors").size(), 4u);  // rotor1 … rotor4 of quadrotor.urdf
}

TEST(FigureOfMerit, ClosedFormAndWhereItHasNoMeaning) {
  // T = 4 N, ρ A = 2 kg/m, P = 8 W: T^1.5 = 8, sqrt(2 ρ A) = 2, FM = 8 / (2 × 8)
  // = 0.5, every step exact in binary.
  EXPECT_EQ(FigureOfMerit(4.0, 8.0, 1.0, 2.0), 0.5);
  EXPECT_EQ(FigureOfMerit(4.0, 8.0, 0.5, 4.0), 0.5);
  // Momentum theory: the ideal power of T = 100 N at ρ = 1.225, A = 1 m² is
  // T^1.5 / sqrt(2 ρ A) = 1000 / 1.5652475842498528 W; at that power FM = 1.
  EXPECT_NEAR(FigureOfMerit(100.0, 1000.0 / std::sqrt(2.45), 1.225, 1.0), 1.0, 1e-15);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double t : {0.0, -1.0, nan}) EXPECT_TRUE(std::isnan(FigureOfMerit(t, 8.0, 1.0, 2.0))) << t;
  for (double p : {0.0, -3.0, nan}) EXPECT_TRUE(std::isnan(FigureOfMerit(4.0, p, 1.0, 2.0))) << p;
  EXPECT_TRUE(std::isnan(FigureOfMerit(4.0, 8.0, 0.0, 2.0)));
  EXPECT_TRUE(std::isnan(FigureOfMerit(4.0, 8.0, 1.0, std::numeric_limits<double>::infinity())));
}

TEST(TrimJsonTotals, FigureOfMeritIsNullWhereItHasNoMeaning) {
  // A point where the upper rotor's thrust state is negative (not a trim):
  // its FM is written as null, the lower rotor's as a number.
  TrimResult t = TheStand().trim;
  t.op.x[TheStand().ac->StateIndex("upper.thrust")] = -1.0;
  const fs::path p = Scratch("fm_null") / "trim.json";
  WriteTrimJson(*TheStand().ac, t, p.string());
  const json j = Load(p);
  EXPECT_TRUE(Find(j.at("rotors"), "upper")->at("figure_of_merit").is_null());
  EXPECT_TRUE(Find(j.at("rotors"), "lower")->at("figure_of_merit").is_number());
}

TEST(TrimJson, NonFiniteNumbersAreWrittenAsNull) {
  TrimResult t = TheStand().trim;
  t.residual_norm = std::numeric_limits<double>::quiet_NaN();
  t.seconds = std::numeric_limits<double>::infinity();
  const fs::path p = Scratch("null") / "trim.json";
  WriteTrimJson(*TheStand().ac, t, p.string());
  const json j = Load(p);  // a strict parser accepts it
  EXPECT_TRUE(j.at("residual_norm").is_null());
  EXPECT_TRUE(j.at("seconds").is_null());
}

TEST(TrimJson, FreeDerivativesAreAnObjectNameToValue) {
  TrimResult t = TheStand().trim;
  t.free_derivatives = {{"m_lo.omega", -0.5}, {"m_up.omega", 1e-3}};
  const fs::path p = Scratch("free") / "trim.json";
  WriteTrimJson(*TheStand().ac, t, p.string());
  const json j = Load(p);
  EXPECT_EQ(j.at("free_derivatives"), json({{"m_lo.omega", -0.5}, {"m_up.omega", 1e-3}}));
  const TrimFile f = ReadTrimJson(*TheStand().ac, p.string());
  ASSERT_EQ(f.free_derivatives.size(), 2u);
  EXPECT_EQ(f.free_derivatives[0], (std::pair<std::string, double>("m_up.omega", 1e-3)));  // state order
  EXPECT_EQ(f.free_derivatives[1], (std::pair<std::string, double>("m_lo.omega", -0.5)));
}

TEST(TrimJson, UnwritablePathIsAnError) {
  try {
    WriteTrimJson(*TheStand().ac, TheStand().trim, "/nonexistent/dir/trim.json");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write '/nonexistent/dir/trim.json'");
  }
}

// ----- linear_model.json --------------------------------------------------------

LinearModel Model() {
  LinearModel lm;
  lm.states = {"body.u", "rotor1.omega"};
  lm.inputs = {"col"};
  lm.outputs = {"body.climb_rate", "x", "rotor1.thrust"};
  lm.A.resize(2, 2);
  lm.A << -0.5, 1.25, 3.0e-7, -17.3;
  lm.B.resize(2, 1);
  lm.B << 0.1, 42.0;
  lm.C = Eigen::MatrixXd::Constant(3, 2, 0.3);
  lm.C(2, 1) = -1.0 / 3.0;
  lm.D = Eigen::MatrixXd::Zero(3, 1);
  lm.D(1, 0) = std::numeric_limits<double>::quiet_NaN();
  Mode m;
  m.eigenvalue = {-0.5, 2.0};
  m.frequency = std::abs(m.eigenvalue);
  m.damping = 0.5 / m.frequency;
  m.dominant_states = {"body.u"};
  lm.modes = {m};
  return lm;
}

TEST(LinearModelJson, RoundTrip) {
  const LinearModel lm = Model();
  const fs::path p = Scratch("linear") / "linear_model.json";
  // The trim section needs an aircraft: the stand at its trim.
  LinearModel with_op = lm;
  with_op.op = TheStand().trim.op;
  WriteLinearModelJson(*TheStand().ac, with_op, p.string());
  const json j = Load(p);
  EXPECT_EQ(j.at("schema"), "colibri.linear_model");
  EXPECT_EQ(j.at("schema_version"), 1);
  EXPECT_EQ(j.at("colibri_version"), std::string(kVersion));
  EXPECT_TRUE(j.at("D")[1][0].is_null());  // NaN
  EXPECT_EQ(j.at("trim").at("inputs").at("m_up.voltage").get<double>(), 9.5);
  Save(j, p, 7);  // reformatted, keys sorted
  const LinearModel back = ReadLinearModelJson(p.string());
  EXPECT_EQ(back.states, lm.states);
  EXPECT_EQ(back.inputs, lm.inputs);
  EXPECT_EQ(back.outputs, lm.outputs);
  for (const auto& [got, want] : {std::pair{&back.A, &lm.A}, {&back.B, &lm.B}, {&back.C, &lm.C}}) {
    ASSERT_EQ(got->rows(), want->rows());
    ASSERT_EQ(got->cols(), want->cols());
    for (long r = 0; r < got->rows(); ++r)
      for (long c = 0; c < got->cols(); ++c) EXPECT_EQ((*got)(r, c), (*want)(r, c));  // round-trip digits
  }
  EXPECT_TRUE(std::isnan(back.D(1, 0)));
  EXPECT_EQ(back.D(0, 0), 0.0);
  ASSERT_EQ(back.modes.size(), 1u);
  EXPECT_EQ(back.modes[0].eigenvalue, lm.modes[0].eigenvalue);
  EXPECT_EQ(back.modes[0].damping, lm.modes[0].damping);
  EXPECT_EQ(back.modes[0].dominant_states, lm.modes[0].dominant_states);
}

TEST(LinearModelJson, ErrorsNameTheFileAndKey) {
  const fs::path p = Scratch("linear_bad") / "linear_model.json";
  LinearModel lm = Model();
  lm.op = TheStand().trim.op;
  WriteLinearModelJson(*TheStand().ac, lm, p.string());
  json j = Load(p);
  j["A"][1] = json::array({1.0});
  Save(j, p);
  try {
    ReadLinearModelJson(p.string());
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              p.string() + ": /A/1: expected 2 columns (states x states), got 1");
  }
  j = Load(p);
  j["schema"] = "colibri.trim";
  Save(j, p);
  try {
    ReadLinearModelJson(p.string());
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              p.string() + ": /schema: expected \"colibri.linear_model\", got \"colibri.trim\"");
  }
}

// ----- CSV ----------------------------------------------------------------------

TEST(LinearModelFiles, CsvHasNamedRowsAndColumns) {
  const std::string prefix = (Scratch("csv") / "linear_model").string();
  WriteLinearModelCsv(Model(), prefix);
  std::ifstream in(prefix + "_A.csv");
  std::string head, row1, row2;
  std::getline(in, head);
  std::getline(in, row1);
  std::getline(in, row2);
  EXPECT_EQ(head, "A,body.u,rotor1.omega");
  // 17 significant digits round-trip: the parsed values equal the written ones.
  std::stringstream r2(row2);
  std::string name, a, b;
  std::getline(r2, name, ',');
  std::getline(r2, a, ',');
  std::getline(r2, b, ',');
  EXPECT_EQ(name, "rotor1.omega");
  EXPECT_EQ(std::stod(a), 3.0e-7);
  EXPECT_EQ(std::stod(b), -17.3);
  std::ifstream d(prefix + "_D.csv");
  std::getline(d, head);
  EXPECT_EQ(head, "D,col");
  std::string d0, d1;
  std::getline(d, d0);
  std::getline(d, d1);
  EXPECT_EQ(d1, "x,nan");  // a NaN as the C library (and numpy.loadtxt) spell it
}

}  // namespace
}  // namespace colibri
