#include "values.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace colibri_cli {
namespace {

std::string Trimmed(const std::string& s) {
  const size_t b = s.find_first_not_of(' ');
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(' ') - b + 1);
}

// A unit compared as UnitDimension does: a space separates factors like '*'.
std::string Normalized(std::string u) {
  for (char& c : u)
    if (c == ' ') c = '*';
  return u;
}

struct EnvSetting {
  const char* name;
  colibri::Dimension dimension;
  const char* meaning;
};

const std::vector<EnvSetting>& EnvSettings() {
  using colibri::Dimension;
  static const std::vector<EnvSetting> s = {
      {"env.delta_isa", Dimension::kTemperatureDifference, "ISA temperature offset"},
      {"env.density", Dimension::kDensity, "fixed air density (replaces the ISA)"},
      {"env.altitude", Dimension::kLength, "altitude of the datum z = 0"},
      {"env.gravity", Dimension::kAcceleration, "gravity"},
  };
  return s;
}

}  // namespace

void SplitQuantity(const std::string& text, const std::string& option, double* number,
                   std::string* unit) {
  const std::string t = Trimmed(text);
  const char* begin = t.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (end == begin)
    throw UsageError("option " + option + ": '" + text + "' is not a number (with an optional unit)");
  if (!std::isfinite(v)) throw UsageError("option " + option + ": '" + text + "' is not finite");
  *number = v;
  *unit = Trimmed(std::string(end));
}

double Quantity(const std::string& text, colibri::Dimension d, const std::string& option) {
  double v = 0.0, si = 0.0;
  std::string unit;
  SplitQuantity(text, option, &v, &unit);
  if (!colibri::ConvertToSi(v, unit, d, &si))
    throw UsageError("option " + option + ": '" + text + "' has unit '" + unit +
                     "'; accepted: " + colibri::AcceptedUnits(d) + " (or none, for " +
                     colibri::SiUnit(d) + ")");
  return si;
}

NamedValue ParseNamedValue(const std::string& text, const std::string& option) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos || Trimmed(text.substr(0, eq)).empty())
    throw UsageError("option " + option + ": expected NAME=VALUE[UNIT], got '" + text + "'");
  NamedValue v;
  v.option = option;
  v.text = text;
  v.name = Trimmed(text.substr(0, eq));
  SplitQuantity(text.substr(eq + 1), option + " " + v.name, &v.number, &v.unit);
  return v;
}

double ValueIn(const NamedValue& v, const std::string& declared_unit) {
  if (v.unit.empty()) return v.number;
  colibri::Dimension d;
  double factor = 1.0;
  const std::string shown = declared_unit.empty() ? "-" : declared_unit;
  if (colibri::UnitDimension(declared_unit, &d, &factor)) {
    double si = 0.0;
    if (colibri::ConvertToSi(v.number, v.unit, d, &si)) return si / factor;
    throw UsageError("option " + v.option + " " + v.text + ": '" + v.unit + "' is not a unit of " +
                     v.name + " [" + shown + "]; accepted: " + colibri::AcceptedUnits(d) +
                     " (or none, for " + shown + ")");
  }
  // A unit of no known dimension ("N", "N m"): only its own spelling.
  if (Normalized(v.unit) == Normalized(declared_unit)) return v.number;
  throw UsageError("option " + v.option + " " + v.text + ": '" + v.unit + "' is not a unit of " +
                   v.name + " [" + shown + "]; accepted: " + shown + " (or none)");
}

void RequireName(const colibri::Aircraft& ac, const std::string& name, unsigned kinds,
                 const std::string& option, const std::vector<std::string>& extra) {
  if (((kinds & kState) && ac.FindState(name) >= 0) ||
      ((kinds & kInput) && ac.FindInput(name) >= 0) ||
      ((kinds & kParam) && ac.FindParam(name) >= 0) ||
      ((kinds & kOutput) && ac.FindOutput(name) >= 0))
    return;
  for (const auto& e : extra)
    if (e == name) return;
  // A name of the wrong kind: say what it is.
  if (!(kinds & kParam) && ac.FindParam(name) >= 0)
    throw UsageError("option " + option + ": '" + name + "' is a parameter" +
                     (option == "--fix" ? ": parameters are held at their values unless --free frees them"
                                        : ", not what " + option + " takes"));
  if (!(kinds & kOutput) && ac.FindOutput(name) >= 0 && ac.FindState(name) < 0)
    throw UsageError("option " + option + ": '" + name + "' is a derived output, not what " +
                     option + " takes" +
                     (option == "--set" ? " (--target NAME=VALUE makes the trim reach an output value)"
                                        : ""));
  if (!(kinds & kState) && ac.FindState(name) >= 0)
    throw UsageError("option " + option + ": '" + name + "' is a state, not what " + option +
                     " takes");
  std::vector<std::string> kind_names, candidates = extra;
  if (kinds & kState) {
    kind_names.push_back("state");
    for (int i = 0; i < ac.num_states(); ++i) candidates.push_back(ac.state(i).name);
  }
  if (kinds & kInput) {
    kind_names.push_back("input");
    for (int i = 0; i < ac.num_inputs(); ++i) candidates.push_back(ac.input(i).name);
  }
  if (kinds & kParam) {
    kind_names.push_back("parameter");
    for (int i = 0; i < ac.num_params(); ++i) candidates.push_back(ac.param(i).name);
  }
  if (kinds & kOutput) {
    kind_names.push_back("output");
    for (int i = 0; i < ac.num_outputs(); ++i) candidates.push_back(ac.output(i).name);
  }
  std::string what;
  for (size_t k = 0; k < kind_names.size(); ++k)
    what += (k == 0 ? "" : (k + 1 == kind_names.size() ? " or " : ", ")) + kind_names[k];
  throw UsageError("option " + option + ": no " + what + " named '" + name + "'" +
                   colibri::SuggestNames(name, candidates, "'colibri info AIRCRAFT' lists them"));
}

const std::vector<std::string>& EnvironmentNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& s : EnvSettings()) n.push_back(s.name);
    return n;
  }();
  return names;
}

bool IsEnvironmentName(const std::string& name) { return name.rfind("env.", 0) == 0; }

void ApplyEnvironment(const Args& a, colibri::Environment* env) {
  for (const NamedValue& v : a.sets) {
    if (!IsEnvironmentName(v.name)) continue;
    const EnvSetting* s = nullptr;
    for (const auto& e : EnvSettings())
      if (v.name == e.name) s = &e;
    if (!s)
      throw UsageError("option --set: no environment setting named '" + v.name + "'" +
                       colibri::SuggestNames(v.name, EnvironmentNames(),
                                             "they are env.delta_isa, env.density, env.altitude, env.gravity"));
    double si = 0.0;
    if (!colibri::ConvertToSi(v.number, v.unit, s->dimension, &si))
      throw UsageError("option --set " + v.text + ": '" + v.unit + "' is not a unit of " + v.name +
                       " [" + colibri::SiUnit(s->dimension) + "]; accepted: " +
                       colibri::AcceptedUnits(s->dimension) + " (or none, for " +
                       colibri::SiUnit(s->dimension) + ")");
    if (v.name == "env.delta_isa") env->delta_isa = si;
    else if (v.name == "env.altitude") env->datum_altitude = si;
    else if (v.name == "env.density") {
      if (!(si > 0.0))
        throw UsageError("option --set " + v.text + ": the air density must be > 0 kg/m^3");
      env->fixed_density = si;
    } else if (v.name == "env.gravity") {
      if (!(si > 0.0)) throw UsageError("option --set " + v.text + ": gravity must be > 0 m/s^2");
      env->gravity = si;
    }
  }
  if (!a.wind.empty()) {
    if (a.wind.size() != 3)
      throw UsageError("option --wind: expected three components N,E,D, got " +
                       std::to_string(a.wind.size()));
    const char* axis[] = {"north", "east", "down"};
    for (int k = 0; k < 3; ++k)
      env->wind_ned[k] = Quantity(a.wind[k], colibri::Dimension::kVelocity,
                                  std::string("--wind (") + axis[k] + ")");
  }
  // The ISA is used unless a density is fixed: its temperature at the datum
  // must stay positive, and it is defined to 20 km.
  if (env->fixed_density <= 0.0) {
    constexpr double kIsaTop = 20000.0;
    if (env->datum_altitude > kIsaTop)
      throw UsageError("option --set env.altitude: " + std::to_string(env->datum_altitude) +
                       " m is above the 20 km the ISA model covers (set env.density instead)");
    const double rho = colibri::IsaDensity(env->datum_altitude, env->delta_isa);
    if (!(rho > 0.0) || !std::isfinite(rho))
      throw UsageError("option --set env.delta_isa: ISA " + std::to_string(env->delta_isa) +
                       " K gives no positive air temperature at the datum altitude " +
                       std::to_string(env->datum_altitude) + " m");
  }
}

std::string DescribeEnvironment(const colibri::Environment& env) {
  std::ostringstream os;
  os.precision(6);
  os << "environment: gravity " << env.gravity << " m/s^2; air: ";
  if (env.fixed_density > 0.0)
    os << "fixed density " << env.fixed_density << " kg/m^3";
  else
    os << "ISA " << (env.delta_isa < 0.0 ? "- " : "+ ") << std::abs(env.delta_isa)
       << " K, datum altitude " << env.datum_altitude << " m (density "
       << colibri::IsaDensity(env.datum_altitude, env.delta_isa) << " kg/m^3 at z = 0)";
  os << "; wind (N, E, D) (" << env.wind_ned[0] << ", " << env.wind_ned[1] << ", "
     << env.wind_ned[2] << ") m/s\n";
  return os.str();
}

}  // namespace colibri_cli
