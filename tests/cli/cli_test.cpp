// The colibri command-line tool: each command, its result files and their
// fixed keys, --help and --version, errors (stderr, exit status 2 for a bad
// command line, 1 otherwise, no crash), units on every value, the environment
// and wind from the command line, nearest-name suggestions, `info` on a
// problem that is not square, the SAS label of `linearize` and --progress.
// The trim it reports for the example quadrotor is bit-identical to the C++
// API's trim of the same description, and agrees with the aircraft built by
// hand in C++ (examples/host_app/quadrotor.hpp) to the trim tolerance.
// Result files are read with nlohmann-json, as any reader would.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <fcntl.h>
#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "colibri/colibri.hpp"
#include "quadrotor.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kSource = COLIBRI_SOURCE_DIR;
const std::string kQuad = kSource + "/examples/quadrotor/quadrotor.urdf";
const std::string kMotorStand = kSource + "/examples/trv80_rotor_stand/trv80_rotor_stand.urdf";
const std::string kPrescribedStand =
    kSource + "/examples/trv80_rotor_stand/trv80_rotor_stand_prescribed.urdf";
const std::string kIdealStand = kSource + "/tests/cli/data/ideal_rotor_stand.urdf";

struct CliRun {
  int status;
  std::string out;  // stdout, and stderr too unless it was asked for apart
  std::string err;  // stderr when asked for apart
};

std::string Slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path Scratch(const std::string& name) {
  // The process id keeps concurrent runs (ctest -j, a second build's suite)
  // out of each other's folders.
  const fs::path d = fs::temp_directory_path() /
                     ("colibri_cli_test_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(d);
  return d;
}

// Runs the built tool; stderr goes with stdout, or to `err` when
// `separate_stderr` (then stderr is a file: not a terminal).
CliRun Cli(const std::string& args, bool separate_stderr = false) {
  const fs::path err_file =
      fs::temp_directory_path() / ("colibri_cli_test_stderr_" + std::to_string(getpid()) + ".txt");
  const std::string cmd = std::string(COLIBRI_CLI_PATH) + " " + args +
                          (separate_stderr ? " 2>" + err_file.string() : std::string(" 2>&1"));
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (p && fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int rc = p ? pclose(p) : -1;
  CliRun r{WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, out, ""};
  if (separate_stderr) r.err = Slurp(err_file);
  return r;
}

json ReadJson(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The rotor entry of trim.json named `name`.
const json& Rotor(const json& trim, const std::string& name) {
  for (const json& r : trim.at("rotors"))
    if (r.at("name") == name) return r;
  throw std::runtime_error("no rotor " + name);
}

TEST(Cli, TrimWritesTheFixedKeys) {
  const fs::path out = Scratch("trim");
  const CliRun r = Cli("trim " + kQuad + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(Has(r.out, "trim converged"));
  const json j = ReadJson(out / "trim.json");
  for (const char* key : {"converged", "residual_norm", "iterations", "unknowns", "states",
                          "inputs", "effectors", "rotors", "mass", "weight"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j.at("converged"), true);
  for (const char* key : {"omega", "rpm", "thrust", "torque", "power", "ct", "cp", "ct_over_sigma"})
    EXPECT_TRUE(Rotor(j, "rotor1").contains(key)) << key;
  // Mass of the example (examples/quadrotor/quadrotor.urdf, base_link inertial).
  EXPECT_EQ(j.at("mass").get<double>(), 1.5);
  // Four rotors carry the weight in hover: Σ thrust = m g (to the trim
  // tolerance 1e-8 on the body rows, in units of g).
  double thrust = 0.0;
  for (const json& rotor : j.at("rotors")) thrust += rotor.at("thrust").get<double>();
  const double weight = j.at("weight").get<double>();
  EXPECT_NEAR(thrust, weight, 1e-7 * weight);
}

TEST(Cli, TrimIsBitIdenticalToTheApiAndAgreesWithTheHandBuiltAircraft) {
  const fs::path out = Scratch("bits");
  ASSERT_EQ(Cli("trim " + kQuad + " --out " + out.string()).status, 0);
  const json states = ReadJson(out / "trim.json").at("states");
  auto ac = colibri::LoadAircraft(kQuad);
  const colibri::TrimResult api = colibri::Trim(*ac, colibri::TrimSpec{});
  auto hand = quadrotor::Build();
  const colibri::TrimResult ref = colibri::Trim(*hand, colibri::TrimSpec{});
  ASSERT_EQ(ac->num_states(), hand->num_states());
  for (int i = 0; i < ac->num_states(); ++i) {
    const std::string& n = ac->state(i).name;
    // 17 significant digits round-trip a double exactly: equal, not near.
    EXPECT_EQ(states.at(n).get<double>(), api.op.x[i]) << n;
    // The same aircraft built by hand: to the trim tolerance, relative to the
    // state's scale (both solves stop below 1e-8 in scaled residual).
    const int k = hand->StateIndex(n);
    EXPECT_NEAR(api.op.x[i], ref.op.x[k], 1e-7 * std::max(1.0, std::abs(ref.op.x[k]))) << n;
  }
}

TEST(Cli, ForwardFlightWithUnitsAndTargets) {
  const fs::path out = Scratch("fwd");
  // 20 kt = 10.2889 m/s. An extra equation (rotor1 at 6000 rpm) needs an extra
  // unknown: rotor1's fixed-pitch parameter theta0.
  const CliRun r = Cli("trim " + kQuad + " --speed 20kt --target rotor1.rpm=6000 --free rotor1.theta0 --out " +
                    out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const json j = ReadJson(out / "trim.json");
  // Level flight, no wind: the body velocity's magnitude is the airspeed
  // 20 kt = 10.28889 m/s (position rows hold to 1e-8 relative).
  const json& st = j.at("states");
  const double u = st.at("body.u"), v = st.at("body.v"), w = st.at("body.w");
  EXPECT_NEAR(std::sqrt(u * u + v * v + w * w), 20.0 * 1852.0 / 3600.0, 1e-7);
  // target scale 6 → 1e-8 · 6e3 ≈ 6e-5 rpm
  EXPECT_NEAR(Rotor(j, "rotor1").at("rpm").get<double>(), 6000.0, 1e-4);
}

TEST(Cli, SimulateWritesTimeHistoryWithUnits) {
  const fs::path out = Scratch("sim");
  const CliRun r = Cli("simulate " + kQuad +
                    " --input lon:doublet:0.05:0.5:0.25 --duration 1.5 --rate 20 --output body.airspeed --out " +
                    out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  std::ifstream in(out / "time_history.csv");
  std::string header, units, line;
  std::getline(in, header);
  std::getline(in, units);
  EXPECT_EQ(header.rfind("time,body.u,", 0), 0u) << header;
  EXPECT_TRUE(Has(header, ",lon,"));
  EXPECT_TRUE(Has(header, "body.airspeed"));
  EXPECT_EQ(units.rfind("s,m/s,", 0), 0u) << units;
  int rows = 0;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 31);  // 1.5 s at 20 Hz: samples 0, 0.05, …, 1.5
  EXPECT_TRUE(fs::exists(out / "trim.json"));
}

TEST(Cli, SimulateFromAnEarlierTrim) {
  const fs::path out = Scratch("initial");
  ASSERT_EQ(Cli("trim " + kQuad + " --out " + out.string()).status, 0);
  const CliRun r = Cli("simulate " + kQuad + " --initial " + (out / "trim.json").string() +
                       " --duration 1 --rate 10 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(Has(r.out, "starting from"));
  // No input: the aircraft stays at the trim it started from. body.w is the
  // third column; with no disturbance it stays at its trim value (zero, to the
  // trim tolerance ~1e-8 m/s and IDA's absolute tolerance 1e-6).
  std::ifstream in(out / "time_history.csv");
  std::string line, last;
  while (std::getline(in, line)) last = line;
  std::stringstream row(last);
  std::string cell;
  for (int k = 0; k < 4; ++k) std::getline(row, cell, ',');
  EXPECT_NEAR(std::stod(cell), 0.0, 1e-6);
  EXPECT_EQ(Cli("simulate " + kQuad + " --initial /nonexistent.json").status, 1);
  // A trim option would be ignored with --initial: refused instead.
  const CliRun ignored = Cli("simulate " + kQuad + " --initial " + (out / "trim.json").string() +
                             " --speed 5 --out " + out.string());
  EXPECT_EQ(ignored.status, 2);
  EXPECT_TRUE(Has(ignored.out, "has no effect with --initial")) << ignored.out;
}

TEST(Cli, LinearizeWritesTheModel) {
  const fs::path out = Scratch("lin");
  const CliRun r = Cli("linearize " + kQuad + " --bare --output body.climb_rate --output rotor1.thrust --out " +
                    out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const json j = ReadJson(out / "linear_model.json");
  for (const char* key : {"states", "inputs", "outputs", "A", "B", "C", "D", "eigenvalues", "trim"})
    EXPECT_TRUE(j.contains(key)) << key;
  ASSERT_FALSE(j.at("eigenvalues").empty());
  for (const char* key : {"re", "im", "frequency", "damping", "dominant_states"})
    EXPECT_TRUE(j.at("eigenvalues").at(0).contains(key)) << key;
  EXPECT_EQ(j.at("outputs"), json({"body.climb_rate", "rotor1.thrust"}));
  // The same matrices as CSV (named rows and columns) and as a MATLAB file.
  for (const char* f : {"linear_model_A.csv", "linear_model_B.csv", "linear_model_C.csv",
                        "linear_model_D.csv", "linear_model.mat"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_EQ(Slurp(out / "linear_model_C.csv").substr(0, 2), "C,");
  // The effector form has the four rotor speeds as inputs.
  ASSERT_EQ(Cli("linearize " + kQuad + " --inputs effectors --out " + out.string()).status, 0);
  EXPECT_EQ(ReadJson(out / "linear_model.json").at("inputs").at(0), "rotor1.omega");
}

TEST(Cli, IndividualBladeRotorsTrimSimulateAndLinearize) {
  // The report's two-rotor stand (tests/solvers/data/two_rotor_stand.urdf):
  // individual-blade rotors with azimuth clocks, one at a constant speed and
  // one motor-driven. The periodic trim solves the voltage for 2500 rpm; its
  // trim.json carries the blade harmonics, which simulate --initial reads.
  const std::string stand = kSource + "/tests/solvers/data/two_rotor_stand.urdf";
  const fs::path out = Scratch("blades");
  const CliRun t = Cli("trim " + stand + " --target rotor2.rpm=2500 --harmonics 3 --azimuth-points 16 --out " +
                       out.string());
  ASSERT_EQ(t.status, 0) << t.out;
  EXPECT_TRUE(Has(t.out, "revolution")) << t.out;
  const json j = ReadJson(out / "trim.json");
  const json& periodic = j.at("periodic");
  EXPECT_EQ(periodic.at("harmonics"), 3);
  EXPECT_TRUE(periodic.at("coefficients").contains("rotor2.beta_1.c3"));
  EXPECT_TRUE(periodic.contains("rotor1.psi rate"));
  EXPECT_NO_THROW(Rotor(j, "rotor2"));
  const CliRun s = Cli("simulate " + stand + " --initial " + (out / "trim.json").string() +
                       " --duration 0.05 --rate 1000 --out " + out.string());
  ASSERT_EQ(s.status, 0) << s.out;
  EXPECT_TRUE(fs::exists(out / "time_history.csv"));
  const CliRun l = Cli("linearize " + stand + " --target rotor2.rpm=2500 --quasi-static-rotors --drop-neutral --out " +
                       out.string());
  ASSERT_EQ(l.status, 0) << l.out;
  // Quasi-static rotors with the clocks dropped leave the motor speed, the
  // only differential state with dynamics of its own (report eq. (6)).
  EXPECT_EQ(ReadJson(out / "linear_model.json").at("states"), json({"motor2.omega"}));
  // Bad periodic options are command-line errors with the accepted forms.
  const CliRun bad = Cli("trim " + stand + " --averaging sometimes --out " + out.string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_TRUE(Has(bad.out, "--averaging: sometimes not in {own,window}")) << bad.out;
  const CliRun few = Cli("trim " + stand + " --harmonics 8 --azimuth-points 10 --out " + out.string());
  EXPECT_EQ(few.status, 1);
  EXPECT_TRUE(Has(few.out, "must exceed 2 x harmonics")) << few.out;
}

TEST(Cli, InfoAndHelp) {
  const CliRun info = Cli("info " + kQuad);
  ASSERT_EQ(info.status, 0) << info.out;
  for (const char* s : {"rotor1 [DiskRotor]", "mixer [Mixer]", "sas [Sas]", "body.u",
                        "effectors: rotor1.omega", "unknowns", "equations", "environment:"})
    EXPECT_TRUE(Has(info.out, s)) << s;
  // Inputs, parameters and outputs carry their units like the states: the
  // stand's motor reads a voltage (malpica_dc_motor declares it, plugin ABI 3)
  // and its K_e is 0.05 V s/rad (examples/trv80_rotor_stand/trv80_rotor_stand.urdf).
  const CliRun stand = Cli("info " + kMotorStand);
  ASSERT_EQ(stand.status, 0) << stand.out;
  for (const char* s : {"inputs (1): motor1.voltage [V]", "motor1.Ke=0.05 [V*s/rad]",
                        "motor1.current [A]"})
    EXPECT_TRUE(Has(stand.out, s)) << s << "\n" << stand.out;
  for (const char* c : {"trim", "simulate", "linearize", "info", "plugins"}) {
    const CliRun h = Cli(std::string(c) + " --help");
    EXPECT_EQ(h.status, 0) << c;
    EXPECT_TRUE(Has(h.out, std::string("usage: colibri ") + c)) << h.out;
  }
  const CliRun topic = Cli("help linearize");
  EXPECT_EQ(topic.status, 0);
  EXPECT_TRUE(Has(topic.out, "usage: colibri linearize [OPTIONS] AIRCRAFT")) << topic.out;
  for (const char* top : {"--help", "help"}) {
    const CliRun h = Cli(top);
    EXPECT_EQ(h.status, 0) << top;
    for (const char* c : {"trim", "simulate", "linearize", "info", "plugins"})
      EXPECT_TRUE(Has(h.out, std::string("\n  ") + c + " ")) << top << ": " << c << "\n" << h.out;
  }
}

// Each command's --help lists the options it takes (and not another's).
TEST(Cli, HelpOfEachCommandListsItsOptions) {
  const std::vector<std::string> condition = {"--hover", "--speed", "--climb-rate", "--sideslip",
                                              "--turn-rate", "--heading", "--altitude"};
  const std::vector<std::string> problem = {"--target", "--free ", "--fix", "--set",
                                            "--free-climb-rate", "--free-derivative", "--wind",
                                            "--harmonics", "--azimuth-points", "--averaging"};
  struct Case {
    std::string command;
    std::vector<std::string> own, absent;
  };
  const std::vector<Case> cases = {
      {"trim", {"--tolerance", "--out", "--progress"}, {"--duration", "--bare"}},
      {"simulate",
       {"--input ", "--input-file", "--duration", "--rate", "--output", "--initial",
        "--azimuth-step", "--tolerance", "--out", "--progress"},
       {"--bare", "--coordinates"}},
      {"linearize",
       {"--inputs", "--output", "--bare", "--drop ", "--drop-neutral", "--quasi-static ",
        "--quasi-static-rotors", "--coordinates", "--tolerance", "--out", "--progress"},
       {"--duration", "--initial"}},
      {"info", {}, {"--out", "--progress", "--tolerance", "--duration"}},
  };
  for (const Case& c : cases) {
    const CliRun h = Cli(c.command + " --help");
    ASSERT_EQ(h.status, 0) << c.command;
    std::vector<std::string> listed = c.own;
    listed.insert(listed.end(), condition.begin(), condition.end());
    listed.insert(listed.end(), problem.begin(), problem.end());
    for (const auto& o : listed) EXPECT_TRUE(Has(h.out, "  " + o)) << c.command << " " << o;
    for (const auto& o : c.absent) EXPECT_FALSE(Has(h.out, "  " + o)) << c.command << " " << o;
    // Units are part of each quantity's help.
    EXPECT_TRUE(Has(h.out, "--speed V[UNIT]")) << h.out;
    EXPECT_TRUE(Has(h.out, "units: m/s, km/h, ft/s, kt")) << h.out;
  }
  const CliRun p = Cli("plugins --help");
  EXPECT_EQ(p.status, 0);
  EXPECT_TRUE(Has(p.out, "usage: colibri plugins [OPTIONS] [AIRCRAFT]")) << p.out;
  EXPECT_FALSE(Has(p.out, "--speed"));
}

// --version prints the version of the headers the tool was built with
// (include/colibri/version.hpp, generated from the project's version).
TEST(Cli, VersionPrintsTheVersion) {
  const CliRun v = Cli("--version");
  EXPECT_EQ(v.status, 0);
  EXPECT_EQ(v.out, std::string("colibri ") + colibri::kVersion + "\n");
}

TEST(Cli, ErrorsGoToStderrWithNonZeroStatus) {
  CliRun r = Cli("");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(Has(r.out, "no command given"));
  r = Cli("fly " + kQuad);
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(Has(r.out, "unknown command 'fly'"));
  r = Cli("trim " + kQuad + " --bogus");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(Has(r.out, "unknown option '--bogus'"));
  r = Cli("trim " + kQuad + " --speed 20furlongs");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(Has(r.out, "accepted: m/s"));
  r = Cli("trim /nonexistent/plane.urdf");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(Has(r.out, "/nonexistent/plane.urdf: cannot open"));
  r = Cli("simulate " + kQuad + " --input lon:wiggle:1");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(Has(r.out, "unknown kind 'wiggle'"));
  // A trim that cannot converge: a 30 m/s vertical climb is far beyond what the
  // rotor-speed limits allow; the message names the residuals and the limits.
  const fs::path out = Scratch("fail");
  r = Cli("trim " + kQuad + " --climb-rate 30 --out " + out.string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_TRUE(Has(r.out, "did not converge")) << r.out;
  EXPECT_TRUE(Has(r.out, "F(body.w)")) << r.out;
  EXPECT_TRUE(Has(r.out, "rotor1.omega at")) << r.out;
  // The result file still records the failure for scripts.
  EXPECT_EQ(ReadJson(out / "trim.json").at("converged"), false);
}

// Bad options and values: exit status 2 and a message naming the option and
// what is wrong with it; the output goes to stderr only.
TEST(Cli, BadOptionsAndValuesExitTwoWithTheMessage) {
  const fs::path out = Scratch("bad");
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {"simulate " + kQuad + " --rate abc", "--rate: expected a number > 0, got 'abc'"},
      {"simulate " + kQuad + " --duration -3s", "option --duration: must be > 0 s, got '-3s'"},
      {"trim " + kQuad + " --harmonics -1", "--harmonics: expected a non-negative integer, got '-1'"},
      {"trim " + kQuad + " --tolerance 0", "--tolerance: expected a number > 0, got '0'"},
      {"trim " + kQuad + " --progress sometimes", "--progress: sometimes not in {always,auto,never}"},
      {"trim " + kQuad + " --set rotor1.theta0", "option --set: expected NAME=VALUE[UNIT], got 'rotor1.theta0'"},
      {"trim " + kQuad + " --target rotor1.rpm=fast", "option --target rotor1.rpm: 'fast' is not a number"},
      {"trim " + kQuad + " --hover --speed 3", "--hover excludes --speed"},
      {"trim " + kQuad + " " + kQuad, "unexpected argument '" + kQuad + "' (one aircraft file only)"},
      {"trim", "AIRCRAFT is required"},
      {"trim " + kQuad + " --duration 3", "unknown option '--duration' (see 'colibri trim --help')"},
      {"info " + kQuad + " --out " + out.string(), "unknown option '--out'"},
      {"linearize " + kQuad + " --inputs rotors", "--inputs: rotors not in {effectors,pilot}"},
  };
  for (const Case& c : cases) {
    const CliRun r = Cli(c.args + " --out " + out.string(), true);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
    EXPECT_TRUE(Has(r.err, c.message)) << c.args << "\n" << r.err;
    EXPECT_EQ(r.out, "") << c.args;
  }
}

// --set and --target take a unit of the named quantity's dimension, from the
// unit the state, input, parameter or output declares; no unit means that
// declared unit (SI for states, inputs and parameters).
TEST(Cli, UnitsOnSetAndTarget) {
  const fs::path out = Scratch("units");
  // The motor's speed state held at 1750 rpm: 1750 · 2π/60 = 183.259571459 rad/s
  // (motor1.omega is declared in rad/s). The trim solves the voltage for it; the
  // rotor turns at the motor speed (gear ratio 1), held exactly — a held state
  // is not an unknown — so to rounding.
  CliRun r = Cli("trim " + kMotorStand + " --set motor1.omega=1750rpm --fix motor1.omega --out " +
                 out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  json j = ReadJson(out / "trim.json");
  EXPECT_NEAR(j.at("states").at("motor1.omega").get<double>(), 183.25957145940458, 1e-12);
  EXPECT_NEAR(Rotor(j, "rotor1").at("rpm").get<double>(), 1750.0, 1e-9);
  // The input in millivolts: 14000 mV = 14 V (motor1.voltage is declared in V),
  // held by --fix; 14000 × 1e-3 is 14 in binary floating point, so exactly.
  r = Cli("trim " + kMotorStand + " --set motor1.voltage=14000mV --fix motor1.voltage" +
          " --target rotor1.rpm=2500 --free motor1.Ke --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  j = ReadJson(out / "trim.json");
  EXPECT_EQ(j.at("inputs").at("motor1.voltage").get<double>(), 14.0);
  // A target on an output declared in rpm, given in rad/s: 250 rad/s is
  // 250 · 60/(2π) = 2387.324 rpm, and the rotor's omega output is 250 rad/s to
  // the target's tolerance (scale 2.387 rpm × 1e-8 → 2.5e-9 rad/s; 1e-7 allowed).
  r = Cli("trim " + kMotorStand + " --target rotor1.rpm=250rad/s --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  j = ReadJson(out / "trim.json");
  EXPECT_NEAR(Rotor(j, "rotor1").at("omega").get<double>(), 250.0, 1e-7);
  EXPECT_NEAR(Rotor(j, "rotor1").at("rpm").get<double>(), 250.0 * 30.0 / M_PI, 1e-6);
  // A parameter in degrees: the constant-speed stand's collective 10 deg =
  // 0.174532925 rad (declared rad), and a parameter in rpm (its speed 1750 rpm).
  r = Cli("trim " + kPrescribedStand + " --set rotor1.theta0=10deg --set rotor1.omega=1750rpm --out " +
          out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  j = ReadJson(out / "trim.json");
  EXPECT_NEAR(Rotor(j, "rotor1").at("omega").get<double>(), 1750.0 * M_PI / 30.0, 1e-12);
  // Units of another dimension are refused, naming the option, the name and
  // the units accepted.
  r = Cli("trim " + kMotorStand + " --set motor1.voltage=14kg --out " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(Has(r.out, "option --set motor1.voltage=14kg: 'kg' is not a unit of motor1.voltage [V]; "
                         "accepted: V, mV")) << r.out;
  // A quantity whose unit has no dimension table (force, "N") takes its own unit only.
  r = Cli("trim " + kIdealStand + " --target rotor1.thrust=20N --free rotor1.theta0 --out " + out.string());
  EXPECT_EQ(r.status, 0) << r.out;
  r = Cli("trim " + kIdealStand + " --target rotor1.thrust=2kg --free rotor1.theta0 --out " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(Has(r.out, "'kg' is not a unit of rotor1.thrust [N]; accepted: N (or none)")) << r.out;
}

// The environment from the command line, against closed forms.
TEST(Cli, EnvironmentSettingsChangeTheTrim) {
  const fs::path out = Scratch("env");
  // The ideal stand (tests/cli/data/ideal_rotor_stand.urdf: no profile drag,
  // uniform inflow, hover) at a fixed thrust T = 20 N, its collective free:
  // P = T^1.5 / sqrt(2 ρ A) with A = π R², R = 0.33782 m (momentum theory).
  const double area = M_PI * 0.33782 * 0.33782, thrust = 20.0;
  auto power = [&](const std::string& set) {
    const CliRun r = Cli("trim " + kIdealStand + " --target rotor1.thrust=20 --free rotor1.theta0 " +
                         set + " --out " + out.string());
    EXPECT_EQ(r.status, 0) << r.out;
    return Rotor(ReadJson(out / "trim.json"), "rotor1").at("power").get<double>();
  };
  auto ideal = [&](double rho) { return std::pow(thrust, 1.5) / std::sqrt(2.0 * rho * area); };
  // Trim tolerance 1e-8 on the scaled rows: the power to ~1e-8 relative; 1e-6 allowed.
  const double p1 = power("--set env.density=1.225");
  const double p2 = power("--set env.density=0.6125kg/m^3");
  EXPECT_NEAR(p1, ideal(1.225), 1e-6 * p1);
  EXPECT_NEAR(p2, ideal(0.6125), 1e-6 * p2);
  EXPECT_NEAR(p2 / p1, std::sqrt(2.0), 1e-6);  // half the density: sqrt(2) the power
  // ISA + 20 K at sea level: ρ = p0 / (R (T0 + 20)) with p0 = 101325 Pa,
  // R = 287.05287 J/(kg K), T0 = 288.15 K (ICAO standard atmosphere; the ISA
  // offset keeps the standard pressure).
  const double rho_hot = 101325.0 / (287.05287 * (288.15 + 20.0));
  EXPECT_NEAR(power("--set env.delta_isa=20"), ideal(rho_hot), 1e-6 * ideal(rho_hot));
  EXPECT_NEAR(power("--set env.delta_isa=20degC"), ideal(rho_hot), 1e-6 * ideal(rho_hot));
  // The datum at 3280.84 ft = 1000.000 m (0.3048 m/ft): troposphere,
  // T = T0 − L h, ρ = p0 (T/T0)^(g/(R L)) / (R T), L = 0.0065 K/m, g = 9.80665.
  const double h = 3280.84 * 0.3048, t = 288.15 - 0.0065 * h;
  const double rho_h = 101325.0 * std::pow(t / 288.15, 9.80665 / (287.05287 * 0.0065)) / (287.05287 * t);
  EXPECT_NEAR(power("--set env.altitude=3280.84ft"), ideal(rho_h), 1e-6 * ideal(rho_h));
  // Gravity: the quadrotor's weight m g with g = 3.71 m/s² (Mars) and its four
  // rotors carrying it (Σ T = m g to the trim tolerance, as in hover on Earth).
  const CliRun mars = Cli("trim " + kQuad + " --set env.gravity=3.71 --out " + out.string());
  ASSERT_EQ(mars.status, 0) << mars.out;
  const json j = ReadJson(out / "trim.json");
  EXPECT_DOUBLE_EQ(j.at("weight").get<double>(), 1.5 * 3.71);
  double sum = 0.0;
  for (const json& rotor : j.at("rotors")) sum += rotor.at("thrust").get<double>();
  EXPECT_NEAR(sum, 1.5 * 3.71, 1e-7 * 1.5 * 3.71);
  // info prints the environment in effect.
  const CliRun info = Cli("info " + kIdealStand + " --set env.density=0.6125 --set env.gravity=3.71");
  ASSERT_EQ(info.status, 0) << info.out;
  EXPECT_TRUE(Has(info.out, "environment: gravity 3.71 m/s^2; air: fixed density 0.6125 kg/m^3"))
      << info.out;
  // Ranges and names are checked.
  for (const auto& [set, message] : std::vector<std::pair<std::string, std::string>>{
           {"env.density=0", "the air density must be > 0 kg/m^3"},
           {"env.gravity=-9.8", "gravity must be > 0 m/s^2"},
           {"env.delta_isa=-300", "gives no positive air temperature"},
           {"env.altitude=25000", "above the 20 km the ISA model covers"},
           {"env.density=1.2kg", "'kg' is not a unit of env.density [kg/m^3]"},
           {"env.dens=1", "no environment setting named 'env.dens'; nearest: env.density"}}) {
    const CliRun r = Cli("trim " + kIdealStand + " --set " + set + " --out " + out.string());
    EXPECT_EQ(r.status, 2) << set;
    EXPECT_TRUE(Has(r.out, message)) << set << "\n" << r.out;
  }
}

TEST(Cli, WindFromTheCommandLine) {
  const fs::path out = Scratch("wind");
  auto ground_speed = [&](const std::string& args) {
    const CliRun r = Cli("trim " + kQuad + " " + args + " --out " + out.string());
    EXPECT_EQ(r.status, 0) << args << "\n" << r.out;
    const json trim = ReadJson(out / "trim.json");
    const json& st = trim.at("states");
    const double u = st.at("body.u"), v = st.at("body.v"), w = st.at("body.w");
    return std::sqrt(u * u + v * v + w * w);
  };
  // Hover holds the aircraft still in the air mass: in a 5 kt wind it drifts
  // with it, at 5 kt = 5 · 1852/3600 = 2.572222 m/s over the ground (the body
  // velocity states are inertial; position rows to 1e-8 relative).
  EXPECT_NEAR(ground_speed("--hover --wind 5kt,0,0"), 5.0 * 1852.0 / 3600.0, 1e-7);
  // 5 kt airspeed heading north into a 5 kt wind from the north (the air
  // moving south, N = −5 kt): still over the ground.
  EXPECT_NEAR(ground_speed("--speed 5kt --wind=-5kt,0,0"), 0.0, 1e-7);
  // The same wind from the description's own axes: east, in m/s.
  EXPECT_NEAR(ground_speed("--hover --wind 0,3,0"), 3.0, 1e-7);
  const CliRun info = Cli("info " + kQuad + " --wind 0,2.5m/s,0");
  EXPECT_TRUE(Has(info.out, "wind (N, E, D) (0, 2.5, 0) m/s")) << info.out;
  CliRun r = Cli("trim " + kQuad + " --wind 5kt,0 --out " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(Has(r.out, "--wind")) << r.out;
  r = Cli("trim " + kQuad + " --wind 5rpm,0,0 --out " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(Has(r.out, "option --wind (north): '5rpm' has unit 'rpm'; accepted: m/s, km/h, ft/s, kt"))
      << r.out;
}

// An unknown name says what kind of name was expected and suggests the
// nearest ones (edit distance, at most five, nearest first).
TEST(Cli, UnknownNamesSuggestTheNearest) {
  const fs::path out = Scratch("names");
  auto refused = [&](const std::string& args, const std::string& message) {
    const CliRun r = Cli(args + " --out " + out.string());
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_TRUE(Has(r.out, message)) << args << "\n" << r.out;
    return r.out;
  };
  // One transposition from rotor1.omega; the other rotors' speeds are two
  // edits away (transposition + the digit), the speed-loop states further.
  const std::string set = refused("trim " + kQuad + " --set rotor1.omgea=600",
                                  "option --set: no state, input or parameter named 'rotor1.omgea'; "
                                  "nearest: rotor1.omega, rotor2.omega");
  const size_t from = set.find("nearest: ");
  const std::string list = set.substr(from, set.find(" (see", from) - from);
  EXPECT_LE(std::count(list.begin(), list.end(), ',') + 1, 5) << list;
  refused("trim " + kQuad + " --target rotor1.rmp=6000", "no state or output named 'rotor1.rmp'; nearest: rotor1.rpm");
  refused("trim " + kQuad + " --free rotor1.theta", "no state, input or parameter named 'rotor1.theta'; nearest: rotor1.theta0");
  refused("trim " + kQuad + " --fix coll", "no state or input named 'coll'; nearest: col");
  refused("trim " + kQuad + " --fix rotor1.theta0", "'rotor1.theta0' is a parameter");
  refused("trim " + kQuad + " --set rotor1.rpm=6000", "'rotor1.rpm' is a derived output, not what --set takes");
  refused("trim " + kQuad + " --free-derivative body.zz", "no state named 'body.zz'; nearest: body.z");
  refused("simulate " + kQuad + " --output body.airsped", "no output named 'body.airsped'; nearest: body.airspeed");
  refused("simulate " + kQuad + " --input coll:step:0.1", "no input or parameter named 'coll'; nearest: col");
  refused("linearize " + kQuad + " --output rotor1.trust", "no state or output named 'rotor1.trust'; nearest: rotor1.thrust");
  // Nothing close: no list of a dozen names, but where to find them.
  refused("trim " + kQuad + " --set zzzzzz=1", "none is close ('colibri info AIRCRAFT' lists them)");
  // The library's own look-ups suggest the same way (core/names.hpp).
  auto ac = colibri::LoadAircraft(kQuad);
  try {
    ac->OutputIndex("rotor1.rmp");
    ADD_FAILURE() << "no throw";
  } catch (const colibri::ConfigError& e) {
    EXPECT_TRUE(Has(e.what(), "no output named 'rotor1.rmp'; nearest: rotor1.rpm")) << e.what();
  }
}

// A valid description whose default trim is not square (the TRV-80 stand: its
// motor voltage is an input with no equation to fix it) is described, with
// what to fix, and info exits 0.
TEST(Cli, InfoExplainsAProblemThatIsNotSquare) {
  const CliRun r = Cli("info " + kMotorStand);
  ASSERT_EQ(r.status, 0) << r.out;
  // 22 states (12 clamped-body, 9 rotor, 1 motor speed: `info` lists them) and
  // the voltage input are unknowns; the 22 rows of F are the equations.
  EXPECT_TRUE(Has(r.out, "not square: 23 unknowns but 22 equations")) << r.out;
  EXPECT_TRUE(Has(r.out, "No equation is left to determine 1 of these")) << r.out;
  EXPECT_TRUE(Has(r.out, "    --fix motor1.voltage ")) << r.out;  // the input first
  EXPECT_TRUE(Has(r.out, "--target NAME=VALUE on an output or state they set")) << r.out;
  EXPECT_TRUE(Has(r.out, " rotor1.rpm ")) << r.out;
  // Either remedy makes it square, and the trim then converges.
  const fs::path out = Scratch("square");
  for (const std::string fix : {"--fix motor1.voltage --set motor1.voltage=14", "--target rotor1.rpm=2500"}) {
    const CliRun i = Cli("info " + kMotorStand + " " + fix);
    EXPECT_EQ(i.status, 0);
    EXPECT_FALSE(Has(i.out, "not square")) << fix << "\n" << i.out;
    EXPECT_EQ(Cli("trim " + kMotorStand + " " + fix + " --out " + out.string()).status, 0) << fix;
  }
  // Too many equations: a fixed collective leaves one without an unknown, and
  // the first remedy is to undo that.
  const CliRun over = Cli("info " + kQuad + " --fix col");
  ASSERT_EQ(over.status, 0) << over.out;
  EXPECT_TRUE(Has(over.out, "not square: 59 unknowns but 60 equations")) << over.out;
  EXPECT_TRUE(Has(over.out, "to make the problem square, one of:\n    drop --fix col")) << over.out;
  // Square but structurally singular: body.x (freed) enters no equation, so
  // one equation is left without an unknown as well.
  const CliRun singular = Cli("info " + kQuad + " --fix col --free body.x");
  ASSERT_EQ(singular.status, 0) << singular.out;
  EXPECT_TRUE(Has(singular.out, "square but structurally singular: at the initial guess only 59 of its 60"))
      << singular.out;
  EXPECT_TRUE(Has(singular.out, "    drop --free body.x ")) << singular.out;
  EXPECT_TRUE(Has(singular.out, "    drop --fix col ")) << singular.out;
  // The periodic trim of the individual-blade stand: the same surplus input.
  const CliRun blades = Cli("info " + kSource + "/examples/trv80_rotor_stand/trv80_rotor_stand_blades.urdf");
  ASSERT_EQ(blades.status, 0) << blades.out;
  EXPECT_TRUE(Has(blades.out, "not square")) << blades.out;
  EXPECT_TRUE(Has(blades.out, "    --fix motor1.voltage ")) << blades.out;
  // trim itself still refuses it (exit 1), with the same explanation.
  const CliRun t = Cli("trim " + kMotorStand + " --out " + out.string());
  EXPECT_EQ(t.status, 1);
  EXPECT_TRUE(Has(t.out, "--fix motor1.voltage")) << t.out;
}

// The example quadrotor without its SAS, or with it disengaged, in `dir`.
fs::path QuadrotorVariant(const fs::path& dir, bool remove_sas) {
  fs::create_directories(dir);
  fs::copy(kSource + "/examples/quadrotor/components", dir / "components",
           fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  std::string xml = Slurp(kQuad);
  const size_t begin = xml.find("<colibri:sas");
  if (remove_sas) {
    const std::string close = "</colibri:sas>";
    xml.erase(begin, xml.find(close) + close.size() - begin);
  } else {
    xml.insert(begin + std::string("<colibri:sas").size(), " engaged=\"false\"");
  }
  const fs::path p = dir / (remove_sas ? "no_sas.urdf" : "sas_off.urdf");
  std::ofstream(p) << xml;
  return p;
}

// A free derivative is an unknown like the others in the explanation of a
// problem that is not square: on the TRV-80 stand with the voltage free,
// freeing d/dt(motor1.omega) (and holding motor1.omega) keeps 23 unknowns for
// 22 rows, and dropping the --free-derivative is one of the ways out.
TEST(Cli, InfoExplainsAFreeDerivativeLikeAnyUnknown) {
  const CliRun r = Cli("info " + kMotorStand + " --free-derivative motor1.omega");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(Has(r.out, "23 unknowns but 22 equations")) << r.out;
  EXPECT_TRUE(Has(r.out, "drop --free-derivative motor1.omega (free derivative)")) << r.out;
  EXPECT_TRUE(Has(r.out, "--fix motor1.voltage")) << r.out;
}

TEST(Cli, LinearizeLabelsTheSasOnlyWhereThereIsOne) {
  const fs::path out = Scratch("sas");
  auto label = [&](const std::string& args) {
    const CliRun r = Cli("linearize " + args + " --out " + out.string());
    EXPECT_EQ(r.status, 0) << r.out;
    const size_t at = r.out.find("linear model:");
    return r.out.substr(at, r.out.find('\n', at) - at);
  };
  EXPECT_TRUE(Has(label(kQuad), "(with SAS)"));
  EXPECT_TRUE(Has(label(kQuad + " --bare"), "(bare airframe)"));
  for (bool remove : {true, false}) {
    const std::string file = QuadrotorVariant(out / "variant", remove).string();
    for (const std::string bare : {"", " --bare"}) {
      const std::string l = label(file + bare);
      EXPECT_FALSE(Has(l, "SAS")) << file << bare << ": " << l;
      EXPECT_FALSE(Has(l, "bare airframe")) << file << bare << ": " << l;
    }
  }
}

// --progress: the trim reports each Ceres iteration (TrimSpec::progress), then
// the simulation about every 5 % of the run (SimulationOptions::progress); on
// a pipe `always` prints one line per report and no '\r'; `never`, and `auto`
// (stderr not a terminal), nothing.
TEST(Cli, ProgressOnStderr) {
  const fs::path out = Scratch("progress");
  const std::string sim = "simulate " + kQuad + " --duration 1 --rate 20 --out " + out.string();
  const CliRun always = Cli(sim + " --progress always", true);
  ASSERT_EQ(always.status, 0) << always.err;
  EXPECT_FALSE(Has(always.err, "\r"));
  std::stringstream lines(always.err);
  std::string line, last;
  int n = 0, trim = 0;
  bool simulating = false;
  while (std::getline(lines, line)) {
    if (line.rfind("trim: iteration ", 0) == 0) {
      EXPECT_FALSE(simulating) << "a trim report after the simulation's: " << line;
      EXPECT_EQ(line.rfind("trim: iteration " + std::to_string(trim), 0), 0u) << line;
      ++trim;
      continue;
    }
    if (line.rfind("trim:", 0) == 0) continue;  // the trim's final report
    EXPECT_EQ(line.rfind("simulate:", 0), 0u) << line;
    simulating = true;
    last = line;
    ++n;
  }
  EXPECT_GE(trim, 2) << always.err;  // the guess (iteration 0) and at least one step
  EXPECT_GE(n, 2) << always.err;
  EXPECT_EQ(last, "simulate: 100% done");
  for (const std::string mode : {" --progress never", " --progress auto", ""}) {
    const CliRun quiet = Cli(sim + mode, true);
    EXPECT_EQ(quiet.status, 0);
    EXPECT_EQ(quiet.err, "") << mode;
  }
}

// Runs the tool with stderr on a pseudo-terminal (stdout to /dev/null) and
// returns what it wrote there: what a user at a terminal sees.
std::string StderrOnATerminal(const std::vector<std::string>& args) {
  int master = -1, slave = -1;
  if (openpty(&master, &slave, nullptr, nullptr, nullptr) != 0) return "openpty failed";
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(slave, 2);
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, 1);
    close(master);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(COLIBRI_CLI_PATH));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(COLIBRI_CLI_PATH, argv.data());
    _exit(127);
  }
  close(slave);
  std::string out;
  char buf[4096];
  ssize_t n;
  while ((n = read(master, buf, sizeof buf)) > 0) out.append(buf, static_cast<size_t>(n));
  close(master);  // read ends with EIO once the child has exited and the slave is closed
  int status = 0;
  waitpid(pid, &status, 0);
  return out;
}

// On a terminal (auto, the default) the progress is one line rewritten with
// '\r' and blanked at the end: no newline is left behind.
TEST(Cli, ProgressOnATerminalIsOneLineClearedAtTheEnd) {
  const fs::path out = Scratch("progress_tty");
  const std::vector<std::string> sim = {"simulate", kQuad, "--duration", "1", "--rate", "20",
                                        "--out", out.string()};
  const std::string shown = StderrOnATerminal(sim);
  EXPECT_FALSE(Has(shown, "\n")) << shown;
  size_t rewrites = 0;
  for (size_t at = shown.find("\rsimulate:"); at != std::string::npos;
       at = shown.find("\rsimulate:", at + 1))
    ++rewrites;
  EXPECT_GE(rewrites, 2u) << shown;
  // Cleared: the last thing written is '\r', spaces, '\r'.
  ASSERT_GE(shown.size(), 2u);
  EXPECT_EQ(shown.back(), '\r');
  const size_t before = shown.find_last_of('\r', shown.size() - 2);
  ASSERT_NE(before, std::string::npos);
  EXPECT_EQ(shown.substr(before + 1, shown.size() - before - 2).find_first_not_of(' '),
            std::string::npos);
  std::vector<std::string> never = sim;
  never.push_back("--progress");
  never.push_back("never");
  EXPECT_EQ(StderrOnATerminal(never), "");
}

// The report trimmed its stand at exactly 2500 RPM by choosing notional motor
// parameters: hold the voltage at 14 V, target 2500 rpm, and solve for the
// back-EMF constant K_e (examples/trv80_rotor_stand/trv80_rotor_stand.urdf).
// The history files of `simulate`: by default time_history.csv and a MAT-file
// of version 5 (its 116-byte text header starts "MATLAB 5.0 MAT-file";
// MathWorks, "MAT-File Format"); with --stream only a version 7.3 file, which
// is HDF5 behind a 512-byte user block (the HDF5 signature 0x89 'HDF' \r \n
// 0x1a \n at offset 512; HDF5 File Format Specification, "Format Signature").
// Their contents are checked against the samples in tests/io (matio, scipy,
// h5py); here that the tool writes the right ones, and only them.
TEST(Cli, SimulateWritesMat5WithTheCsvAndStreamsMat73Alone) {
  const fs::path out = Scratch("mat_history");
  const std::string sim = "simulate " + kQuad + " --duration 0.5 --rate 20 --out ";
  const CliRun plain = Cli(sim + (out / "plain").string());
  ASSERT_EQ(plain.status, 0) << plain.out;
  EXPECT_TRUE(fs::exists(out / "plain" / "time_history.csv"));
  EXPECT_EQ(Slurp(out / "plain" / "time_history.mat").rfind("MATLAB 5.0 MAT-file", 0), 0u);
  const CliRun streamed = Cli(sim + (out / "streamed").string() + " --stream");
  ASSERT_EQ(streamed.status, 0) << streamed.out;
  EXPECT_TRUE(Has(streamed.out, "MAT 7.3, streamed")) << streamed.out;
  EXPECT_FALSE(fs::exists(out / "streamed" / "time_history.csv"));
  const std::string mat = Slurp(out / "streamed" / "time_history.mat");
  ASSERT_GT(mat.size(), 520u);
  EXPECT_EQ(mat.substr(512, 8), std::string("\x89HDF\r\n\x1a\n", 8));
}

// `simulate --initial` with a trim.json that lacks a state: refused, naming it,
// unless --free-derivative (or the file's free_derivatives) names it; then it
// starts from the state's declared initial value and says so (io/results.hpp,
// TrimReadOptions). motor1.omega of the TRV-80 stand is neither a body nor a
// rotor state, the states that define a trim and are always required.
TEST(Cli, InitialTakesAMissingDriftingStateAtItsDeclaredValueAndSaysSo) {
  const fs::path out = Scratch("missing_state");
  ASSERT_EQ(Cli("trim " + kMotorStand + " --target rotor1.rpm=2500 --out " + out.string()).status, 0);
  json j = ReadJson(out / "trim.json");
  // A file of that aircraft without the state (nor its derivative).
  ASSERT_EQ(j.at("states").erase("motor1.omega"), 1u);
  ASSERT_EQ(j.at("state_derivatives").erase("motor1.omega"), 1u);
  const fs::path edited = out / "without_motor_speed.json";
  std::ofstream(edited) << j.dump(2);
  const std::string sim = "simulate " + kMotorStand + " --initial " + edited.string() +
                          " --duration 0.2 --rate 10 --out " + out.string();
  const CliRun refused = Cli(sim, true);
  EXPECT_EQ(refused.status, 1);
  EXPECT_TRUE(Has(refused.err, "motor1.omega")) << refused.err;
  EXPECT_TRUE(Has(refused.err, "without_motor_speed.json")) << refused.err;
  const CliRun allowed = Cli(sim + " --free-derivative motor1.omega");
  ASSERT_EQ(allowed.status, 0) << allowed.out;
  EXPECT_TRUE(Has(allowed.out, "taken at their declared initial values: motor1.omega")) << allowed.out;
  // A body state is required whatever the options say.
  j = ReadJson(out / "trim.json");
  j.at("states").erase("body.u");
  j.at("state_derivatives").erase("body.u");
  std::ofstream(edited) << j.dump();
  const CliRun body = Cli(sim + " --free-derivative body.u", true);
  EXPECT_EQ(body.status, 1);
  EXPECT_TRUE(Has(body.err, "body.u")) << body.err;
}

// --free-derivative on the command line reaches the trim and trim.json: the
// TRV-80 stand with its motor voltage fixed at 14 V, above the 13.70 V that
// 2500 rpm needs (examples/trv80_rotor_stand/README.md), and the rotor speed's
// derivative left free: the speed is held at its guess, the nominal 2500 rpm,
// and d/dt(motor1.omega) comes from the motor's own row (report eq. (1),
// plugins/malpica_dc_motor): (I_r + J r²) Ω̇ = K_e i − Q_A − B Ω with
// i = (V − K_e Ω)/R_a, and K_e = 0.05 V s/rad, R_a = 0.05 ohm, B = 1e-5 N m s/rad,
// J = 1e-4 kg m², r = 1, I_r = 0.0038 kg m² from trv80_rotor_stand.urdf; Q_A
// and Ω are the file's own rotor entry. Tolerance: the trim's scaled residual
// (1e-8 of the row scale, ~13 N m) over the inertia 0.0039 kg m² → 3e-5 rad/s².
TEST(Cli, FreeDerivativeIsSolvedAndWrittenToTrimJson) {
  const fs::path out = Scratch("free_derivative");
  const CliRun r = Cli("trim " + kMotorStand +
                       " --set motor1.voltage=14 --fix motor1.voltage --free-derivative motor1.omega"
                       " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(Has(r.out, "d/dt(motor1.omega)")) << r.out;
  const json j = ReadJson(out / "trim.json");
  const double rate = j.at("free_derivatives").at("motor1.omega");
  EXPECT_EQ(j.at("state_derivatives").at("motor1.omega"), rate);
  const double omega = j.at("states").at("motor1.omega");
  EXPECT_DOUBLE_EQ(omega, 2500.0 * M_PI / 30.0);  // held at the nominal speed
  const double torque = Rotor(j, "rotor1").at("torque");
  const double ke = 0.05, ra = 0.05, b = 1e-5, inertia = 0.0038 + 1e-4;
  const double current = (14.0 - ke * omega) / ra;
  EXPECT_NEAR(rate, (ke * current - torque - b * omega) / inertia, 3e-5);
  EXPECT_GT(rate, 0.0);  // 14 V is more than the held speed needs: it accelerates
}

TEST(Cli, TrimSolvesForAMotorParameter) {
  const fs::path out = Scratch("motor_param");
  const CliRun r = Cli("trim " + kMotorStand + " --set motor1.voltage=14 --fix motor1.voltage" +
                       " --target rotor1.rpm=2500 --free motor1.Ke --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const json j = ReadJson(out / "trim.json");
  const double ke = j.at("unknowns").at("motor1.Ke");
  const json& motor = j.at("motors").at(0);
  const double volts = motor.at("voltage"), amps = motor.at("current");
  const double omega = Rotor(j, "rotor1").at("omega"), torque = Rotor(j, "rotor1").at("torque");
  EXPECT_EQ(volts, 14.0);                                     // held, exactly
  EXPECT_NEAR(omega, 2500.0 * M_PI / 30.0, 1e-6);             // the target (scale 2.5 → 2.5e-8 rpm)
  // Steady motor (r = 1, B = 1e-5 N m s/rad from the file): K_e i = Q_A + B Ω
  // and i = (V − K_e Ω)/R_a with R_a = 0.05 ohm; both to the trim tolerance
  // (1e-8 of the row scale K_e² Ω/R_a ≈ 13 N m → 1e-7 N m, 1e-6 A).
  EXPECT_NEAR(ke * amps, torque + 1e-5 * omega, 1e-7);
  EXPECT_NEAR(amps, (volts - ke * omega) / 0.05, 1e-6);
  // A higher voltage than the 13.69 V that 2500 rpm needs at K_e = 0.05 asks
  // for a larger back-EMF constant.
  EXPECT_GT(ke, 0.05);
}

}  // namespace
