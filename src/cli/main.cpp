// colibri — command-line front end: trim, simulate, linearize and describe an
// aircraft from its description file. Readable summaries go to stdout, result
// files to the --out folder, errors to stderr with a non-zero exit status.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "colibri/colibri.hpp"
#include "colibri/solvers/periodic.hpp"

namespace {

using colibri::ConfigError;

constexpr const char* kUsage = R"(usage: colibri COMMAND AIRCRAFT.urdf [options]

commands:
  trim        solve a steady flight condition; writes DIR/trim.json
  simulate    time response from the trim to pilot inputs; writes DIR/time_history.csv
  linearize   linear model about the trim; writes DIR/linear_model.json, .csv and .mat
  info        list blocks, states, inputs, effectors, outputs and couplings
  plugins     list the propulsion plugins found, where, and their parameters

'colibri COMMAND --help' lists the options of a command.
)";

constexpr const char* kTrimOptions = R"(flight condition (values are SI unless a unit is appended, e.g. 20kt, 5deg):
  --hover               hover (the default)
  --speed V             airspeed [m/s]
  --climb-rate V        rate of climb [m/s]
  --sideslip B          sideslip angle [rad]
  --turn-rate R         turn rate [rad/s]
  --heading H           heading (course in forward flight) [rad]
  --altitude H          altitude [m]
trim problem:
  --target NAME=VALUE   add an equation NAME = VALUE (a state or output; repeatable)
  --free NAME           add an unknown (a given state, an input or a parameter; repeatable)
  --fix NAME            hold a state or input at its initial value (repeatable)
  --set NAME=VALUE      set an input, parameter or state's initial value [SI] (repeatable),
                        e.g. --set motor1.voltage=14 --fix motor1.voltage
  --free-climb-rate     leave the climb rate free (drop the vertical-position row)
  --tolerance T         convergence tolerance on the scaled residual (default 1e-8)
individual-blade rotors (azimuth clocks; see docs/theory.md):
  --harmonics H         harmonics per blade state in the periodic trim/model (default 4)
  --azimuth-points M    samples per rotor revolution (default 24)
  --averaging RULE      'own' (each rotor over its own revolution, default) or
                        'window' (the report's: slowest rotor's revolution, fastest's step)
output:
  --out DIR             folder for the result files (default: .)
)";

struct Args {
  std::string command, file, out = ".";
  colibri::TrimSpec trim;
  bool condition_given = false;
  std::vector<colibri::InputSignal> inputs;
  double duration = 10.0, rate = 100.0;
  std::vector<std::string> outputs;
  std::string initial;  ///< simulate from this trim.json instead of a new trim
  bool multiblade = false, quasi_static_rotors = false;
  std::vector<std::string> quasi_static;
  double azimuth_step = 10.0 * M_PI / 180.0;
  std::vector<std::pair<std::string, double>> sets;  ///< initial values by name
  bool effector_inputs = false, bare = false, drop_neutral = false;
  std::vector<std::string> drop;  ///< neutral states to leave out of the linear model
  bool help = false;
};

// A number with an optional unit suffix ("20kt", "5deg", "3000rpm", "-2.5").
double Quantity(const std::string& text, colibri::Dimension d, const std::string& option) {
  size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    throw ConfigError("option " + option + ": '" + text + "' is not a number");
  }
  const std::string unit = text.substr(used);
  double si = 0.0;
  if (!std::isfinite(v) || !colibri::ConvertToSi(v, unit, d, &si))
    throw ConfigError("option " + option + ": '" + text + "' has unit '" + unit +
                      "'; accepted: " + colibri::AcceptedUnits(d) + " (or none, for SI)");
  return si;
}

int Count(const std::string& v, const std::string& option) {
  try {
    size_t used = 0;
    const int n = std::stoi(v, &used);
    if (used == v.size() && n >= 0) return n;
  } catch (const std::exception&) {
  }
  throw ConfigError("option " + option + ": expected a non-negative integer, got '" + v + "'");
}

Args Parse(int argc, char** argv) {
  Args a;
  std::vector<std::string> v(argv + 1, argv + argc);
  if (v.empty()) throw ConfigError("no command given\n" + std::string(kUsage));
  a.command = v[0];
  if (a.command == "--help" || a.command == "-h" || a.command == "help") {
    a.help = true;
    return a;
  }
  if (a.command != "trim" && a.command != "simulate" && a.command != "linearize" &&
      a.command != "info" && a.command != "plugins")
    throw ConfigError("unknown command '" + a.command + "'\n" + std::string(kUsage));
  for (size_t i = 1; i < v.size(); ++i) {
    const std::string& o = v[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= v.size()) throw ConfigError("option " + o + " needs a value");
      return v[++i];
    };
    using colibri::Dimension;
    auto& fc = a.trim.condition;
    if (o == "--help" || o == "-h") a.help = true;
    else if (o == "--out") a.out = value();
    else if (o == "--hover") a.condition_given = true, fc.airspeed = 0.0;
    else if (o == "--speed") a.condition_given = true, fc.airspeed = Quantity(value(), Dimension::kVelocity, o);
    else if (o == "--climb-rate") a.condition_given = true, fc.climb_rate = Quantity(value(), Dimension::kVelocity, o);
    else if (o == "--sideslip") a.condition_given = true, fc.sideslip = Quantity(value(), Dimension::kAngle, o);
    else if (o == "--turn-rate") a.condition_given = true, fc.turn_rate = Quantity(value(), Dimension::kAngularVelocity, o);
    else if (o == "--heading") a.condition_given = true, fc.heading = Quantity(value(), Dimension::kAngle, o);
    else if (o == "--altitude") a.condition_given = true, fc.altitude = Quantity(value(), Dimension::kLength, o);
    else if (o == "--target") {
      const std::string t = value();
      const size_t eq = t.find('=');
      if (eq == std::string::npos || eq == 0)
        throw ConfigError("option --target: expected NAME=VALUE, got '" + t + "'");
      const std::string name = t.substr(0, eq);
      // A unit suffix is understood for the common targets (rotor1.rpm=2500 needs none).
      double val = 0.0;
      try {
        size_t used = 0;
        val = std::stod(t.substr(eq + 1), &used);
        if (used != t.size() - eq - 1) throw std::invalid_argument(t);
      } catch (const std::exception&) {
        throw ConfigError("option --target: '" + t.substr(eq + 1) + "' is not a number (SI units)");
      }
      a.trim.targets.emplace_back(name, val);
    } else if (o == "--set") {
      const std::string t = value();
      const size_t eq = t.find('=');
      if (eq == std::string::npos || eq == 0)
        throw ConfigError("option --set: expected NAME=VALUE, got '" + t + "'");
      try {
        size_t used = 0;
        const double val = std::stod(t.substr(eq + 1), &used);
        if (used != t.size() - eq - 1 || !std::isfinite(val)) throw std::invalid_argument(t);
        a.sets.emplace_back(t.substr(0, eq), val);
      } catch (const std::exception&) {
        throw ConfigError("option --set: '" + t.substr(eq + 1) + "' is not a number (SI units)");
      }
    } else if (o == "--free") a.trim.free.push_back(value());
    else if (o == "--fix") a.trim.fixed.push_back(value());
    else if (o == "--free-climb-rate") a.trim.free_climb_rate = true;
    else if (o == "--tolerance") a.trim.tolerance = Quantity(value(), Dimension::kNone, o);
    else if (o == "--harmonics") a.trim.periodic.harmonics = Count(value(), o);
    else if (o == "--azimuth-points") a.trim.periodic.azimuth_points = Count(value(), o);
    else if (o == "--averaging") {
      const std::string k = value();
      if (k == "own") a.trim.periodic.averaging = colibri::AveragingRule::kOwnRevolution;
      else if (k == "window") a.trim.periodic.averaging = colibri::AveragingRule::kReportWindow;
      else throw ConfigError("option --averaging: expected 'own' or 'window', got '" + k + "'");
    } else if (o == "--coordinates") {
      const std::string k = value();
      if (k == "harmonics") a.multiblade = false;
      else if (k == "multiblade") a.multiblade = true;
      else throw ConfigError("option --coordinates: expected 'harmonics' or 'multiblade', got '" + k + "'");
    } else if (o == "--quasi-static") a.quasi_static.push_back(value());
    else if (o == "--quasi-static-rotors") a.quasi_static_rotors = true;
    else if (o == "--azimuth-step") a.azimuth_step = Quantity(value(), Dimension::kAngle, o);
    else if (o == "--input") a.inputs.push_back(colibri::InputSignal::Parse(value()));
    else if (o == "--input-file") {
      for (auto& s : colibri::InputSignal::ReadCsv(value())) a.inputs.push_back(s);
    } else if (o == "--duration") a.duration = Quantity(value(), Dimension::kTime, o);
    else if (o == "--rate") a.rate = Quantity(value(), Dimension::kNone, o);
    else if (o == "--output") a.outputs.push_back(value());
    else if (o == "--initial") a.initial = value();
    else if (o == "--inputs") {
      const std::string k = value();
      if (k == "pilot") a.effector_inputs = false;
      else if (k == "effectors") a.effector_inputs = true;
      else throw ConfigError("option --inputs: expected 'pilot' or 'effectors', got '" + k + "'");
    } else if (o == "--bare") a.bare = true;
    else if (o == "--drop") a.drop.push_back(value());
    else if (o == "--drop-neutral") a.drop_neutral = true;
    else if (!o.empty() && o[0] == '-') throw ConfigError("unknown option '" + o + "' (see 'colibri " + a.command + " --help')");
    else if (a.file.empty()) a.file = o;
    else throw ConfigError("unexpected argument '" + o + "' (one aircraft file only)");
  }
  if (!a.help && a.file.empty() && a.command != "plugins") throw ConfigError("no aircraft file given (colibri " + a.command + " AIRCRAFT.urdf)");
  if (!(a.duration > 0.0)) throw ConfigError("option --duration must be > 0 s");
  if (!(a.rate > 0.0)) throw ConfigError("option --rate must be > 0 Hz");
  return a;
}

void Help(const std::string& command) {
  if (command == "trim") {
    std::printf("usage: colibri trim AIRCRAFT.urdf [options]\n\nSolves the trim (Ceres) and writes DIR/trim.json.\n\n%s", kTrimOptions);
  } else if (command == "simulate") {
    std::printf("usage: colibri simulate AIRCRAFT.urdf [options]\n\n"
                "Trims, then integrates (IDA) from the trim with the given inputs added to the\n"
                "trim inputs; writes DIR/trim.json and DIR/time_history.csv (time, every state,\n"
                "input and requested output; units on the second line).\n\n"
                "inputs:\n"
                "  --input CHANNEL:KIND:AMPLITUDE[:START[:DURATION]]   KIND: step pulse doublet 3211\n"
                "                        sweep ramp; CHANNEL: a pilot input or a parameter (repeatable)\n"
                "  --input-file FILE.csv first column time, one column per channel (deviations)\n"
                "  --duration T          simulated time [s] (default 10)\n"
                "  --rate HZ             output rate [Hz] (default 100)\n"
                "  --output NAME         also record a derived output (repeatable)\n"
                "  --initial TRIM.json   start from the states and inputs of an earlier trim.json\n"
                "                        (algebraic states are made consistent) instead of trimming\n"
                "  --azimuth-step A      largest step as an azimuth increment of the fastest\n"
                "                        individual-blade rotor (default 10deg)\n\n%s",
                kTrimOptions);
  } else if (command == "linearize") {
    std::printf("usage: colibri linearize AIRCRAFT.urdf [options]\n\n"
                "Trims, then linearizes about the trim; writes DIR/trim.json and\n"
                "DIR/linear_model.json (A, B, C, D, eigenvalues), linear_model_{A,B,C,D}.csv\n"
                "and linear_model.mat (MATLAB).\n\n"
                "  --inputs pilot|effectors   inputs of the model (default pilot)\n"
                "  --output NAME         an output row: any state or derived output (repeatable)\n"
                "  --bare                bare airframe (SAS disengaged)\n"
                "  --drop STATE          leave out a neutral state (position, heading, azimuth;\n"
                "                        one nothing depends on; repeatable)\n"
                "  --drop-neutral        leave out every neutral state\n"
                "  --quasi-static NAME   residualize a fast state (or every state of a prefix 'rotor1.')\n"
                "  --quasi-static-rotors residualize every blade coordinate (quasi-static rotors)\n"
                "  --coordinates C       blade coordinates of a periodic model: 'harmonics' (default)\n"
                "                        or 'multiblade' (rotors with 3 or more blades)\n\n%s", kTrimOptions);
  } else if (command == "plugins") {
    std::printf("usage: colibri plugins [AIRCRAFT.urdf]\n\nPrints colibri's version, the folders searched for propulsion plugins in order\n"
                "(COLIBRI_PLUGIN_PATH, the plugin folder next to libcolibri, and the aircraft\n"
                "file's folder, if given, for the models it names), each model with its library,\n"
                "input and parameters, duplicate models, and libraries that could not be used.\n");
  } else if (command == "info") {
    std::printf("usage: colibri info AIRCRAFT.urdf\n\nLists blocks, states, inputs, effectors, outputs and couplings,\n"
                "and the trim problem of the default flight condition.\n");
  } else {
    std::printf("%s", kUsage);
  }
}

// The starting point of `simulate --initial`: a trim.json read by the library
// (colibri/io/results.hpp), saying what it took from elsewhere.
colibri::OperatingPoint ReadInitial(const colibri::Aircraft& ac, const std::string& path) {
  const colibri::TrimFile f = colibri::ReadTrimJson(ac, path);
  auto list = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& n : v) s += (s.empty() ? "" : ", ") + n;
    return s;
  };
  if (!f.converged)
    std::fprintf(stderr, "warning: %s is a trim that did not converge (%s)\n", path.c_str(),
                 f.message.c_str());
  if (!f.defaulted_states.empty())
    std::printf("  not in %s, taken at their declared initial values: %s\n", path.c_str(),
                list(f.defaulted_states).c_str());
  if (!f.changed_parameters.empty())
    std::printf("  parameters as the trim had them (they differ from the description): %s\n",
                list(f.changed_parameters).c_str());
  return f.op;
}

std::string OutFile(const Args& a, const char* name) {
  std::filesystem::create_directories(a.out);
  return (std::filesystem::path(a.out) / name).string();
}

colibri::TrimResult DoTrim(const colibri::Aircraft& ac, const colibri::AircraftDescription& d,
                           Args& a) {
  if (!a.condition_given) {
    const colibri::FlightCondition& f = d.flight_condition;
    a.trim.condition = f;  // the description's default condition
  }
  a.trim.throw_on_failure = false;
  colibri::OperatingPoint guess = ac.DefaultOperatingPoint();
  for (const auto& [name, value] : a.sets) {
    if (int i = ac.FindInput(name); i >= 0) guess.u[i] = value;
    else if (int q = ac.FindParam(name); q >= 0) guess.p[q] = value;
    else guess.x[ac.StateIndex(name)] = value;  // throws, listing the states, if unknown
  }
  colibri::TrimResult t = colibri::Trim(ac, a.trim, a.sets.empty() ? nullptr : &guess);
  colibri::WriteTrimJson(ac, t, OutFile(a, "trim.json"));
  std::printf("%s\n", t.message.c_str());
  const Eigen::VectorXd y = colibri::RevolutionAveragedOutputs(ac, t.op);
  if (ac.periodic())
    std::printf("  (individual-blade rotors: loads averaged over each rotor's revolution)\n");
  std::printf("  %-10s %12s %10s %12s %12s %12s %10s\n", "rotor", "omega[rad/s]", "rpm",
              "thrust[N]", "torque[N m]", "power[W]", "CT/sigma");
  for (const auto& r : d.rotors) {
    const std::string& n = r.config.name;
    std::printf("  %-10s %12.4f %10.1f %12.5f %12.6f %12.3f %10.5f\n", n.c_str(),
                y[ac.OutputIndex(n + ".omega")], y[ac.OutputIndex(n + ".rpm")],
                t.op.x[ac.StateIndex(n + ".thrust")], t.op.x[ac.StateIndex(n + ".torque")],
                y[ac.OutputIndex(n + ".power")], y[ac.OutputIndex(n + ".ct_over_sigma")]);
  }
  if (ac.FindState("body.phi") >= 0)
    std::printf("  attitude: phi %.6f rad, theta %.6f rad, psi %.6f rad\n",
                t.op.x[ac.StateIndex("body.phi")], t.op.x[ac.StateIndex("body.theta")],
                t.op.x[ac.StateIndex("body.psi")]);
  std::printf("  inputs:");
  for (int i = 0; i < ac.num_inputs(); ++i)
    std::printf(" %s=%.6f", ac.input(i).name.c_str(), t.op.u[i]);
  std::printf("\n  wrote %s\n", OutFile(a, "trim.json").c_str());
  if (!t.converged) throw colibri::SolverError(t.message);
  return t;
}

int Run(Args& a) {
  if (a.help) {
    Help(a.command);
    return 0;
  }
  if (a.command == "plugins") {
    const colibri::PluginRegistry reg(a.file.empty()
                                          ? colibri::PluginRegistry::DefaultSearchPath()
                                          : colibri::DescriptionPluginSearchPath(a.file));
    std::printf("%s", colibri::DescribePlugins(reg).c_str());
    return 0;
  }
  const colibri::AircraftDescription d = colibri::ParseAircraftFile(a.file);
  const auto ac = colibri::BuildAircraft(d);
  if (a.command == "info") {
    std::printf("aircraft '%s' from %s (frame %s, base link %s)\n", d.name.c_str(), d.file.c_str(),
                d.frame.c_str(), d.base_link.c_str());
    double blades = 0.0;  // individual-blade rotors own their blades' mass
    for (const auto& r : d.rotors)
      if (r.model == "blades") blades += r.config.num_blades * r.blades.blade_mass;
    std::printf("mass %.6g kg, CG in the base frame (%.6g, %.6g, %.6g) m\n", d.body.mass + blades,
                d.cg[0], d.cg[1], d.cg[2]);
    if (blades > 0.0)
      std::printf("  of which %.6g kg in the URDF links (rigid body, its CG above) and %.6g kg of "
                  "blades owned by the individual-blade rotors\n",
                  d.body.mass, blades);
    std::printf("%s", ac->Describe().c_str());
    if (d.has_mixer) {
      std::printf("effectors:");
      for (const auto& e : d.mixer.effectors) std::printf(" %s [%s]", e.name.c_str(), e.unit.c_str());
      std::printf("\n");
    }
    colibri::TrimSpec spec = a.trim;
    if (!a.condition_given) spec.condition = d.flight_condition;
    std::printf("trim problem of the default flight condition:\n%s",
                colibri::DescribeTrimProblem(*ac, spec).c_str());
    return 0;
  }
  if (a.command == "simulate") {
    colibri::OperatingPoint start;
    if (a.initial.empty()) {
      start = DoTrim(*ac, d, a).op;
    } else {
      start = ReadInitial(*ac, a.initial);
      colibri::StoreSasReferences(*ac, &start);
      std::printf("starting from %s\n", a.initial.c_str());
    }
    colibri::SimulationOptions so;
    so.duration = a.duration;
    so.output_interval = 1.0 / a.rate;
    so.outputs = a.outputs;
    if (a.duration > 30.0)
      so.progress = [](const colibri::ProgressReport& r) {
        std::fprintf(stderr, "\r  %s: %s%s", r.task.c_str(), r.detail.c_str(), r.finished ? "\n" : "");
      };
    so.max_azimuth_step = a.azimuth_step;
    const colibri::TimeHistory th = colibri::Simulate(*ac, start, a.inputs, so);
    th.WriteCsv(OutFile(a, "time_history.csv"));
    std::printf("simulated %.3f s: %ld steps, %ld residual and %ld Jacobian evaluations, %.3f s wall\n",
                a.duration, th.stats.steps, th.stats.residual_evaluations,
                th.stats.jacobian_evaluations, th.stats.wall_seconds);
    std::printf("  wrote %s\n", OutFile(a, "time_history.csv").c_str());
    return 0;
  }
  const colibri::TrimResult t = DoTrim(*ac, d, a);
  if (a.command == "linearize") {
    colibri::LinearizeOptions lo;
    lo.inputs = a.effector_inputs ? colibri::LinearizeOptions::Inputs::kEffectors
                                  : colibri::LinearizeOptions::Inputs::kPilot;
    lo.outputs = a.outputs;
    lo.bare_airframe = a.bare;
    lo.drop_states = a.drop;
    lo.drop_neutral = a.drop_neutral;
    lo.quasi_static = a.quasi_static;
    lo.quasi_static_rotors = a.quasi_static_rotors;
    lo.periodic = a.trim.periodic;
    if (a.multiblade) lo.periodic.coordinates = colibri::BladeCoordinates::kMultiblade;
    const colibri::LinearModel lm = colibri::Linearize(*ac, t.op, lo);
    colibri::WriteLinearModelJson(*ac, lm, OutFile(a, "linear_model.json"));
    colibri::WriteLinearModelCsv(lm, OutFile(a, "linear_model"));
    colibri::WriteLinearModelMat(lm, OutFile(a, "linear_model.mat"));
    std::printf("linear model: %zu states, %zu inputs, %zu outputs (%s)\n", lm.states.size(),
                lm.inputs.size(), lm.outputs.size(), a.bare ? "bare airframe" : "with SAS");
    std::printf("  %14s %14s %12s %10s  dominant states\n", "Re", "Im", "freq[rad/s]", "damping");
    for (const auto& m : lm.modes) {
      std::printf("  %14.6f %14.6f %12.5f %10.5f ", m.eigenvalue.real(), m.eigenvalue.imag(),
                  m.frequency, m.damping);
      for (const auto& s : m.dominant_states) std::printf(" %s", s.c_str());
      std::printf("\n");
    }
    std::printf("  wrote %s, linear_model_{A,B,C,D}.csv and linear_model.mat\n",
                OutFile(a, "linear_model.json").c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  try {
    a = Parse(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "colibri: %s\n", e.what());
    return 2;
  }
  try {
    return Run(a);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "colibri: error: %s\n", e.what());
    return 1;
  }
}
