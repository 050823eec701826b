#include "options.hpp"

#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>
#include <sstream>
#include <utility>

#include "values.hpp"

namespace colibri_cli {
namespace {

using colibri::Dimension;

// Our own checks of a value, reported by CLI11 like its own.
template <class F>
void Checked(F&& f) {
  try {
    f();
  } catch (const UsageError& e) {
    throw CLI::ValidationError(e.what());
  } catch (const colibri::ConfigError& e) {
    throw CLI::ValidationError(e.what());
  }
}

// CLI11's help, with "usage:" and a command's summary (the first line of
// its description) in the list of commands.
class HelpFormatter : public CLI::Formatter {
 public:
  HelpFormatter() {
    label("Usage", "usage");
    column_width(34);
  }
  std::string make_subcommand(const CLI::App* sub) const override {
    const std::string& d = sub->get_description();
    std::stringstream out;
    CLI::detail::format_help(out, sub->get_display_name(true), d.substr(0, d.find('\n')),
                             get_column_width());
    return out.str();
  }
};

// Checks of plain numbers, with messages that say what is expected.
CLI::Validator Positive() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(s.c_str(), &end);
        if (end == s.c_str() || *end != '\0' || !(v > 0.0) || !std::isfinite(v))
          return "expected a number > 0, got '" + s + "'";
        return "";
      },
      "");
}
CLI::Validator Count() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos)
          return "expected a non-negative integer, got '" + s + "'";
        return "";
      },
      "");
}

std::string UnitsHelp(Dimension d) {
  return "[" + colibri::SiUnit(d) + "; units: " + colibri::AcceptedUnits(d) + "]";
}

// An option holding one value of a fixed dimension, converted to SI.
// `positive`: the value must be > 0.
CLI::Option* AddQuantity(CLI::App* app, const std::string& name, double* out, Dimension d,
                         const std::string& help, bool* given = nullptr, bool positive = false) {
  return app
      ->add_option_function<std::string>(
          name,
          [=](const std::string& s) {
            Checked([&] {
              const double v = Quantity(s, d, name);
              if (positive && !(v > 0.0))
                throw UsageError("option " + name + ": must be > 0 " + colibri::SiUnit(d) +
                                 ", got '" + s + "'");
              *out = v;
            });
            if (given) *given = true;
          },
          help + " " + UnitsHelp(d))
      ->option_text("V[UNIT]");
}

// A repeatable option: one value per occurrence, in command-line order.
CLI::Option* AddRepeated(CLI::App* app, const std::string& name, std::vector<std::string>* out,
                         const std::string& text, const std::string& help) {
  return app->add_option(name, *out, help)->allow_extra_args(false)->option_text(text);
}

// A choice among named values: the names are the set CLI11 checks against;
// the default shown is the name of *out's value when the option is defined.
template <class T>
CLI::Option* AddChoice(CLI::App* app, const std::string& name, T* out,
                       const std::map<std::string, T>& choices, const std::string& help) {
  std::vector<std::string> names;
  std::string fallback;
  for (const auto& [k, v] : choices) {
    names.push_back(k);
    if (v == *out) fallback = k;
  }
  std::string text;
  for (const auto& n : names) text += (text.empty() ? "" : "|") + n;
  return app
      ->add_option_function<std::string>(
          name, [out, choices](const std::string& s) { *out = choices.at(s); },
          help + " (default " + fallback + ")")
      ->check(CLI::IsMember(names))
      ->option_text(text);
}

// A default value as the help shows it.
std::string Default(double v) {
  std::ostringstream os;
  os << " (default " << v << ")";
  return os.str();
}

void AddAircraft(CLI::App* app, Args& a, bool required) {
  app->add_option("AIRCRAFT", a.file, "aircraft description (URDF with colibri: elements)")
      ->required(required)
      ->option_text("FILE.urdf");
}

void AddConditionOptions(CLI::App* app, Args& a) {
  const char* g = "flight condition (default: the file's <colibri:flight_condition>)";
  auto& fc = a.trim.condition;
  auto* hover = app->add_flag_callback(
                       "--hover",
                       [&a] {
                         a.condition_given = true;
                         a.trim.condition.airspeed = 0.0;
                       },
                       "hover")
                    ->group(g);
  auto* speed = AddQuantity(app, "--speed", &fc.airspeed, Dimension::kVelocity, "airspeed",
                            &a.condition_given)
                    ->group(g);
  hover->excludes(speed);
  AddQuantity(app, "--climb-rate", &fc.climb_rate, Dimension::kVelocity, "rate of climb",
              &a.condition_given)
      ->group(g);
  AddQuantity(app, "--sideslip", &fc.sideslip, Dimension::kAngle, "sideslip angle",
              &a.condition_given)
      ->group(g);
  AddQuantity(app, "--turn-rate", &fc.turn_rate, Dimension::kAngularVelocity, "turn rate",
              &a.condition_given)
      ->group(g);
  AddQuantity(app, "--heading", &fc.heading, Dimension::kAngle,
              "heading (course in forward flight)", &a.condition_given)
      ->group(g);
  AddQuantity(app, "--altitude", &fc.altitude, Dimension::kLength, "altitude",
              &a.condition_given)
      ->group(g);
}

void AddTrimProblemOptions(CLI::App* app, Args& a, bool solving) {
  const char* g = "trim problem";
  // Values are parsed (number, unit) here and converted once the aircraft
  // says what unit each name has (values.cpp).
  auto named = [app](const char* option, std::vector<NamedValue>* out, const std::string& help) {
    return app
        ->add_option_function<std::vector<std::string>>(
            option,
            [out, option](const std::vector<std::string>& all) {
              for (const auto& s : all) Checked([&] { out->push_back(ParseNamedValue(s, option)); });
            },
            help)
        ->allow_extra_args(false)
        ->option_text("NAME=VALUE[UNIT] (repeatable)");
  };
  named("--target", &a.targets, "add an equation NAME = VALUE (a state or output)")->group(g);
  AddRepeated(app, "--free", &a.trim.free, "NAME (repeatable)",
              "add an unknown (a given state, an input or a parameter)")
      ->group(g);
  AddRepeated(app, "--fix", &a.trim.fixed, "NAME (repeatable)",
              "hold a state or input at its initial value (see --set)")
      ->group(g);
  named("--set", &a.sets,
        "set an input's, parameter's or state's initial value, or the environment:\n"
        "env.delta_isa [K], env.density [kg/m^3, replaces the ISA], env.altitude\n"
        "[m, of the datum z = 0], env.gravity [m/s^2]; e.g. --set motor1.voltage=14\n"
        "--fix motor1.voltage, --set rotor1.omega=1750rpm, --set env.delta_isa=20")
      ->group(g);
  app->add_flag("--free-climb-rate", a.trim.free_climb_rate,
                "leave the climb rate free (drop the vertical-position row)")
      ->group(g);
  AddRepeated(app, "--free-derivative", &a.trim.free_derivatives, "STATE (repeatable)",
              "leave this state's derivative free (a slowly drifting state: state of charge,\n"
              "fuel, a slow climb); the trim reports the derivative")
      ->group(g);
  if (solving)
    app->add_option("--tolerance", a.trim.tolerance,
                    "convergence tolerance on the scaled residual" + Default(a.trim.tolerance))
        ->check(Positive())
        ->option_text("T")
        ->group(g);
}

void AddEnvironmentOptions(CLI::App* app, Args& a) {
  app->add_option("--wind", a.wind,
                  "steady wind, velocity of the air mass in NED axes " +
                      UnitsHelp(Dimension::kVelocity) + ",\ne.g. --wind 5kt,0,0 (the file's "
                      "<colibri:environment> otherwise); see --set env.*")
      ->delimiter(',')
      ->expected(3)
      ->option_text("N,E,D")
      ->group("environment");
}

void AddPeriodicOptions(CLI::App* app, Args& a) {
  const char* g = "individual-blade rotors (azimuth clocks; docs/theory.md)";
  app->add_option("--harmonics", a.trim.periodic.harmonics,
                  "harmonics per blade state in the periodic trim/model" +
                      Default(a.trim.periodic.harmonics))
      ->check(Count())
      ->option_text("H")
      ->group(g);
  app->add_option("--azimuth-points", a.trim.periodic.azimuth_points,
                  "samples per rotor revolution" + Default(a.trim.periodic.azimuth_points))
      ->check(Count())
      ->option_text("M")
      ->group(g);
  AddChoice<colibri::AveragingRule>(
      app, "--averaging", &a.trim.periodic.averaging,
      {{"own", colibri::AveragingRule::kOwnRevolution},
       {"window", colibri::AveragingRule::kReportWindow}},
      "'own': each rotor over its own revolution; 'window': the report's (slowest\n"
      "rotor's revolution, fastest rotor's step)")
      ->group(g);
}

void AddOutputOptions(CLI::App* app, Args& a) {
  app->add_option("--out", a.out, "folder for the result files (default " + a.out + ")")
      ->option_text("DIR")
      ->group("output");
  AddChoice<ProgressMode>(app, "--progress", &a.progress,
                          {{"auto", ProgressMode::kAuto},
                           {"always", ProgressMode::kAlways},
                           {"never", ProgressMode::kNever}},
                                  "progress of long runs on stderr; 'auto': when stderr is a terminal")
      ->group("output");
}

void AddSimulateOptions(CLI::App* app, Args& a) {
  const char* g = "inputs and recording";
  app->add_option_function<std::vector<std::string>>(
         "--input",
         [&a](const std::vector<std::string>& all) {
           for (const auto& s : all)
             try {
               a.inputs.push_back(colibri::InputSignal::Parse(s));
             } catch (const colibri::ConfigError& e) {
               throw CLI::ValidationError(std::string("option --input: ") + e.what());
             }
         },
         "a signal added to the trim value of CHANNEL (a pilot input or a parameter);\n"
         "KIND: step pulse doublet 3211 sweep ramp")
      ->allow_extra_args(false)
      ->option_text("CHANNEL:KIND:AMPLITUDE[:START[:DURATION]] (repeatable)")
      ->group(g);
  AddRepeated(app, "--input-file", &a.input_files, "FILE.csv (repeatable)",
              "first column time, one column per channel (values added to the trim)")
      ->group(g);
  AddQuantity(app, "--duration", &a.duration, Dimension::kTime,
              "simulated time" + Default(a.duration),
              nullptr, true)
      ->group(g);
  app->add_option("--rate", a.rate, "output rate [Hz]" + Default(a.rate))
      ->check(Positive())
      ->option_text("HZ")
      ->group(g);
  AddRepeated(app, "--output", &a.outputs, "NAME (repeatable)", "also record a derived output")
      ->group(g);
  app->add_option("--initial", a.initial,
                  "start from the states and inputs of an earlier trim.json (algebraic states\n"
                  "are made consistent) instead of trimming; states it lacks are taken at their\n"
                  "declared initial values if its free derivatives or --free-derivative name them")
      ->option_text("TRIM.json")
      ->group(g);
  app->add_flag("--stream", a.stream,
                "write the history sample by sample to DIR/time_history.mat (MAT 7.3, HDF5:\n"
                "MATLAB and h5py read it) and hold nothing in memory; no CSV is written.\n"
                "Without it: DIR/time_history.csv and time_history.mat (MAT 5, scipy reads it)")
      ->group(g);
  AddQuantity(app, "--azimuth-step", &a.azimuth_step, Dimension::kAngle,
              "largest step as an azimuth increment of the fastest individual-blade\n"
              "rotor (default 10deg)", nullptr, true)
      ->group(g);
}

void AddLinearizeOptions(CLI::App* app, Args& a) {
  const char* g = "linear model";
  AddChoice<bool>(app, "--inputs", &a.effector_inputs, {{"pilot", false}, {"effectors", true}},
                  "inputs of the model")
      ->group(g);
  AddRepeated(app, "--output", &a.outputs, "NAME (repeatable)",
              "an output row: any state or derived output")
      ->group(g);
  app->add_flag("--bare", a.bare, "bare airframe (SAS disengaged)")->group(g);
  AddRepeated(app, "--drop", &a.drop, "STATE (repeatable)",
              "leave out a neutral state (position, heading, azimuth: one nothing depends on)")
      ->group(g);
  app->add_flag("--drop-neutral", a.drop_neutral, "leave out every neutral state")->group(g);
  AddRepeated(app, "--quasi-static", &a.quasi_static, "NAME|PREFIX. (repeatable)",
              "residualize a fast state, or every state of a prefix such as 'rotor1.'")
      ->group(g);
  app->add_flag("--quasi-static-rotors", a.quasi_static_rotors,
                "residualize every blade coordinate (quasi-static rotors)")
      ->group(g);
  AddChoice<bool>(app, "--coordinates", &a.multiblade,
                  {{"harmonics", false}, {"multiblade", true}},
                  "blade coordinates of a periodic model ('multiblade': rotors with 3 or more\n"
                  "blades)")
      ->group(g);
}

const char* kUnitsFooter =
    "Values are SI unless a unit follows the number (20kt, 5deg, 3000rpm, 14000mV); a --set or\n"
    "--target value without a unit is in the unit the named quantity declares ('colibri info'\n"
    "lists the states' units; inputs and parameters are SI). Exit status: 0 done, 1 run-time or\n"
    "description error, 2 bad command line.";

}  // namespace

void DefineCommands(CLI::App& app, Args& a) {
  app.formatter(std::make_shared<HelpFormatter>());
  app.set_help_flag("-h,--help", "print this help and exit");
  app.set_version_flag("--version", std::string("colibri ") + colibri::kVersion,
                       "print the version and exit");
  app.footer("'colibri COMMAND --help' lists the options of a command.");
  app.require_subcommand(0, 1);  // one command; a second command name is an extra argument

  CLI::App* trim = app.add_subcommand(
      "trim", "solve a steady flight condition (Ceres); writes DIR/trim.json");
  AddAircraft(trim, a, true);
  AddConditionOptions(trim, a);
  AddTrimProblemOptions(trim, a, true);
  AddEnvironmentOptions(trim, a);
  AddPeriodicOptions(trim, a);
  AddOutputOptions(trim, a);

  CLI::App* sim = app.add_subcommand(
      "simulate",
      "time response from the trim to pilot inputs; writes DIR/time_history.csv\n"
      "Trims (or starts from --initial), then integrates (IDA) with the given inputs added to\n"
      "the trim inputs; writes DIR/trim.json, DIR/time_history.csv (time, every state, input\n"
      "and requested output; units on the second line) and DIR/time_history.mat (MAT 5); with\n"
      "--stream only DIR/time_history.mat, written as the run goes (MAT 7.3).");
  AddAircraft(sim, a, true);
  AddSimulateOptions(sim, a);
  AddConditionOptions(sim, a);
  AddTrimProblemOptions(sim, a, true);
  AddEnvironmentOptions(sim, a);
  AddPeriodicOptions(sim, a);
  AddOutputOptions(sim, a);

  CLI::App* lin = app.add_subcommand(
      "linearize",
      "linear model about the trim; writes DIR/linear_model.json, .csv and .mat\n"
      "Trims, then linearizes about the trim; writes DIR/trim.json and DIR/linear_model.json\n"
      "(A, B, C, D, eigenvalues), linear_model_{A,B,C,D}.csv and linear_model.mat (MATLAB).");
  AddAircraft(lin, a, true);
  AddLinearizeOptions(lin, a);
  AddConditionOptions(lin, a);
  AddTrimProblemOptions(lin, a, true);
  AddEnvironmentOptions(lin, a);
  AddPeriodicOptions(lin, a);
  AddOutputOptions(lin, a);

  CLI::App* info = app.add_subcommand(
      "info",
      "list blocks, states, inputs, effectors, outputs, environment and the trim problem\n"
      "Lists blocks, states, inputs, parameters, outputs, couplings, effectors and the\n"
      "environment in effect, and the trim problem of the flight condition (the file's, or the\n"
      "options'); a problem that is not square is explained: which unknowns or equations are\n"
      "surplus and which --fix, --free or --target would make it square.");
  AddAircraft(info, a, true);
  AddConditionOptions(info, a);
  AddTrimProblemOptions(info, a, false);
  AddEnvironmentOptions(info, a);
  AddPeriodicOptions(info, a);

  CLI::App* plugins = app.add_subcommand(
      "plugins",
      "list the plugins found, where, their models, kinds and parameters\n"
      "Lists the folders searched for plugins (COLIBRI_PLUGIN_PATH, the plugin folder next to\n"
      "libcolibri, the aircraft file's folder if given), the propulsion models and component\n"
      "kinds found with their parameters — read from each library's manifest, running no\n"
      "plugin code — and libraries that could not be used.");
  AddAircraft(plugins, a, false);
  plugins->footer(
      "docs/plugins.md describes where plugins are looked for (COLIBRI_PLUGIN_PATH among them).");

  app.add_subcommand(
      "elements",
      "print every description element, attribute and parameter (Markdown)\n"
      "Prints the reference of the description format from the component registry: each\n"
      "element the built-in kinds read, its attributes, its parameters with SI unit, default\n"
      "and rule, and its children (docs/elements.md is this output). Plugins' elements:\n"
      "'colibri plugins'.");

  for (CLI::App* c : {trim, sim, lin, info}) c->footer(kUnitsFooter);
  // 'colibri help [COMMAND]' as well as 'colibri [COMMAND] --help' (not listed).
  app.add_subcommand("help", "")
      ->group("")
      ->add_option("COMMAND", a.help_topic)
      ->check(CLI::IsMember({"trim", "simulate", "linearize", "info", "plugins", "elements"}));
}

std::string ParseErrorMessage(const CLI::App& app, const CLI::ParseError& e) {
  const std::vector<CLI::App*> subs = app.get_subcommands();
  const CLI::App* sub = subs.empty() ? nullptr : subs.front();
  const std::string who = sub ? "colibri " + sub->get_name() : "colibri";
  const std::string see = sub ? " (see 'colibri " + sub->get_name() + " --help')"
                              : " (see 'colibri --help')";
  if (dynamic_cast<const CLI::ExtrasError*>(&e)) {
    const std::vector<std::string> rest = sub ? sub->remaining() : app.remaining();
    const std::string first = rest.empty() ? "" : rest.front();
    if (!first.empty() && first[0] == '-') return who + ": unknown option '" + first + "'" + see;
    if (!sub) return who + ": unknown command '" + first + "'" + see;
    return who + ": unexpected argument '" + first + "' (one aircraft file only)" + see;
  }
  return who + ": " + e.what() + see;
}

}  // namespace colibri_cli
