#include "commands.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "progress_line.hpp"
#include "values.hpp"

namespace colibri_cli {
namespace {

// ---- names and values checked against the aircraft ---------------------------

// Every name an option gives, checked before anything is solved, so that a
// typo is reported with the nearest names (exit 2) and not deep in a solver.
void CheckNames(const Args& a, const colibri::Aircraft& ac) {
  for (const NamedValue& v : a.sets)
    if (!IsEnvironmentName(v.name)) RequireName(ac, v.name, kState | kInput | kParam, "--set");
  for (const NamedValue& v : a.targets) RequireName(ac, v.name, kState | kOutput, "--target");
  for (const auto& n : a.trim.free) RequireName(ac, n, kState | kInput | kParam, "--free");
  for (const auto& n : a.trim.fixed) RequireName(ac, n, kState | kInput, "--fix");
  for (const auto& n : a.trim.free_derivatives) RequireName(ac, n, kState, "--free-derivative");
  if (a.command == "simulate") {
    for (const auto& n : a.outputs) RequireName(ac, n, kOutput, "--output");
  } else if (a.command == "linearize") {
    for (const auto& n : a.outputs) RequireName(ac, n, kState | kOutput, "--output");
    for (const auto& n : a.drop) RequireName(ac, n, kState, "--drop");
  }
  for (const auto& s : a.inputs) RequireName(ac, s.channel, kInput | kParam, "--input");
}

// The declared unit of the state, input or parameter `name` (one exists).
const std::string& UnitOf(const colibri::Aircraft& ac, const std::string& name) {
  if (const int i = ac.FindInput(name); i >= 0) return ac.input(i).unit;
  if (const int q = ac.FindParam(name); q >= 0) return ac.param(q).unit;
  return ac.state(ac.StateIndex(name)).unit;
}

// The --target equations in the units of the states and outputs they name.
void ResolveTargets(Args& a, const colibri::Aircraft& ac) {
  a.trim.targets.clear();
  for (const NamedValue& v : a.targets) {
    const int i = ac.FindState(v.name);
    const std::string& unit = i >= 0 ? ac.state(i).unit : ac.output(ac.OutputIndex(v.name)).unit;
    a.trim.targets.emplace_back(v.name, ValueIn(v, unit));
  }
}

// ---- trim ----------------------------------------------------------------------

std::string OutFile(const Args& a, const char* name) {
  std::filesystem::create_directories(a.out);
  return (std::filesystem::path(a.out) / name).string();
}

colibri::TrimResult DoTrim(const colibri::Aircraft& ac, const colibri::AircraftDescription& d,
                           Args& a, ProgressLine& progress) {
  if (!a.condition_given) a.trim.condition = d.flight_condition;  // the description's default
  a.trim.throw_on_failure = false;
  a.trim.progress = progress.Callback();
  ResolveTargets(a, ac);
  colibri::OperatingPoint guess = ac.DefaultOperatingPoint();
  bool guessed = false;
  for (const NamedValue& v : a.sets) {
    if (IsEnvironmentName(v.name)) continue;  // applied to the environment
    const double value = ValueIn(v, UnitOf(ac, v.name));
    if (int i = ac.FindInput(v.name); i >= 0) guess.u[i] = value;
    else if (int q = ac.FindParam(v.name); q >= 0) guess.p[q] = value;
    else guess.x[ac.StateIndex(v.name)] = value;
    guessed = true;
  }
  colibri::TrimResult t = colibri::Trim(ac, a.trim, guessed ? &guess : nullptr);
  progress.Clear();
  colibri::WriteTrimJson(ac, t, OutFile(a, "trim.json"));
  std::printf("%s\n", t.message.c_str());
  const Eigen::VectorXd y = colibri::RevolutionAveragedOutputs(ac, t.op);
  if (ac.periodic())
    std::printf("  (individual-blade rotors: loads averaged over each rotor's revolution)\n");
  std::printf("  %-10s %12s %10s %12s %12s %12s %10s\n", "rotor", "omega[rad/s]", "rpm",
              "thrust[N]", "torque[N m]", "power[W]", "CT/sigma");
  for (int b = 0; b < ac.num_blocks(); ++b) {
    const std::optional<colibri::RotorFacts>& rf = ac.block(b).facts().rotor;
    if (!rf) continue;  // the rotors: the blocks that declare RotorFacts
    const std::string& n = ac.block(b).name();
    std::printf("  %-10s %12.4f %10.1f %12.5f %12.6f %12.3f %10.5f\n", n.c_str(),
                y[ac.OutputIndex(n + ".omega")], y[ac.OutputIndex(n + ".rpm")],
                t.op.x[ac.StateIndex(rf->thrust_state)], t.op.x[ac.StateIndex(rf->torque_state)],
                y[ac.OutputIndex(n + ".power")], y[ac.OutputIndex(n + ".ct_over_sigma")]);
  }
  if (ac.FindState("body.phi") >= 0)
    std::printf("  attitude: phi %.6f rad, theta %.6f rad, psi %.6f rad\n",
                t.op.x[ac.StateIndex("body.phi")], t.op.x[ac.StateIndex("body.theta")],
                t.op.x[ac.StateIndex("body.psi")]);
  std::printf("  inputs:");
  for (int i = 0; i < ac.num_inputs(); ++i)
    std::printf(" %s=%.6f", ac.input(i).name.c_str(), t.op.u[i]);
  std::printf("\n");
  if (!t.free_derivatives.empty()) {
    std::printf("  free derivatives:");
    for (const auto& [name, rate] : t.free_derivatives) {
      const std::string& unit = ac.state(ac.StateIndex(name)).unit;
      const bool compound = unit.find('/') != std::string::npos || unit.find(' ') != std::string::npos;
      const std::string per_s = unit.empty() || unit == "-" ? "1/s"
                                : compound                  ? "(" + unit + ")/s"
                                                            : unit + "/s";
      std::printf(" d/dt %s = %.6g %s;", name.c_str(), rate, per_s.c_str());
    }
    std::printf("\n");
  }
  std::printf("  wrote %s\n", OutFile(a, "trim.json").c_str());
  if (!t.converged) throw colibri::SolverError(t.message);
  return t;
}

// ---- info, linearize helpers -----------------------------------------------------

// Whether some SAS of the aircraft is engaged at `op` — some block's feedback
// switch (BlockFacts::engage_param) non-zero: what a bare-airframe model removes.
bool SasEngaged(const colibri::Aircraft& ac, const colibri::OperatingPoint& op) {
  for (int b = 0; b < ac.num_blocks(); ++b)
    if (const std::string& param = ac.block(b).facts().engage_param; !param.empty())
      if (op.p[ac.ParamIndex(param)] != 0.0) return true;
  return false;
}

// "mass ..." and, when blocks other than the airframe carry mass (an
// individual-blade rotor's blades), where it is: the sum of what the blocks
// declare (BlockFacts::carried_mass), as trim.json's "mass".
void PrintMass(const colibri::AircraftDescription& d, const colibri::Aircraft& ac) {
  struct Carried {
    std::string note;    // what it is (BlockFacts::carried_mass_note)
    double mass = 0.0;   // kg
    std::string blocks;  // " rotor1 rotor2"
  };
  double total = 0.0, airframe = 0.0;
  std::vector<Carried> others;  // by note, in the order of the blocks
  for (int b = 0; b < ac.num_blocks(); ++b) {
    const colibri::BlockFacts& f = ac.block(b).facts();
    total += f.carried_mass;
    if (f.airframe) {
      airframe += f.carried_mass;
      continue;
    }
    if (f.carried_mass == 0.0) continue;
    auto it = std::find_if(others.begin(), others.end(),
                           [&](const Carried& c) { return c.note == f.carried_mass_note; });
    if (it == others.end()) it = others.insert(others.end(), Carried{f.carried_mass_note, 0.0, ""});
    it->mass += f.carried_mass;
    it->blocks += " " + ac.block(b).name();
  }
  std::printf("mass %.6g kg, CG in the base frame (%.6g, %.6g, %.6g) m\n", total, d.cg[0], d.cg[1],
              d.cg[2]);
  if (others.empty()) return;
  std::printf("  of which %.6g kg in the URDF links (rigid body, its CG above)", airframe);
  for (const Carried& c : others)
    std::printf(", %.6g kg%s%s owned by%s", c.mass, c.note.empty() ? "" : " of ", c.note.c_str(),
                c.blocks.c_str());
  std::printf("\n");
}

// The options that shape a new trim have no effect when simulate starts from
// a file: refuse them rather than ignore them.
void RequireNoTrimOptions(const Args& a) {
  auto refuse = [](const std::string& option) {
    throw UsageError("option " + option + " has no effect with --initial (the start point is read " +
                     "from the file; trim first, then simulate from it)");
  };
  if (a.condition_given) refuse("--hover/--speed/--climb-rate/--sideslip/--turn-rate/--heading/--altitude");
  if (!a.targets.empty()) refuse("--target");
  if (!a.trim.free.empty()) refuse("--free");
  if (!a.trim.fixed.empty()) refuse("--fix");
  // --free-derivative is allowed: with --initial it names states the file may
  // lack (taken at their declared initial values).
  if (a.trim.free_climb_rate) refuse("--free-climb-rate");
  for (const NamedValue& v : a.sets)
    if (!IsEnvironmentName(v.name)) refuse("--set " + v.name);
}

// ---- plugins (its body is kept as one function: the plugin search owns it) ------

int RunPlugins(const std::string& file) {
  const colibri::PluginRegistry reg(file.empty() ? colibri::PluginRegistry::DefaultSearchPath()
                                                 : colibri::DescriptionPluginSearchPath(file));
  std::printf("%s", colibri::DescribePlugins(reg).c_str());
  return 0;
}

// ---- the commands -------------------------------------------------------------------

int Info(Args& a, const colibri::AircraftDescription& d, const colibri::Aircraft& ac) {
  std::printf("aircraft '%s' from %s (frame %s, base link %s)\n", d.name.c_str(), d.file.c_str(),
              d.frame.c_str(), d.base_link.c_str());
  PrintMass(d, ac);
  std::printf("%s", DescribeEnvironment(ac.environment()).c_str());
  std::printf("%s", ac.Describe().c_str());
  // The effectors: the states blocks declare as such (StateSpec::effector, a mixer's).
  std::string effectors;
  for (int i = 0; i < ac.num_states(); ++i)
    if (ac.state(i).effector) effectors += " " + ac.state(i).name + " [" + ac.state(i).unit + "]";
  if (!effectors.empty()) std::printf("effectors:%s\n", effectors.c_str());
  colibri::TrimSpec spec = a.trim;
  if (!a.condition_given) spec.condition = d.flight_condition;
  ResolveTargets(a, ac);
  spec.targets = a.trim.targets;
  // A problem that is not square is explained (what to fix or free), not an error.
  std::printf("trim problem of the %s flight condition:\n%s",
              a.condition_given ? "given" : "default",
              colibri::DescribeTrimProblem(ac, spec).c_str());
  return 0;
}

int Simulate(Args& a, const colibri::AircraftDescription& d, const colibri::Aircraft& ac) {
  ProgressLine progress(a.progress);
  colibri::OperatingPoint start;
  if (a.initial.empty()) {
    start = DoTrim(ac, d, a, progress).op;
  } else {
    RequireNoTrimOptions(a);
    start = ReadInitial(ac, a.initial, a.trim.free_derivatives);
    colibri::StoreSasReferences(ac, &start);
    std::printf("starting from %s\n", a.initial.c_str());
  }
  colibri::SimulationOptions so;
  so.duration = a.duration;
  so.output_interval = 1.0 / a.rate;
  so.outputs = a.outputs;
  so.progress = progress.Callback();
  so.max_azimuth_step = a.azimuth_step;
  // --stream: each sample goes to a version 7.3 MAT-file as it is taken and
  // nothing is held in memory (docs/results.md); otherwise the history is
  // written at the end as CSV and as a version 5 MAT-file.
  std::unique_ptr<colibri::MatHistoryStream> stream;
  if (a.stream) {
    stream = std::make_unique<colibri::MatHistoryStream>(OutFile(a, "time_history.mat"));
    so.observer = stream.get();
    so.keep_samples = false;
  }
  const colibri::TimeHistory th = colibri::Simulate(ac, start, a.inputs, so);
  progress.Clear();
  std::printf("simulated %.3f s: %ld steps, %ld residual and %ld Jacobian evaluations, %.3f s wall\n",
              a.duration, th.stats.steps, th.stats.residual_evaluations,
              th.stats.jacobian_evaluations, th.stats.wall_seconds);
  if (stream) {
    std::printf("  wrote %s (MAT 7.3, streamed)\n", OutFile(a, "time_history.mat").c_str());
    return 0;
  }
  th.WriteCsv(OutFile(a, "time_history.csv"));
  colibri::WriteTimeHistoryMat(th, OutFile(a, "time_history.mat"));
  std::printf("  wrote %s and time_history.mat\n", OutFile(a, "time_history.csv").c_str());
  return 0;
}

int Linearize(Args& a, const colibri::AircraftDescription& d, const colibri::Aircraft& ac) {
  ProgressLine progress(a.progress);
  const colibri::TrimResult t = DoTrim(ac, d, a, progress);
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
  const colibri::LinearModel lm = colibri::Linearize(ac, t.op, lo);
  colibri::WriteLinearModelJson(ac, lm, OutFile(a, "linear_model.json"));
  colibri::WriteLinearModelCsv(lm, OutFile(a, "linear_model"));
  colibri::WriteLinearModelMat(lm, OutFile(a, "linear_model.mat"));
  // "(with SAS)" only where a SAS is engaged; "(bare airframe)" only where
  // --bare removed one.
  const bool sas = SasEngaged(ac, t.op);
  const char* label = !sas ? "" : (a.bare ? " (bare airframe)" : " (with SAS)");
  std::printf("linear model: %zu states, %zu inputs, %zu outputs%s\n", lm.states.size(),
              lm.inputs.size(), lm.outputs.size(), label);
  std::printf("  %14s %14s %12s %10s  dominant states\n", "Re", "Im", "freq[rad/s]", "damping");
  for (const auto& m : lm.modes) {
    std::printf("  %14.6f %14.6f %12.5f %10.5f ", m.eigenvalue.real(), m.eigenvalue.imag(),
                m.frequency, m.damping);
    for (const auto& s : m.dominant_states) std::printf(" %s", s.c_str());
    std::printf("\n");
  }
  std::printf("  wrote %s, linear_model_{A,B,C,D}.csv and linear_model.mat\n",
              OutFile(a, "linear_model.json").c_str());
  return 0;
}

}  // namespace

int Run(Args& a) {
  if (a.command == "plugins") return RunPlugins(a.file);
  if (a.command == "elements") {
    std::fputs(colibri::DescribeBuiltInElements().c_str(), stdout);
    return 0;
  }
  colibri::AircraftDescription d = colibri::ParseAircraftFile(a.file);
  // Two plugins providing one model, in an order the user set: the one used.
  if (d.plugins)
    for (const auto& w : d.plugins->warnings()) std::fprintf(stderr, "colibri: warning: %s\n", w.c_str());
  // --set env.* and --wind change the description's environment before the
  // aircraft is built from it.
  ApplyEnvironment(a, &d.environment);
  const std::unique_ptr<colibri::Aircraft> ac = colibri::BuildAircraft(d);
  for (const auto& f : a.input_files)
    for (auto& s : colibri::InputSignal::ReadCsv(f)) a.inputs.push_back(s);
  CheckNames(a, *ac);
  if (a.command == "info") return Info(a, d, *ac);
  if (a.command == "simulate") return Simulate(a, d, *ac);
  if (a.command == "linearize") return Linearize(a, d, *ac);
  ProgressLine progress(a.progress);
  DoTrim(*ac, d, a, progress);
  return 0;
}

}  // namespace colibri_cli
