// JSON result files (trim.json, linear_model.json) through nlohmann-json, and
// the linear model's CSV files. The MAT-files are in mat_files.cpp. The file
// formats are documented in docs/results.md.

#include "colibri/io/results.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "colibri/core/block.hpp"
#include "colibri/core/errors.hpp"
#include "colibri/solvers/periodic.hpp"
#include "colibri/version.hpp"

namespace colibri {
namespace {

// Written in insertion order (the order below is the order in the file);
// read with the plain json type, whose objects are looked up by key.
using OrderedJson = nlohmann::ordered_json;
using Json = nlohmann::json;

constexpr double kPi = 3.14159265358979323846;

// JSON has no NaN or infinity: a non-finite number is written as null.
OrderedJson Num(double v) { return std::isfinite(v) ? OrderedJson(v) : OrderedJson(nullptr); }

OrderedJson Header(const char* schema, int version) {
  OrderedJson j = OrderedJson::object();
  j["schema"] = schema;
  j["schema_version"] = version;
  j["colibri_version"] = kVersion;
  return j;
}

void WriteFile(const OrderedJson& j, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw ConfigError("cannot write '" + path + "'");
  // Invalid UTF-8 in a string (a message quoting a file) is replaced, not fatal.
  out << j.dump(2, ' ', false, OrderedJson::error_handler_t::replace) << '\n';
  if (!out) throw ConfigError("error while writing '" + path + "'");
}

OrderedJson Names(const std::vector<std::string>& v) {
  OrderedJson a = OrderedJson::array();
  for (const auto& s : v) a.push_back(s);
  return a;
}

OrderedJson Rows(const Eigen::MatrixXd& m) {
  OrderedJson a = OrderedJson::array();
  for (long i = 0; i < m.rows(); ++i) {
    OrderedJson row = OrderedJson::array();
    for (long j = 0; j < m.cols(); ++j) row.push_back(Num(m(i, j)));
    a.push_back(std::move(row));
  }
  return a;
}

}  // namespace

double FigureOfMerit(double thrust, double power, double density, double disk_area) {
  const double rho_a = density * disk_area;
  if (!(std::isfinite(thrust) && std::isfinite(power) && std::isfinite(rho_a)) || thrust <= 0.0 ||
      power <= 0.0 || rho_a <= 0.0)
    return std::numeric_limits<double>::quiet_NaN();
  return thrust * std::sqrt(thrust) / (std::sqrt(2.0 * rho_a) * power);
}

void WriteTrimJson(const Aircraft& ac, const TrimResult& t, const std::string& path) {
  const OperatingPoint& op = t.op;
  // Individual-blade rotors: outputs averaged over each rotor's revolution.
  const Eigen::VectorXd y = RevolutionAveragedOutputs(ac, op);
  const std::vector<std::string> coef = PeriodicCoefficientNames(ac, op.periodic_harmonics);
  // The revolution mean of a state: its constant harmonic (".h0") when it is
  // periodic and the point carries harmonics, else its value.
  auto mean_state = [&](int i) {
    if (ac.clock_of(i) >= 0 && op.periodic.size() == static_cast<long>(coef.size())) {
      const auto it = std::find(coef.begin(), coef.end(), ac.state(i).name + ".h0");
      if (it != coef.end()) return op.periodic[it - coef.begin()];
    }
    return op.x[i];
  };

  OrderedJson j = Header(kTrimSchema, kTrimSchemaVersion);
  j["converged"] = t.converged;
  j["residual_norm"] = Num(t.residual_norm);
  j["iterations"] = t.iterations;
  j["seconds"] = Num(t.seconds);
  j["message"] = t.message;
  OrderedJson unknowns = OrderedJson::object();
  for (size_t k = 0; k < t.unknown_names.size() && static_cast<long>(k) < t.unknowns.size(); ++k)
    unknowns[t.unknown_names[k]] = Num(t.unknowns[static_cast<long>(k)]);
  j["unknowns"] = std::move(unknowns);
  OrderedJson states = OrderedJson::object(), xdot = OrderedJson::object();
  for (int i = 0; i < ac.num_states(); ++i) {
    states[ac.state(i).name] = Num(op.x[i]);
    xdot[ac.state(i).name] = Num(op.xdot.size() == op.x.size() ? op.xdot[i] : 0.0);
  }
  j["states"] = std::move(states);
  j["state_derivatives"] = std::move(xdot);
  OrderedJson free = OrderedJson::object();
  for (const auto& [name, value] : t.free_derivatives) free[name] = Num(value);
  j["free_derivatives"] = std::move(free);
  OrderedJson inputs = OrderedJson::object();
  for (int i = 0; i < ac.num_inputs(); ++i) inputs[ac.input(i).name] = Num(op.u[i]);
  j["inputs"] = std::move(inputs);
  OrderedJson params = OrderedJson::object();
  for (int q = 0; q < ac.num_params(); ++q) params[ac.param(q).name] = Num(op.p[q]);
  j["parameters"] = std::move(params);

  OrderedJson periodic = OrderedJson::object();
  periodic["harmonics"] = op.periodic_harmonics;
  OrderedJson coefficients = OrderedJson::object();
  for (long k = 0; k < op.periodic.size() && k < static_cast<long>(coef.size()); ++k)
    coefficients[coef[static_cast<size_t>(k)]] = Num(op.periodic[k]);
  periodic["coefficients"] = std::move(coefficients);
  for (int c : ac.clocks()) periodic[ac.state(c).name + " rate"] = Num(op.xdot[c]);
  j["periodic"] = std::move(periodic);

  // Effectors: the states blocks declare as such (StateSpec::effector, a
  // mixer's); mass: what every block carries (BlockFacts::carried_mass — the
  // rigid body's lumped mass, an individual-blade rotor's blades).
  OrderedJson effectors = OrderedJson::object();
  for (int i = 0; i < ac.num_states(); ++i)
    if (ac.state(i).effector) effectors[ac.state(i).name] = Num(op.x[i]);
  j["effectors"] = std::move(effectors);
  double mass = 0.0;
  for (int b = 0; b < ac.num_blocks(); ++b) mass += ac.block(b).facts().carried_mass;

  // Rotors: the blocks that declare RotorFacts, of any model, with the rotor
  // outputs (Rotor::DeclareRotorOutputs). Density at the altitude of the body
  // the rotor reads (Rotor::HubMotion), disk area from its radius.
  struct RotorTotals {
    double thrust, power, density, area;
  };
  std::map<std::string, RotorTotals> by_name;
  OrderedJson rotors = OrderedJson::array();
  double shaft_power = 0.0;
  for (int b = 0; b < ac.num_blocks(); ++b) {
    const std::optional<RotorFacts>& rf = ac.block(b).facts().rotor;
    if (!rf) continue;
    const std::string& n = ac.block(b).name();
    auto out = [&](const char* k) { return y[ac.OutputIndex(n + "." + k)]; };
    constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();  // written as null
    const double area = rf->radius > 0.0 ? kPi * rf->radius * rf->radius : kUnknown;
    const int iz = ac.FindState(rf->body + ".z");
    const double rho = iz >= 0 ? ac.environment().Density(op.x[iz]) : kUnknown;
    const int thrust = ac.StateIndex(rf->thrust_state);
    const double thrust_mean = mean_state(thrust);
    const double power = out("power");
    OrderedJson r = OrderedJson::object();
    r["name"] = n;
    r["omega"] = Num(out("omega"));
    r["rpm"] = Num(out("rpm"));
    r["thrust"] = Num(op.x[thrust]);
    r["torque"] = Num(op.x[ac.StateIndex(rf->torque_state)]);
    r["power"] = Num(power);
    r["ct"] = Num(out("ct"));
    r["cp"] = Num(out("cp"));
    r["ct_over_sigma"] = Num(out("ct_over_sigma"));
    r["mean_thrust"] = Num(thrust_mean);
    r["density"] = Num(rho);
    r["disk_area"] = Num(area);
    r["figure_of_merit"] = Num(FigureOfMerit(thrust_mean, power, rho, area));
    rotors.push_back(std::move(r));
    shaft_power += power;
    by_name[n] = {thrust_mean, power, rho, area};
  }
  j["rotors"] = std::move(rotors);

  // Coaxial pairs, upper rotor first (each rotor of a pair names the other).
  OrderedJson pairs = OrderedJson::array();
  for (int b = 0; b < ac.num_blocks(); ++b) {
    const std::optional<RotorFacts>& rf = ac.block(b).facts().rotor;
    if (!rf || rf->coaxial_partner.empty() || !rf->coaxial_upper) continue;
    const auto up = by_name.find(ac.block(b).name()), lo = by_name.find(rf->coaxial_partner);
    if (up == by_name.end() || lo == by_name.end()) continue;
    const double thrust = up->second.thrust + lo->second.thrust;
    const double power = up->second.power + lo->second.power;
    OrderedJson p = OrderedJson::object();
    p["upper"] = up->first;
    p["lower"] = lo->first;
    p["thrust"] = Num(thrust);
    p["power"] = Num(power);
    // Leishman & Ananthan (2008): the pair's total thrust on one disk's area.
    p["figure_of_merit"] = Num(FigureOfMerit(thrust, power, up->second.density, up->second.area));
    pairs.push_back(std::move(p));
  }
  j["coaxial_pairs"] = std::move(pairs);

  OrderedJson motors = OrderedJson::array();
  double electrical = 0.0;
  std::vector<std::string> with_electrical, without_electrical;
  // Motors: the blocks that declare DriveFacts (a propulsion model, a plugin's).
  for (int b = 0; b < ac.num_blocks(); ++b) {
    const Block& m = ac.block(b);
    const std::optional<DriveFacts>& drive = m.facts().drive;
    if (!drive) continue;
    OrderedJson e = OrderedJson::object();
    e["name"] = m.name();
    e["model"] = m.type_name();
    e["rotor"] = drive->rotor;
    e["omega"] = Num(op.x[ac.StateIndex(drive->speed_state)]);
    // Its outputs by their names less the block's prefix (a name without the
    // prefix is kept whole).
    const std::string prefix = m.name() + ".";
    const int o = ac.output_offset(b);
    for (int k = 0; k < m.num_outputs(); ++k) {
      const std::string& on = m.outputs()[k].name;
      e[on.rfind(prefix, 0) == 0 ? on.substr(prefix.size()) : on] = Num(y[o + k]);
    }
    motors.push_back(std::move(e));
    const int pe = ac.FindOutput(prefix + "electrical_power");
    if (pe >= 0) {
      electrical += y[pe];
      with_electrical.push_back(m.name());
    } else {
      without_electrical.push_back(m.name());
    }
  }
  j["motors"] = std::move(motors);

  OrderedJson totals = OrderedJson::object();
  totals["shaft_power"] = Num(shaft_power);
  totals["electrical_power"] =
      with_electrical.empty() ? OrderedJson(nullptr) : Num(electrical);
  totals["electrical_power_of"] = Names(with_electrical);
  totals["motors_without_electrical_power"] = Names(without_electrical);
  j["totals"] = std::move(totals);

  j["active_limits"] = Names(t.active_limits);
  j["mass"] = Num(mass);
  j["weight"] = Num(mass * ac.environment().gravity);
  WriteFile(j, path);
}

void WriteLinearModelJson(const Aircraft& ac, const LinearModel& lm, const std::string& path) {
  OrderedJson j = Header(kLinearModelSchema, kLinearModelSchemaVersion);
  j["states"] = Names(lm.states);
  j["inputs"] = Names(lm.inputs);
  j["outputs"] = Names(lm.outputs);
  j["A"] = Rows(lm.A);
  j["B"] = Rows(lm.B);
  j["C"] = Rows(lm.C);
  j["D"] = Rows(lm.D);
  OrderedJson eig = OrderedJson::array();
  for (const Mode& m : lm.modes) {
    OrderedJson e = OrderedJson::object();
    e["re"] = Num(m.eigenvalue.real());
    e["im"] = Num(m.eigenvalue.imag());
    e["frequency"] = Num(m.frequency);
    e["damping"] = Num(m.damping);
    e["dominant_states"] = Names(m.dominant_states);
    eig.push_back(std::move(e));
  }
  j["eigenvalues"] = std::move(eig);
  OrderedJson trim = OrderedJson::object(), states = OrderedJson::object(),
              inputs = OrderedJson::object();
  for (int i = 0; i < ac.num_states() && i < lm.op.x.size(); ++i)
    states[ac.state(i).name] = Num(lm.op.x[i]);
  for (int i = 0; i < ac.num_inputs() && i < lm.op.u.size(); ++i)
    inputs[ac.input(i).name] = Num(lm.op.u[i]);
  trim["states"] = std::move(states);
  trim["inputs"] = std::move(inputs);
  j["trim"] = std::move(trim);
  WriteFile(j, path);
}

// ----- readers ---------------------------------------------------------------

namespace {

// A JSON pointer's reference token (RFC 6901: '~' → "~0", '/' → "~1").
std::string Token(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

std::string Kind(const Json& v) {
  switch (v.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::object: return "an object";
    case Json::value_t::array: return "an array";
    case Json::value_t::string: return "a string";
    case Json::value_t::boolean: return "a boolean";
    case Json::value_t::binary: return "binary data";
    case Json::value_t::discarded: return "nothing";
    default: return "a number";
  }
}

// Reads one JSON file; every error names the file and the key's JSON pointer.
class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {
    std::ifstream in(path_);
    if (!in) throw ConfigError(path_ + ": cannot open the file");
    try {
      root_ = Json::parse(in);
    } catch (const Json::parse_error& e) {
      // e.what() is "[json.exception.parse_error.101] parse error at line L, column C: ..."
      std::string what = e.what();
      const size_t at = what.find("] ");
      throw ConfigError(path_ + ": not valid JSON: " +
                        (at == std::string::npos ? what : what.substr(at + 2)));
    }
    if (!root_.is_object()) Fail("", "expected a JSON object at the top level, got " + Kind(root_));
  }

  [[noreturn]] void Fail(const std::string& pointer, const std::string& what) const {
    throw ConfigError(path_ + ": " + (pointer.empty() ? "" : pointer + ": ") + what);
  }

  const Json& root() const { return root_; }

  /// The schema line: the file is a `schema` file of a version this code reads.
  void CheckSchema(const char* schema, int version, const char* rerun) const {
    if (!root_.contains("schema"))
      Fail("", std::string("no \"schema\" key: not a colibri result file, or one written by "
                           "colibri 0.1, which wrote none (expected \"schema\": \"") +
                   schema + "\"); " + rerun + " to write a current one");
    const std::string s = String(root_["schema"], "/schema");
    if (s != schema)
      Fail("/schema", std::string("expected \"") + schema + "\", got \"" + s + "\"");
    const long v = Integer(Member(root_, "", "schema_version"), "/schema_version");
    if (v > version)
      Fail("/schema_version",
           "version " + std::to_string(v) + " was written by a newer colibri (" +
               VersionOfWriter() + "); this colibri (" + kVersion + ") reads version " +
               std::to_string(version));
    if (v < 1) Fail("/schema_version", "expected a version >= 1, got " + std::to_string(v));
  }

  std::string VersionOfWriter() const {
    const auto it = root_.find("colibri_version");
    return it != root_.end() && it->is_string() ? it->get<std::string>() : "unknown version";
  }

  const Json& Member(const Json& obj, const std::string& at, const std::string& key) const {
    const auto it = obj.find(key);
    if (it == obj.end()) Fail(at + "/" + Token(key), "missing");
    return *it;
  }
  const Json& Object(const Json& v, const std::string& at) const {
    if (!v.is_object()) Fail(at, "expected an object, got " + Kind(v));
    return v;
  }
  const Json& Array(const Json& v, const std::string& at) const {
    if (!v.is_array()) Fail(at, "expected an array, got " + Kind(v));
    return v;
  }
  double Number(const Json& v, const std::string& at) const {
    if (!v.is_number()) Fail(at, "expected a number, got " + Kind(v));
    return v.get<double>();
  }
  /// A number, or null for a non-finite one (read as NaN).
  double NumberOrNull(const Json& v, const std::string& at) const {
    return v.is_null() ? std::numeric_limits<double>::quiet_NaN() : Number(v, at);
  }
  long Integer(const Json& v, const std::string& at) const {
    if (v.is_number_integer()) return v.get<long>();
    if (v.is_number_float()) {
      const double d = v.get<double>();
      if (std::isfinite(d) && d == std::floor(d) && std::abs(d) < 1e15) return static_cast<long>(d);
    }
    Fail(at, "expected an integer, got " + (v.is_number() ? v.dump() : Kind(v)));
  }
  std::string String(const Json& v, const std::string& at) const {
    if (!v.is_string()) Fail(at, "expected a string, got " + Kind(v));
    return v.get<std::string>();
  }
  bool Bool(const Json& v, const std::string& at) const {
    if (!v.is_boolean()) Fail(at, "expected true or false, got " + Kind(v));
    return v.get<bool>();
  }
  std::vector<std::string> Strings(const Json& v, const std::string& at) const {
    std::vector<std::string> out;
    const Json& a = Array(v, at);
    for (size_t k = 0; k < a.size(); ++k) out.push_back(String(a[k], at + "/" + std::to_string(k)));
    return out;
  }

 private:
  std::string path_;
  Json root_;
};

// A state of the airframe or of a rotor (BlockFacts::airframe, ::rotor): a
// trim file must have it.
bool IsBodyOrRotorState(const Aircraft& ac, int i) {
  const BlockFacts& f = ac.block(ac.state_block(i)).facts();
  return f.airframe || f.rotor.has_value();
}

}  // namespace

TrimFile ReadTrimJson(const Aircraft& ac, const std::string& path, const TrimReadOptions& opt) {
  const Reader r(path);
  r.CheckSchema(kTrimSchema, kTrimSchemaVersion, "re-run the trim (colibri trim ...)");
  const Json& root = r.root();
  TrimFile f;
  f.op = ac.DefaultOperatingPoint();
  OperatingPoint& op = f.op;
  f.colibri_version = r.String(r.Member(root, "", "colibri_version"), "/colibri_version");
  f.converged = r.Bool(r.Member(root, "", "converged"), "/converged");
  f.message = r.String(r.Member(root, "", "message"), "/message");

  // The index `found` (>= 0), or an error at `at` with the aircraft's message
  // for the unknown name (`explain` throws it, naming the nearest names).
  auto known = [&](int found, const std::string& at, auto&& explain) {
    if (found >= 0) return found;
    try {
      explain();
    } catch (const ConfigError& e) {
      r.Fail(at, e.what());
    }
    r.Fail(at, "not a name of this aircraft");
  };
  auto state_index = [&](const std::string& name, const std::string& at) {
    return known(ac.FindState(name), at, [&] { ac.StateIndex(name); });
  };

  std::vector<char> have(static_cast<size_t>(ac.num_states()), 0);
  const Json& states = r.Object(r.Member(root, "", "states"), "/states");
  for (const auto& [name, value] : states.items()) {
    const std::string at = "/states/" + Token(name);
    const int i = state_index(name, at);
    op.x[i] = r.Number(value, at);
    have[static_cast<size_t>(i)] = 1;
  }
  std::map<int, double> free;
  const Json& fd = r.Object(r.Member(root, "", "free_derivatives"), "/free_derivatives");
  for (const auto& [name, value] : fd.items()) {
    const std::string at = "/free_derivatives/" + Token(name);
    free[state_index(name, at)] = r.Number(value, at);
  }
  for (const auto& [i, value] : free) f.free_derivatives.emplace_back(ac.state(i).name, value);

  const Json& xdot = r.Object(r.Member(root, "", "state_derivatives"), "/state_derivatives");
  for (const auto& [name, value] : xdot.items()) {
    const std::string at = "/state_derivatives/" + Token(name);
    const int i = state_index(name, at);
    if (!have[static_cast<size_t>(i)])
      r.Fail(at, "a derivative for a state that /states does not have");
    op.xdot[i] = r.Number(value, at);
  }
  for (int i = 0; i < ac.num_states(); ++i) {
    const std::string& n = ac.state(i).name;
    if (have[static_cast<size_t>(i)]) {
      if (!xdot.contains(n)) r.Fail("/state_derivatives/" + Token(n), "missing");
      continue;
    }
    // A state the file does not have (TrimReadOptions).
    const std::string at = "/states/" + Token(n);
    const bool listed = free.count(i) > 0 || std::find(opt.allow_missing.begin(),
                                                       opt.allow_missing.end(),
                                                       n) != opt.allow_missing.end();
    if (IsBodyOrRotorState(ac, i))
      r.Fail(at, "missing; a state of the rigid body or of a rotor is always required (is the "
                 "file a trim of another aircraft?)");
    if (!listed)
      r.Fail(at, "missing; only a state the trim left drifting (listed in /free_derivatives, or "
                 "allowed by the caller) may be left out, and then takes its declared initial "
                 "value");
    op.x[i] = ac.state(i).initial;
    op.xdot[i] = free.count(i) ? free.at(i) : 0.0;
    f.defaulted_states.push_back(n);
  }

  const Json& inputs = r.Object(r.Member(root, "", "inputs"), "/inputs");
  for (const auto& [name, value] : inputs.items()) {
    const std::string at = "/inputs/" + Token(name);
    const int i = known(ac.FindInput(name), at, [&] { ac.InputIndex(name); });
    op.u[i] = r.Number(value, at);
  }
  for (int i = 0; i < ac.num_inputs(); ++i)
    if (!inputs.contains(ac.input(i).name)) r.Fail("/inputs/" + Token(ac.input(i).name), "missing");

  const Eigen::VectorXd p0 = op.p;
  const Json& params = r.Object(r.Member(root, "", "parameters"), "/parameters");
  for (const auto& [name, value] : params.items()) {
    const std::string at = "/parameters/" + Token(name);
    const int q = known(ac.FindParam(name), at, [&] { ac.ParamIndex(name); });
    op.p[q] = r.Number(value, at);
  }
  // Trim references (BlockFacts::trim_references, a SAS's <sas>.ref.<state>)
  // hold the trim's states by design (StoreSasReferences): not worth naming
  // as changed.
  std::vector<char> sas_reference(static_cast<size_t>(ac.num_params()), 0);
  for (int b = 0; b < ac.num_blocks(); ++b)
    for (const auto& reference : ac.block(b).facts().trim_references) {
      const int q = ac.FindParam(reference.second);
      if (q >= 0) sas_reference[static_cast<size_t>(q)] = 1;
    }
  for (int q = 0; q < ac.num_params(); ++q) {
    const std::string& n = ac.param(q).name;
    if (!params.contains(n)) r.Fail("/parameters/" + Token(n), "missing");
    if (op.p[q] != p0[q] && !sas_reference[static_cast<size_t>(q)]) f.changed_parameters.push_back(n);
  }

  // The periodic orbit's harmonics (the blade states above are its point at ψ0).
  const Json& periodic = r.Object(r.Member(root, "", "periodic"), "/periodic");
  const long h = r.Integer(r.Member(periodic, "/periodic", "harmonics"), "/periodic/harmonics");
  const Json& coefficients =
      r.Object(r.Member(periodic, "/periodic", "coefficients"), "/periodic/coefficients");
  if (!ac.periodic()) {
    if (!coefficients.empty())
      r.Fail("/periodic/coefficients",
             "has blade harmonics, but this aircraft has no individual-blade rotors (is the file "
             "a trim of another aircraft?)");
  } else {
    if (h < 0 || h > 1000)
      r.Fail("/periodic/harmonics", "expected 0 to 1000 harmonics, got " + std::to_string(h));
    const std::vector<std::string> names = PeriodicCoefficientNames(ac, static_cast<int>(h));
    op.periodic_harmonics = static_cast<int>(h);
    op.periodic = Eigen::VectorXd::Zero(static_cast<long>(names.size()));
    std::map<std::string, long> index;
    for (size_t k = 0; k < names.size(); ++k) index[names[k]] = static_cast<long>(k);
    for (const auto& [name, value] : coefficients.items()) {
      const std::string at = "/periodic/coefficients/" + Token(name);
      const auto it = index.find(name);
      if (it == index.end())
        r.Fail(at, "not a harmonic coefficient of this aircraft's periodic states with " +
                       std::to_string(h) + " harmonics");
      op.periodic[it->second] = r.Number(value, at);
    }
    for (const auto& n : names)
      if (!coefficients.contains(n))
        r.Fail("/periodic/coefficients/" + Token(n),
               "missing (an aircraft with individual-blade rotors needs every harmonic of its "
               "periodic trim)");
  }
  return f;
}

LinearModel ReadLinearModelJson(const std::string& path) {
  const Reader r(path);
  r.CheckSchema(kLinearModelSchema, kLinearModelSchemaVersion,
                "re-run the linearization (colibri linearize ...)");
  const Json& root = r.root();
  LinearModel lm;
  lm.states = r.Strings(r.Member(root, "", "states"), "/states");
  lm.inputs = r.Strings(r.Member(root, "", "inputs"), "/inputs");
  lm.outputs = r.Strings(r.Member(root, "", "outputs"), "/outputs");
  auto matrix = [&](const char* key, size_t rows, size_t cols, const char* shape) {
    const std::string at = std::string("/") + key;
    const Json& a = r.Array(r.Member(root, "", key), at);
    if (a.size() != rows)
      r.Fail(at, "expected " + std::to_string(rows) + " rows (" + shape + "), got " +
                     std::to_string(a.size()));
    Eigen::MatrixXd m(static_cast<long>(rows), static_cast<long>(cols));
    for (size_t i = 0; i < rows; ++i) {
      const std::string ai = at + "/" + std::to_string(i);
      const Json& row = r.Array(a[i], ai);
      if (row.size() != cols)
        r.Fail(ai, "expected " + std::to_string(cols) + " columns (" + shape + "), got " +
                       std::to_string(row.size()));
      for (size_t k = 0; k < cols; ++k)
        m(static_cast<long>(i), static_cast<long>(k)) =
            r.NumberOrNull(row[k], ai + "/" + std::to_string(k));
    }
    return m;
  };
  const size_t n = lm.states.size(), m = lm.inputs.size(), p = lm.outputs.size();
  lm.A = matrix("A", n, n, "states x states");
  lm.B = matrix("B", n, m, "states x inputs");
  lm.C = matrix("C", p, n, "outputs x states");
  lm.D = matrix("D", p, m, "outputs x inputs");
  const Json& eig = r.Array(r.Member(root, "", "eigenvalues"), "/eigenvalues");
  for (size_t k = 0; k < eig.size(); ++k) {
    const std::string at = "/eigenvalues/" + std::to_string(k);
    const Json& e = r.Object(eig[k], at);
    Mode mode;
    mode.eigenvalue = {r.NumberOrNull(r.Member(e, at, "re"), at + "/re"),
                       r.NumberOrNull(r.Member(e, at, "im"), at + "/im")};
    mode.frequency = r.NumberOrNull(r.Member(e, at, "frequency"), at + "/frequency");
    mode.damping = r.NumberOrNull(r.Member(e, at, "damping"), at + "/damping");
    mode.dominant_states =
        r.Strings(r.Member(e, at, "dominant_states"), at + "/dominant_states");
    lm.modes.push_back(std::move(mode));
  }
  return lm;
}

// ----- CSV -------------------------------------------------------------------

void WriteLinearModelCsv(const LinearModel& lm, const std::string& prefix) {
  auto write = [&](const char* name, const Eigen::MatrixXd& m, const std::vector<std::string>& rows,
                   const std::vector<std::string>& cols) {
    const std::string path = prefix + "_" + name + ".csv";
    std::ofstream os(path);
    if (!os) throw ConfigError("cannot write '" + path + "'");
    os << name;
    for (const auto& c : cols) os << ',' << c;
    os << '\n' << std::setprecision(17);
    for (long r = 0; r < m.rows(); ++r) {
      os << rows[static_cast<size_t>(r)];
      for (long c = 0; c < m.cols(); ++c) os << ',' << m(r, c);  // nan, inf as the C library spells them
      os << '\n';
    }
  };
  write("A", lm.A, lm.states, lm.states);
  write("B", lm.B, lm.states, lm.inputs);
  write("C", lm.C, lm.outputs, lm.states);
  write("D", lm.D, lm.outputs, lm.inputs);
}

}  // namespace colibri
