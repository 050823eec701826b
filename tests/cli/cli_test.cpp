// The colibri command-line tool: each command, its result files and their
// fixed keys, --help, and errors (stderr, non-zero exit, no crash). The trim it
// reports for the example quadrotor is bit-identical to the C++ API's trim of
// the same description, and agrees with the aircraft built by hand in C++
// (examples/host_app/quadrotor.hpp) to the trim tolerance.

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "colibri/colibri.hpp"
#include "quadrotor.hpp"

namespace {

namespace fs = std::filesystem;

const std::string kQuad = std::string(COLIBRI_SOURCE_DIR) + "/examples/quadrotor/quadrotor.urdf";

struct CliRun {
  int status;
  std::string out;  // stdout and stderr together
};

CliRun Cli(const std::string& args) {
  const std::string cmd = std::string(COLIBRI_CLI_PATH) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (p && fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int rc = p ? pclose(p) : -1;
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, out};
}

std::string Slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path Scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("colibri_cli_test_" + name);
  fs::remove_all(d);
  return d;
}

// The number after "\"key\": " in a JSON text (the first occurrence after `from`).
double JsonNumber(const std::string& json, const std::string& key, size_t from = 0) {
  const std::string pat = "\"" + key + "\": ";
  const size_t at = json.find(pat, from);
  if (at == std::string::npos) throw std::runtime_error("no key " + key);
  return std::stod(json.substr(at + pat.size()));
}

TEST(Cli, TrimWritesTheFixedKeys) {
  const fs::path out = Scratch("trim");
  const CliRun r = Cli("trim " + kQuad + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("trim converged"), std::string::npos);
  const std::string j = Slurp(out / "trim.json");
  for (const char* key : {"\"converged\": true", "\"residual_norm\"", "\"iterations\"",
                          "\"unknowns\"", "\"states\"", "\"inputs\"", "\"effectors\"",
                          "\"rotors\"", "\"name\": \"rotor1\"", "\"omega\"", "\"rpm\"",
                          "\"thrust\"", "\"torque\"", "\"power\"", "\"ct\"", "\"cp\"",
                          "\"ct_over_sigma\"", "\"mass\"", "\"weight\""})
    EXPECT_NE(j.find(key), std::string::npos) << key;
  // Mass of the example (examples/quadrotor/quadrotor.urdf, base_link inertial).
  EXPECT_EQ(JsonNumber(j, "mass"), 1.5);
  // Four rotors carry the weight in hover: Σ thrust = m g (to the trim
  // tolerance 1e-8 on the body rows, in units of g).
  double thrust = 0.0;
  size_t at = j.find("\"rotors\"");
  for (int k = 0; k < 4; ++k) {
    at = j.find("\"thrust\": ", at + 1);
    thrust += JsonNumber(j, "thrust", at);
  }
  EXPECT_NEAR(thrust, JsonNumber(j, "weight"), 1e-7 * JsonNumber(j, "weight"));
}

TEST(Cli, TrimIsBitIdenticalToTheApiAndAgreesWithTheHandBuiltAircraft) {
  const fs::path out = Scratch("bits");
  ASSERT_EQ(Cli("trim " + kQuad + " --out " + out.string()).status, 0);
  const std::string j = Slurp(out / "trim.json");
  auto ac = colibri::LoadAircraft(kQuad);
  const colibri::TrimResult api = colibri::Trim(*ac, colibri::TrimSpec{});
  auto hand = quadrotor::Build();
  const colibri::TrimResult ref = colibri::Trim(*hand, colibri::TrimSpec{});
  ASSERT_EQ(ac->num_states(), hand->num_states());
  const size_t states = j.find("\"states\"");
  for (int i = 0; i < ac->num_states(); ++i) {
    const std::string& n = ac->state(i).name;
    // 17 significant digits round-trip a double exactly: equal, not near.
    EXPECT_EQ(JsonNumber(j, n, states), api.op.x[i]) << n;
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
  const std::string j = Slurp(out / "trim.json");
  // Level flight, no wind: the body velocity's magnitude is the airspeed
  // 20 kt = 10.28889 m/s (position rows hold to 1e-8 relative).
  const size_t st = j.find("\"states\"");
  const double u = JsonNumber(j, "body.u", st), v = JsonNumber(j, "body.v", st),
               w = JsonNumber(j, "body.w", st);
  EXPECT_NEAR(std::sqrt(u * u + v * v + w * w), 20.0 * 1852.0 / 3600.0, 1e-7);
  const size_t rot = j.find("\"name\": \"rotor1\"");
  EXPECT_NEAR(JsonNumber(j, "rpm", rot), 6000.0, 1e-4);  // target scale 6 → 1e-8 · 6e3 ≈ 6e-5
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
  EXPECT_NE(header.find(",lon,"), std::string::npos);
  EXPECT_NE(header.find("body.airspeed"), std::string::npos);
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
  EXPECT_NE(r.out.find("starting from"), std::string::npos);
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
}

TEST(Cli, LinearizeWritesTheModel) {
  const fs::path out = Scratch("lin");
  const CliRun r = Cli("linearize " + kQuad + " --bare --output body.climb_rate --output rotor1.thrust --out " +
                    out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string j = Slurp(out / "linear_model.json");
  for (const char* key : {"\"states\"", "\"inputs\"", "\"outputs\"", "\"A\"", "\"B\"", "\"C\"",
                          "\"D\"", "\"eigenvalues\"", "\"re\"", "\"im\"", "\"frequency\"",
                          "\"damping\"", "\"dominant_states\"", "\"trim\""})
    EXPECT_NE(j.find(key), std::string::npos) << key;
  // The same matrices as CSV (named rows and columns) and as a MATLAB file.
  for (const char* f : {"linear_model_A.csv", "linear_model_B.csv", "linear_model_C.csv",
                        "linear_model_D.csv", "linear_model.mat"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_EQ(Slurp(out / "linear_model_C.csv").substr(0, 2), "C,");
  // The effector form has the four rotor speeds as inputs.
  ASSERT_EQ(Cli("linearize " + kQuad + " --inputs effectors --out " + out.string()).status, 0);
  const colibri::LinearModel eff = colibri::ReadLinearModelJson((out / "linear_model.json").string());
  ASSERT_FALSE(eff.inputs.empty());
  EXPECT_EQ(eff.inputs[0], "rotor1.omega");
}

TEST(Cli, IndividualBladeRotorsTrimSimulateAndLinearize) {
  // The report's two-rotor stand (tests/solvers/data/two_rotor_stand.urdf):
  // individual-blade rotors with azimuth clocks, one at a constant speed and
  // one motor-driven. The periodic trim solves the voltage for 2500 rpm; its
  // trim.json carries the blade harmonics, which simulate --initial reads.
  const std::string stand = std::string(COLIBRI_SOURCE_DIR) + "/tests/solvers/data/two_rotor_stand.urdf";
  const fs::path out = Scratch("blades");
  const CliRun t = Cli("trim " + stand + " --target rotor2.rpm=2500 --harmonics 3 --azimuth-points 16 --out " +
                       out.string());
  ASSERT_EQ(t.status, 0) << t.out;
  EXPECT_NE(t.out.find("revolution"), std::string::npos) << t.out;
  const std::string j = Slurp(out / "trim.json");
  for (const char* key : {"\"rotor2.beta_1.c3\"", "\"rotor1.psi rate\"", "\"name\": \"rotor2\""})
    EXPECT_NE(j.find(key), std::string::npos) << key;
  EXPECT_EQ(colibri::ReadTrimJson(*colibri::LoadAircraft(stand), (out / "trim.json").string())
                .op.periodic_harmonics,
            3);
  const CliRun s = Cli("simulate " + stand + " --initial " + (out / "trim.json").string() +
                       " --duration 0.05 --rate 1000 --out " + out.string());
  ASSERT_EQ(s.status, 0) << s.out;
  EXPECT_TRUE(fs::exists(out / "time_history.csv"));
  const CliRun l = Cli("linearize " + stand + " --target rotor2.rpm=2500 --quasi-static-rotors --drop-neutral --out " +
                       out.string());
  ASSERT_EQ(l.status, 0) << l.out;
  // Quasi-static rotors with the clocks dropped leave the motor speed, the
  // only differential state with dynamics of its own (report eq. (6)).
  EXPECT_EQ(colibri::ReadLinearModelJson((out / "linear_model.json").string()).states,
            std::vector<std::string>{"motor2.omega"})
      << Slurp(out / "linear_model.json").substr(0, 200);
  // Bad periodic options are command-line errors with the accepted forms.
  const CliRun bad = Cli("trim " + stand + " --averaging sometimes --out " + out.string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.out.find("'own' or 'window'"), std::string::npos) << bad.out;
  const CliRun few = Cli("trim " + stand + " --harmonics 8 --azimuth-points 10 --out " + out.string());
  EXPECT_EQ(few.status, 1);
  EXPECT_NE(few.out.find("must exceed 2 x harmonics"), std::string::npos) << few.out;
}

TEST(Cli, InfoAndHelp) {
  const CliRun info = Cli("info " + kQuad);
  ASSERT_EQ(info.status, 0) << info.out;
  for (const char* s : {"rotor1 [DiskRotor]", "mixer [Mixer]", "sas [Sas]", "body.u",
                        "effectors: rotor1.omega", "unknowns", "equations"})
    EXPECT_NE(info.out.find(s), std::string::npos) << s;
  for (const char* c : {"trim", "simulate", "linearize", "info"}) {
    const CliRun h = Cli(std::string(c) + " --help");
    EXPECT_EQ(h.status, 0) << c;
    EXPECT_NE(h.out.find(std::string("usage: colibri ") + c), std::string::npos) << h.out;
  }
  EXPECT_EQ(Cli("--help").status, 0);
}

TEST(Cli, ErrorsGoToStderrWithNonZeroStatus) {
  CliRun r = Cli("");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("no command given"), std::string::npos);
  r = Cli("fly " + kQuad);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("unknown command 'fly'"), std::string::npos);
  r = Cli("trim " + kQuad + " --bogus");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("unknown option '--bogus'"), std::string::npos);
  r = Cli("trim " + kQuad + " --speed 20furlongs");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("accepted: m/s"), std::string::npos);
  r = Cli("trim /nonexistent/plane.urdf");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("/nonexistent/plane.urdf: cannot open"), std::string::npos);
  r = Cli("simulate " + kQuad + " --input lon:wiggle:1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("unknown kind 'wiggle'"), std::string::npos);
  // A trim that cannot converge: a 30 m/s vertical climb is far beyond what the
  // rotor-speed limits allow; the message names the residuals and the limits.
  const fs::path out = Scratch("fail");
  r = Cli("trim " + kQuad + " --climb-rate 30 --out " + out.string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("did not converge"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("F(body.w)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("rotor1.omega at"), std::string::npos) << r.out;
  // The result file still records the failure for scripts.
  EXPECT_NE(Slurp(out / "trim.json").find("\"converged\": false"), std::string::npos);
}

}  // namespace

namespace {

// The report trimmed its stand at exactly 2500 RPM by choosing notional motor
// parameters: hold the voltage at 14 V, target 2500 rpm, and solve for the
// back-EMF constant K_e (examples/trv80_rotor_stand/trv80_rotor_stand.urdf).
TEST(Cli, TrimSolvesForAMotorParameter) {
  const std::string stand =
      std::string(COLIBRI_SOURCE_DIR) + "/examples/trv80_rotor_stand/trv80_rotor_stand.urdf";
  const fs::path out = Scratch("motor_param");
  const CliRun r = Cli("trim " + stand + " --set motor1.voltage=14 --fix motor1.voltage" +
                       " --target rotor1.rpm=2500 --free motor1.Ke --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string j = Slurp(out / "trim.json");
  const double ke = JsonNumber(j, "motor1.Ke", j.find("\"unknowns\""));
  const size_t motor = j.find("\"motors\"");
  const double volts = JsonNumber(j, "voltage", motor), amps = JsonNumber(j, "current", motor);
  const size_t rotor = j.find("\"rotors\"");
  const double omega = JsonNumber(j, "omega", rotor), torque = JsonNumber(j, "torque", rotor);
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
