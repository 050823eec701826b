// The declarative plugin manifest (plugin_manifest.hpp): JSON writing and
// reading through nlohmann-json, the stamp's fields, the checks a manifest
// must pass (live or read from its file), and reading a library's live
// manifest with dlopen (what colibri-plugin-manifest writes).

#include "colibri/plugin/plugin_manifest.hpp"

#include <dlfcn.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "colibri/core/errors.hpp"

namespace colibri {

namespace fs = std::filesystem;

namespace {

// Written in insertion order; compared (PluginManifestDifferences) as plain
// objects, whose keys are looked up, not ordered.
using OrderedJson = nlohmann::ordered_json;
using Json = nlohmann::json;

constexpr double kInf = std::numeric_limits<double>::infinity();

// ---- dimensions by name -----------------------------------------------------------

// Every Dimension, in enum order (units.hpp): the manifest's names.
constexpr const char* kDimensionNames[] = {
    "none",     "length",  "area",      "angle",      "angular_velocity",
    "velocity", "acceleration", "mass", "inertia",    "stiffness",
    "temperature_difference", "density", "time",      "voltage",
    "current",  "resistance", "inductance", "back_emf", "viscous_friction",
    "first_moment", "squared_angular_velocity", "power", "charge"};
static_assert(sizeof(kDimensionNames) / sizeof(kDimensionNames[0]) ==
                  static_cast<size_t>(kLastDimension) + 1,
              "a Dimension was added: give it a manifest name (kDimensionNames)");

bool ValidDimension(Dimension d) {
  const int k = static_cast<int>(d);
  return k >= 0 && k <= static_cast<int>(kLastDimension);
}

// ---- the stamp's fields -------------------------------------------------------------

// One numeric field of ColibriPluginStamp: its JSON key, its label in
// messages, and where it is.
struct StampField {
  const char* key;
  const char* label;
  bool is_signed;
  size_t offset;
};

#define COLIBRI_STAMP_U(member, label) \
  { #member, label, false, offsetof(ColibriPluginStamp, member) }
#define COLIBRI_STAMP_I(member, label) \
  { #member, label, true, offsetof(ColibriPluginStamp, member) }

// Every numeric field after abi_version, in the struct's order; the compiler
// string is the last field of version 3 and is handled apart.
const StampField kStampFields[] = {
    COLIBRI_STAMP_U(block_size, "sizeof(Block)"),
    COLIBRI_STAMP_U(block_align, "alignof(Block)"),
    COLIBRI_STAMP_U(jet_size, "sizeof(Jet)"),
    COLIBRI_STAMP_U(jet_align, "alignof(Jet)"),
    COLIBRI_STAMP_U(config_size, "sizeof(PropulsionConfig)"),
    COLIBRI_STAMP_U(context_size, "sizeof(EvalContext)"),
    COLIBRI_STAMP_U(model_size, "sizeof(ColibriPluginModel)"),
    COLIBRI_STAMP_U(propulsion_model_size, "sizeof(PropulsionModel)"),
    COLIBRI_STAMP_I(eigen_world, "Eigen world version"),
    COLIBRI_STAMP_I(eigen_major, "Eigen major version"),
    COLIBRI_STAMP_I(eigen_minor, "Eigen minor version"),
    COLIBRI_STAMP_I(ceres_major, "Ceres major version"),
    COLIBRI_STAMP_I(ceres_minor, "Ceres minor version"),
    COLIBRI_STAMP_U(kind_entry_size, "sizeof(ColibriPluginKind)"),
    COLIBRI_STAMP_U(component_size, "sizeof(Component)"),
    COLIBRI_STAMP_U(component_align, "alignof(Component)"),
    COLIBRI_STAMP_U(component_kind_size, "sizeof(ComponentKind)"),
    COLIBRI_STAMP_U(component_kind_align, "alignof(ComponentKind)"),
    COLIBRI_STAMP_U(element_spec_size, "sizeof(ElementSpec)"),
    COLIBRI_STAMP_U(element_spec_align, "alignof(ElementSpec)"),
    COLIBRI_STAMP_U(element_reader_size, "sizeof(ElementReader)"),
    COLIBRI_STAMP_U(element_reader_align, "alignof(ElementReader)"),
    COLIBRI_STAMP_U(block_facts_size, "sizeof(BlockFacts)"),
    COLIBRI_STAMP_U(block_facts_align, "alignof(BlockFacts)"),
    COLIBRI_STAMP_U(state_spec_size, "sizeof(StateSpec)"),
    COLIBRI_STAMP_U(state_spec_align, "alignof(StateSpec)"),
    COLIBRI_STAMP_U(string_size, "sizeof(std::string)"),
    COLIBRI_STAMP_U(string_align, "alignof(std::string)"),
    COLIBRI_STAMP_I(cxx11_abi, "_GLIBCXX_USE_CXX11_ABI"),
};
#undef COLIBRI_STAMP_U
#undef COLIBRI_STAMP_I

long long Get(const ColibriPluginStamp& s, const StampField& f) {
  const char* p = reinterpret_cast<const char*>(&s) + f.offset;
  if (f.is_signed) {
    int32_t v;
    std::memcpy(&v, p, sizeof(v));
    return v;
  }
  uint32_t v;
  std::memcpy(&v, p, sizeof(v));
  return v;
}

void Set(ColibriPluginStamp& s, const StampField& f, long long value) {
  char* p = reinterpret_cast<char*>(&s) + f.offset;
  if (f.is_signed) {
    const int32_t v = static_cast<int32_t>(value);
    std::memcpy(p, &v, sizeof(v));
  } else {
    const uint32_t v = static_cast<uint32_t>(value);
    std::memcpy(p, &v, sizeof(v));
  }
}

std::string Compiler(const ColibriPluginStamp& s) {
  return std::string(s.compiler, strnlen(s.compiler, sizeof(s.compiler)));
}

// ---- writing ---------------------------------------------------------------------------

OrderedJson Bound(double v) {
  if (v == kInf) return "infinity";
  if (v == -kInf) return "-infinity";
  return v;
}

OrderedJson SpecJson(const ElementSpec& s) {
  OrderedJson j;
  j["element"] = s.element;
  j["model"] = s.model;
  j["default_model"] = s.default_model;
  j["doc"] = s.doc;
  j["unique"] = s.unique;
  j["required"] = s.required;
  j["component_file"] = s.component_file;
  j["attributes"] = OrderedJson::array();
  for (const auto& a : s.attributes)
    j["attributes"].push_back(
        {{"name", a.name}, {"required", a.required}, {"accepted", a.accepted}, {"doc", a.doc}});
  j["params"] = OrderedJson::array();
  for (const auto& p : s.params)
    j["params"].push_back({{"name", p.name},
                           {"dimension", ManifestDimensionName(p.dimension)},
                           {"si_unit", SiUnit(p.dimension)},
                           {"required", p.required},
                           {"default", p.default_value},
                           {"integer", p.integer},
                           {"doc", p.doc}});
  j["children"] = OrderedJson::array();
  for (const auto& c : s.children) j["children"].push_back(SpecJson(c));
  return j;
}

OrderedJson ToJson(const PluginManifest& m) {
  OrderedJson j;
  j["schema"] = kPluginManifestSchema;
  j["schema_version"] = kPluginManifestSchemaVersion;
  j["library"] = m.library;
  j["version"] = m.version;
  j["file"] = m.file;
  OrderedJson stamp;
  stamp["abi_version"] = m.stamp.abi_version;
  for (const auto& f : kStampFields) stamp[f.key] = Get(m.stamp, f);
  stamp["compiler"] = Compiler(m.stamp);
  j["stamp"] = stamp;
  j["models"] = OrderedJson::array();
  for (const auto& model : m.models) {
    OrderedJson mj;
    mj["name"] = model.name;
    mj["description"] = model.description;
    mj["params"] = OrderedJson::array();
    for (const auto& p : model.params)
      mj["params"].push_back({{"name", p.name},
                              {"dimension", ManifestDimensionName(p.dimension)},
                              {"si_unit", SiUnit(p.dimension)},
                              {"required", p.required},
                              {"default", p.default_value},
                              {"description", p.description}});
    const auto& in = model.input;
    mj["input"] = {{"name", in.name},
                   {"dimension", ManifestDimensionName(in.dimension)},
                   {"si_unit", SiUnit(in.dimension)},
                   {"min", Bound(in.min)},
                   {"max", Bound(in.max)},
                   {"description", in.description}};
    j["models"].push_back(mj);
  }
  j["kinds"] = OrderedJson::array();
  for (const auto& k : m.kinds)
    j["kinds"].push_back({{"element", k.element},
                          {"model", k.model},
                          {"description", k.description},
                          {"spec", SpecJson(k.spec)}});
  return j;
}

// ---- reading -----------------------------------------------------------------------------

// Reads fields of one JSON object, naming its place ("models[1].params[0]")
// in every error.
class Reader {
 public:
  Reader(const Json& j, std::string path, std::string where)
      : j_(j), path_(std::move(path)), where_(std::move(where)) {
    if (!j_.is_object()) Fail("is not a JSON object");
  }
  [[noreturn]] void Fail(const std::string& what) const {
    throw ConfigError(path_ + ": " + (where_.empty() ? "the manifest" : where_) + " " + what +
                      " (a manifest is written by colibri-plugin-manifest when the plugin is "
                      "built with colibri_add_plugin: rebuild the plugin)");
  }
  const Json& At(const char* key) const {
    auto it = j_.find(key);
    if (it == j_.end()) Fail(std::string("has no \"") + key + "\"");
    return *it;
  }
  std::string Str(const char* key) const {
    const Json& v = At(key);
    if (!v.is_string()) Fail(std::string("\"") + key + "\" is not a string");
    return v.get<std::string>();
  }
  bool Bool(const char* key) const {
    const Json& v = At(key);
    if (!v.is_boolean()) Fail(std::string("\"") + key + "\" is not true or false");
    return v.get<bool>();
  }
  double Number(const char* key) const {
    const Json& v = At(key);
    if (!v.is_number()) Fail(std::string("\"") + key + "\" is not a number");
    return v.get<double>();
  }
  long long Integer(const char* key) const {
    const Json& v = At(key);
    if (!v.is_number_integer()) Fail(std::string("\"") + key + "\" is not a whole number");
    return v.get<long long>();
  }
  double BoundValue(const char* key) const {
    const Json& v = At(key);
    if (v.is_string() && v.get<std::string>() == "infinity") return kInf;
    if (v.is_string() && v.get<std::string>() == "-infinity") return -kInf;
    if (!v.is_number())
      Fail(std::string("\"") + key + "\" is not a number, \"infinity\" or \"-infinity\"");
    return v.get<double>();
  }
  Dimension Dim(const char* key) const {
    const std::string name = Str(key);
    Dimension d;
    if (!ManifestDimensionFromName(name, &d)) {
      std::string accepted;
      for (const char* n : kDimensionNames) accepted += (accepted.empty() ? "" : ", ") + std::string(n);
      Fail(std::string("\"") + key + "\": unknown dimension '" + name + "' (accepted: " + accepted +
           ")");
    }
    return d;
  }
  // The elements of an array field, each as a Reader.
  std::vector<Reader> Array(const char* key) const {
    const Json& v = At(key);
    if (!v.is_array()) Fail(std::string("\"") + key + "\" is not an array");
    std::vector<Reader> out;
    for (size_t k = 0; k < v.size(); ++k)
      out.emplace_back(v[k], path_,
                       (where_.empty() ? "" : where_ + ".") + key + "[" + std::to_string(k) + "]");
    return out;
  }
  Reader Object(const char* key) const {
    return Reader(At(key), path_, (where_.empty() ? "" : where_ + ".") + key);
  }
  const Json& json() const { return j_; }

 private:
  const Json& j_;
  std::string path_, where_;
};

ElementSpec SpecFrom(const Reader& r) {
  ElementSpec s;
  s.element = r.Str("element");
  s.model = r.Str("model");
  s.default_model = r.Bool("default_model");
  s.doc = r.Str("doc");
  s.unique = r.Bool("unique");
  s.required = r.Bool("required");
  s.component_file = r.Bool("component_file");
  for (const Reader& a : r.Array("attributes"))
    s.attributes.push_back({a.Str("name"), a.Bool("required"), a.Str("accepted"), a.Str("doc")});
  for (const Reader& p : r.Array("params")) {
    ParamRule rule;
    rule.name = p.Str("name");
    rule.dimension = p.Dim("dimension");
    rule.required = p.Bool("required");
    rule.default_value = p.Number("default");
    rule.integer = p.Bool("integer");
    rule.doc = p.Str("doc");
    s.params.push_back(std::move(rule));
  }
  for (const Reader& c : r.Array("children")) s.children.push_back(SpecFrom(c));
  return s;
}

// The number, as written, of an input bound (for messages).
std::string Number(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

bool ContainsName(const std::vector<std::string>& v, const std::string& x) {
  for (const auto& s : v)
    if (s == x) return true;
  return false;
}

}  // namespace

std::string ManifestDimensionName(Dimension d) {
  return ValidDimension(d) ? kDimensionNames[static_cast<int>(d)] : "unknown";
}

bool ManifestDimensionFromName(const std::string& name, Dimension* d) {
  for (int k = 0; k <= static_cast<int>(kLastDimension); ++k)
    if (name == kDimensionNames[k]) {
      *d = static_cast<Dimension>(k);
      return true;
    }
  return false;
}

std::string PluginManifestPath(const std::string& library) {
  fs::path p(library);
  const std::string stem = p.extension() == ".so" ? p.stem().string() : p.filename().string();
  return (p.parent_path() / (stem + ".manifest.json")).string();
}

std::string PluginManifestToJson(const PluginManifest& m) {
  return ToJson(m).dump(2, ' ', false, OrderedJson::error_handler_t::replace) + "\n";
}

PluginManifest PluginManifestFromJson(const std::string& text, const std::string& path) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::exception& e) {
    throw ConfigError(path + ": the plugin manifest is not valid JSON: " + e.what());
  }
  const Reader r(j, path, "");
  const std::string schema = r.Str("schema");
  if (schema != kPluginManifestSchema)
    r.Fail("has the schema '" + schema + "', not '" + kPluginManifestSchema + "'");
  const long long version = r.Integer("schema_version");
  if (version != kPluginManifestSchemaVersion)
    r.Fail("has schema_version " + std::to_string(version) + "; this colibri reads " +
           std::to_string(kPluginManifestSchemaVersion));
  PluginManifest m;
  m.library = r.Str("library");
  m.version = r.Str("version");
  m.file = r.Str("file");
  const Reader stamp = r.Object("stamp");
  m.stamp.abi_version = static_cast<uint32_t>(stamp.Integer("abi_version"));
  // Another ABI version may lay the stamp (and the rest) out differently: the
  // version alone says the library cannot be used.
  if (m.stamp.abi_version != COLIBRI_PLUGIN_ABI_VERSION) return m;
  for (const auto& f : kStampFields) Set(m.stamp, f, stamp.Integer(f.key));
  const std::string compiler = stamp.Str("compiler");
  if (compiler.size() >= sizeof(m.stamp.compiler)) stamp.Fail("\"compiler\" is too long");
  std::memcpy(m.stamp.compiler, compiler.data(), compiler.size());
  for (const Reader& mr : r.Array("models")) {
    PluginManifest::Model model;
    model.name = mr.Str("name");
    model.description = mr.Str("description");
    for (const Reader& p : mr.Array("params"))
      model.params.push_back({p.Str("name"), p.Dim("dimension"), p.Bool("required"),
                              p.Number("default"), p.Str("description")});
    const Reader in = mr.Object("input");
    model.input = {in.Str("name"), in.Dim("dimension"), in.BoundValue("min"),
                   in.BoundValue("max"), in.Str("description")};
    m.models.push_back(std::move(model));
  }
  for (const Reader& kr : r.Array("kinds")) {
    PluginManifest::Kind kind;
    kind.element = kr.Str("element");
    kind.model = kr.Str("model");
    kind.description = kr.Str("description");
    kind.spec = SpecFrom(kr.Object("spec"));
    m.kinds.push_back(std::move(kind));
  }
  return m;
}

PluginManifest ReadPluginManifest(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot read the plugin manifest");
  std::ostringstream text;
  text << in.rdbuf();
  return PluginManifestFromJson(text.str(), path);
}

std::string CompareStamps(const ColibriPluginStamp& p, const ColibriPluginStamp& h) {
  std::ostringstream os;
  if (p.abi_version != h.abi_version) {
    // The rest may not even be laid out alike.
    os << " ABI version (plugin " << p.abi_version << ", host " << h.abi_version << ')';
    return os.str();
  }
  for (const auto& f : kStampFields) {
    const long long a = Get(p, f), b = Get(h, f);
    if (a != b) os << ' ' << f.label << " (plugin " << a << ", host " << b << ')';
  }
  if (Compiler(p) != Compiler(h))
    os << " compiler (plugin '" << Compiler(p) << "', host '" << Compiler(h) << "')";
  return os.str();
}

void CheckPluginManifest(const PluginManifest& m, const std::string& path) {
  std::vector<std::string> names;
  for (size_t k = 0; k < m.models.size(); ++k) {
    const PluginManifest::Model& model = m.models[k];
    if (model.name.empty())
      throw ConfigError(path + ": model " + std::to_string(k) + " of the manifest has no name");
    if (ContainsName(names, model.name))
      throw ConfigError(path + ": the manifest registers the model '" + model.name + "' twice");
    names.push_back(model.name);
    const PluginManifest::Input& in = model.input;
    if (in.name.empty() || in.name.find_first_of(" \t\n.:") != std::string::npos)
      throw ConfigError(path + ": model '" + model.name +
                        "' declares no usable input name (PropulsionInputSpec::name, e.g. "
                        "\"throttle\": the default signal is <block>.<name>)");
    if (!ValidDimension(in.dimension))
      throw ConfigError(path + ": model '" + model.name + "' declares an input of unknown dimension " +
                        std::to_string(static_cast<int>(in.dimension)));
    if (!(in.min < in.max))
      throw ConfigError(path + ": model '" + model.name + "' declares the input range [" +
                        Number(in.min) + ", " + Number(in.max) +
                        "]: min must be smaller than max (use +-infinity for an open end)");
    for (const auto& p : model.params) {
      if (p.name.empty())
        throw ConfigError(path + ": model '" + model.name + "' declares a parameter without a name");
      if (!ValidDimension(p.dimension))
        throw ConfigError(path + ": model '" + model.name + "' parameter '" + p.name +
                          "' has an unknown dimension");
    }
  }
  std::vector<std::string> kinds;
  for (const PluginManifest::Kind& k : m.kinds) {
    const std::string label = "<" + k.element + (k.model.empty() ? "" : " model='" + k.model + "'") + ">";
    if (k.element.rfind("colibri:", 0) != 0 || k.element.size() <= 8)
      throw ConfigError(path + ": the kind " + label +
                        " must read an element of the colibri: namespace (e.g. colibri:battery)");
    if (k.spec.element != k.element || k.spec.model != k.model)
      throw ConfigError(path + ": the kind registered for " + label + " has a spec for <" +
                        k.spec.element + (k.spec.model.empty() ? "" : " model='" + k.spec.model + "'") +
                        ">: COLIBRI_PLUGIN_KIND's element and model must be its spec's");
    if (ContainsName(kinds, label))
      throw ConfigError(path + ": the manifest registers the kind " + label + " twice");
    kinds.push_back(label);
  }
}

PluginManifest DescribeLiveManifest(const ColibriPluginManifest& live, const std::string& path) {
  const std::string diff = CompareStamps(live.stamp, internal::MakeStamp());
  if (!diff.empty())
    throw ConfigError(path + ": ABI mismatch, rebuild the plugin against this colibri:" + diff);
  if (live.num_models < 0 || (live.num_models > 0 && !live.models) || live.num_kinds < 0 ||
      (live.num_kinds > 0 && !live.kinds))
    throw ConfigError(path + ": the manifest's model or kind table is invalid");
  PluginManifest m;
  m.library = live.library ? live.library : "";
  m.version = live.version ? live.version : "";
  m.stamp = live.stamp;
  for (int k = 0; k < live.num_models; ++k) {
    const ColibriPluginModel& lm = live.models[k];
    if (!lm.name || !lm.name[0] || !lm.create || !lm.destroy || (lm.num_params > 0 && !lm.params) ||
        lm.num_params < 0)
      throw ConfigError(path + ": model " + std::to_string(k) + " of the manifest is incomplete");
    PluginManifest::Model model;
    model.name = lm.name;
    model.description = lm.description ? lm.description : "";
    for (int q = 0; q < lm.num_params; ++q) {
      const PropulsionParamSpec& p = lm.params[q];
      model.params.push_back({p.name ? p.name : "", p.dimension, p.required, p.default_value,
                              p.description ? p.description : ""});
    }
    const PropulsionInputSpec& in = lm.input;
    model.input = {in.name ? in.name : "", in.dimension, in.min, in.max,
                   in.description ? in.description : ""};
    m.models.push_back(std::move(model));
  }
  for (int k = 0; k < live.num_kinds; ++k) {
    const ColibriPluginKind& lk = live.kinds[k];
    if (!lk.element || !lk.kind)
      throw ConfigError(path + ": kind " + std::to_string(k) + " of the manifest is incomplete");
    const ComponentKind* kind = lk.kind();
    if (!kind)
      throw ConfigError(path + ": the kind function of <" + std::string(lk.element) +
                        "> returned null");
    PluginManifest::Kind entry;
    entry.element = lk.element;
    entry.model = lk.model ? lk.model : "";
    entry.description = lk.description ? lk.description : "";
    entry.spec = kind->spec();
    m.kinds.push_back(std::move(entry));
  }
  CheckPluginManifest(m, path);
  return m;
}

PluginManifest LoadLivePluginManifest(const std::string& path) {
  dlerror();
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    throw ConfigError(path + ": cannot load the plugin library: " + (why ? why : "unknown reason"));
  }
  std::unique_ptr<void, int (*)(void*)> close(handle, &dlclose);
  dlerror();
  void* sym = dlsym(handle, COLIBRI_PLUGIN_ENTRY_NAME);
  if (!sym)
    throw ConfigError(path + ": not a colibri plugin: it exports no symbol '" +
                      COLIBRI_PLUGIN_ENTRY_NAME +
                      "' (define one with COLIBRI_PLUGIN in colibri/plugin/register_plugin.hpp)");
  ColibriPluginEntry entry;
  std::memcpy(&entry, &sym, sizeof(entry));
  const ColibriPluginManifest* live = entry();
  if (!live) throw ConfigError(path + ": the plugin's manifest function returned null");
  PluginManifest m = DescribeLiveManifest(*live, path);
  m.file = fs::path(path).filename().string();
  return m;
}

std::vector<std::string> PluginManifestDifferences(const PluginManifest& a, const PluginManifest& b,
                                                   size_t max_count) {
  const Json ja = Json::parse(ToJson(a).dump()), jb = Json::parse(ToJson(b).dump());
  std::vector<std::string> out;
  if (ja == jb) return out;
  for (const auto& op : Json::diff(ja, jb)) {
    if (out.size() >= max_count) {
      out.push_back("...");
      break;
    }
    out.push_back(op.value("path", std::string("/")));
  }
  return out;
}

}  // namespace colibri
