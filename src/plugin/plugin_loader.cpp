#include "colibri/plugin/plugin_loader.hpp"

#include <dlfcn.h>
#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "colibri/core/errors.hpp"
#include "colibri/plugin/plugin_abi.hpp"
#include "../core/library_location.hpp"
#include "colibri/version.hpp"

namespace colibri {

namespace fs = std::filesystem;

// An open library; closed when the last object made from it is gone.
struct PluginRegistry::Library {
  std::string path;
  void* handle = nullptr;
  const ColibriPluginManifest* manifest = nullptr;
  PluginOrigin origin = PluginOrigin::kPluginPath;
  ~Library() {
    if (handle) dlclose(handle);
  }
};

// One model name: the library that provides it (the first found) and what it
// says about the model.
struct PluginRegistry::Entry {
  PluginModelInfo info;
  std::shared_ptr<Library> lib;
  int index = 0;  ///< in lib->manifest->models
};

namespace {

// Differences between the plugin's ABI stamp and the host's, "" if none.
std::string CompareStamps(const ColibriPluginStamp& p, const ColibriPluginStamp& h) {
  std::ostringstream os;
  auto field = [&](const char* what, long plugin, long host) {
    if (plugin != host) os << ' ' << what << " (plugin " << plugin << ", host " << host << ')';
  };
  field("ABI version", p.abi_version, h.abi_version);
  if (p.abi_version != h.abi_version) return os.str();  // the rest may not even be laid out alike
  field("sizeof(Block)", p.block_size, h.block_size);
  field("alignof(Block)", p.block_align, h.block_align);
  field("sizeof(Jet)", p.jet_size, h.jet_size);
  field("alignof(Jet)", p.jet_align, h.jet_align);
  field("sizeof(PropulsionConfig)", p.config_size, h.config_size);
  field("sizeof(EvalContext)", p.context_size, h.context_size);
  field("sizeof(ColibriPluginModel)", p.model_size, h.model_size);
  field("sizeof(PropulsionModel)", p.propulsion_model_size, h.propulsion_model_size);
  field("Eigen world version", p.eigen_world, h.eigen_world);
  field("Eigen major version", p.eigen_major, h.eigen_major);
  field("Eigen minor version", p.eigen_minor, h.eigen_minor);
  field("Ceres major version", p.ceres_major, h.ceres_major);
  field("Ceres minor version", p.ceres_minor, h.ceres_minor);
  if (std::strncmp(p.compiler, h.compiler, sizeof(p.compiler)) != 0)
    os << " compiler (plugin '" << std::string(p.compiler, strnlen(p.compiler, sizeof(p.compiler)))
       << "', host '" << h.compiler << "')";
  return os.str();
}

bool Contains(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

std::string Join(const std::vector<std::string>& v, const char* sep = ", ") {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

std::string Number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

// A file's identity for "the same file reached twice": its canonical path
// (symbolic links resolved); "" if it cannot be resolved.
std::string Canonical(const fs::path& p) {
  std::error_code ec;
  const fs::path c = fs::weakly_canonical(p, ec);
  return ec ? p.string() : c.string();
}

// Whether `a` and `b` name the same file (also through hard links).
bool SameFile(const std::string& a, const std::string& b) {
  if (a == b) return true;
  std::error_code ec;
  return fs::equivalent(a, b, ec) && !ec;
}

// The models of a manifest, by name.
std::vector<std::string> ModelNames(const ColibriPluginManifest& m) {
  std::vector<std::string> out;
  for (int k = 0; k < m.num_models; ++k) out.push_back(m.models[k].name);
  return out;
}

// A plain function of this library, for dladdr.

}  // namespace

std::string OriginName(PluginOrigin origin) {
  switch (origin) {
    case PluginOrigin::kPluginPath: return "COLIBRI_PLUGIN_PATH";
    case PluginOrigin::kNextToLibrary: return "next to libcolibri";
    case PluginOrigin::kDescription: return "the description's folder";
  }
  return "?";
}

std::string PluginInputInfo::Describe() const {
  std::string s = name + " [" + SiUnit(dimension) + "]";
  const bool lo = std::isfinite(min), hi = std::isfinite(max);
  if (lo && hi) s += " in [" + Number(min) + ", " + Number(max) + "]";
  else if (lo) s += " >= " + Number(min);
  else if (hi) s += " <= " + Number(max);
  else s += ", any value";
  return s;
}

// The folder next to the file that holds this code (libcolibri.so, or the
// executable of a static build), found at run time, so that an installed
// colibri finds <its libdir>/colibri/plugins wherever it was installed (cmake
// --install --prefix moves it after configuration), and a build tree, laid
// out like the install, <build>/lib/colibri/plugins.
std::string PluginRegistry::NextToLibraryDir() {
  const std::string lib = internal::LibraryDir();
  return lib.empty() ? "" : (fs::path(lib) / "colibri" / "plugins").string();
}

std::vector<PluginFolder> PluginRegistry::DefaultSearchPath(
    const std::string& description_dir, const std::vector<std::string>& description_models) {
  std::vector<PluginFolder> path;
  if (const char* env = std::getenv("COLIBRI_PLUGIN_PATH")) {
    std::stringstream ss(env);
    std::string dir;
    while (std::getline(ss, dir, ':'))
      if (!dir.empty()) path.emplace_back(dir, PluginOrigin::kPluginPath);
  }
  const std::string next = NextToLibraryDir();
  if (!next.empty()) path.emplace_back(next, PluginOrigin::kNextToLibrary);
  if (!description_dir.empty()) {
    std::vector<std::string> models;
    for (const auto& m : description_models)
      if (!Contains(models, m)) models.push_back(m);
    path.emplace_back(description_dir, PluginOrigin::kDescription, models);
  }
  return path;
}

std::vector<PluginFolder> DescriptionPluginSearchPath(const std::string& path) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS)
    throw ConfigError(path + ": cannot read the description: " +
                      (doc.ErrorStr() ? doc.ErrorStr() : "unknown error"));
  std::vector<std::string> models;
  if (const tinyxml2::XMLElement* robot = doc.RootElement())
    for (const tinyxml2::XMLElement* e = robot->FirstChildElement("colibri:propulsion"); e;
         e = e->NextSiblingElement("colibri:propulsion"))
      if (const char* m = e->Attribute("model")) models.push_back(m);
  const std::string dir = fs::path(path).parent_path().string();
  return PluginRegistry::DefaultSearchPath(dir.empty() ? "." : dir, models);
}

PluginRegistry::PluginRegistry(std::vector<PluginFolder> search_path)
    : search_path_(std::move(search_path)) {
  for (const auto& folder : search_path_) {
    std::error_code ec;
    if (!fs::is_directory(folder.dir, ec)) continue;
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(folder.dir, ec)) {
      const std::string f = e.path().filename().string();
      if (f.rfind("libcolibri_", 0) == 0 && e.path().extension() == ".so")
        files.push_back(Canonical(e.path()));
    }
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      bool seen = false;
      for (const auto& s : seen_) seen |= SameFile(s, f);
      if (seen) continue;  // the same file reached twice: not a duplicate
      seen_.push_back(f);
      std::shared_ptr<Library> lib;
      try {
        lib = Open(f);
      } catch (const ConfigError& e) {
        problems_.push_back(e.what());
        continue;
      }
      lib->origin = folder.origin;
      if (folder.origin == PluginOrigin::kDescription) {
        const std::vector<std::string> provides = ModelNames(*lib->manifest);
        bool wanted = false;
        for (const auto& m : provides) wanted |= Contains(folder.models, m);
        if (!wanted) {  // closed when `lib` goes out of scope
          ignored_.push_back(f + " (provides " + Join(provides) +
                             "; the description names none of them)");
          continue;
        }
        Register(lib, folder.models);
      } else {
        Register(lib, {});
      }
      libraries_.push_back(std::move(lib));
    }
  }
}

PluginRegistry::~PluginRegistry() = default;

std::shared_ptr<PluginRegistry::Library> PluginRegistry::Open(const std::string& path) const {
  auto lib = std::make_shared<Library>();
  lib->path = path;
  dlerror();
  lib->handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!lib->handle) {
    const char* why = dlerror();
    throw ConfigError(path + ": cannot load the plugin library: " + (why ? why : "unknown reason"));
  }
  dlerror();
  void* sym = dlsym(lib->handle, COLIBRI_PLUGIN_ENTRY_NAME);
  if (!sym)
    throw ConfigError(path + ": not a colibri plugin: it exports no symbol '" +
                      COLIBRI_PLUGIN_ENTRY_NAME + "' (define one with COLIBRI_PLUGIN in "
                      "colibri/plugin/register_plugin.hpp)");
  ColibriPluginEntry entry;
  std::memcpy(&entry, &sym, sizeof(entry));
  const ColibriPluginManifest* m = entry();
  if (!m) throw ConfigError(path + ": the plugin's manifest function returned null");
  const std::string diff = CompareStamps(m->stamp, internal::MakeStamp());
  if (!diff.empty())
    throw ConfigError(path + ": ABI mismatch, rebuild the plugin against this colibri:" + diff);
  if (m->num_models < 0 || (m->num_models > 0 && !m->models))
    throw ConfigError(path + ": the manifest's model table is invalid");
  std::vector<std::string> names;
  for (int k = 0; k < m->num_models; ++k) {
    const ColibriPluginModel& model = m->models[k];
    if (!model.name || !model.name[0] || !model.create || !model.destroy)
      throw ConfigError(path + ": model " + std::to_string(k) + " of the manifest is incomplete");
    const std::string name = model.name;
    if (Contains(names, name))
      throw ConfigError(path + ": the manifest registers the model '" + name + "' twice");
    names.push_back(name);
    const PropulsionInputSpec& in = model.input;
    const int dim = static_cast<int>(in.dimension);
    if (!in.name || !in.name[0] || std::strpbrk(in.name, " \t\n.:") != nullptr)
      throw ConfigError(path + ": model '" + name +
                        "' declares no usable input name (PropulsionInputSpec::name, e.g. "
                        "\"throttle\": the default signal is <block>.<name>)");
    if (dim < static_cast<int>(Dimension::kNone) || dim > static_cast<int>(Dimension::kViscousFriction))
      throw ConfigError(path + ": model '" + name + "' declares an input of unknown dimension " +
                        std::to_string(dim));
    if (!(in.min < in.max))
      throw ConfigError(path + ": model '" + name + "' declares the input range [" +
                        Number(in.min) + ", " + Number(in.max) +
                        "]: min must be smaller than max (use +-infinity for an open end)");
  }
  lib->manifest = m;
  return lib;
}

void PluginRegistry::LoadLibrary(const std::string& path, PluginOrigin origin) {
  const std::string canonical = Canonical(path);
  for (const auto& l : libraries_)
    if (SameFile(Canonical(l->path), canonical)) return;  // already loaded: the same file
  std::shared_ptr<Library> lib = Open(path);
  lib->origin = origin;
  seen_.push_back(canonical);
  Register(lib, {});
  libraries_.push_back(std::move(lib));
}

void PluginRegistry::Register(const std::shared_ptr<Library>& lib,
                              const std::vector<std::string>& only) {
  const ColibriPluginManifest& man = *lib->manifest;
  for (int k = 0; k < man.num_models; ++k) {
    const ColibriPluginModel& m = man.models[k];
    if (!only.empty() && !Contains(only, m.name)) continue;
    const std::string here = lib->path + " (" + OriginName(lib->origin) + ")";
    Entry* existing = nullptr;
    for (auto& e : entries_)
      if (e.info.name == m.name) existing = &e;
    if (!existing) {
      Entry e;
      PluginModelInfo& info = e.info;
      info.name = m.name;
      info.description = m.description ? m.description : "";
      info.library = lib->path;
      info.library_name = man.library ? man.library : "";
      info.version = man.version ? man.version : "";
      info.origin = lib->origin;
      info.params.assign(m.params, m.params + m.num_params);
      info.input.name = m.input.name;
      info.input.dimension = m.input.dimension;
      info.input.min = m.input.min;
      info.input.max = m.input.max;
      info.input.description = m.input.description ? m.input.description : "";
      e.lib = lib;
      e.index = k;
      entries_.push_back(std::move(e));
      continue;
    }
    PluginModelInfo& info = existing->info;
    const std::string used = info.library + " (" + OriginName(info.origin) + ")";
    info.duplicates.push_back(here);
    if (info.origin == PluginOrigin::kPluginPath || lib->origin == PluginOrigin::kPluginPath) {
      warnings_.push_back("the propulsion model '" + info.name + "' is provided by " + used +
                          " and by " + here + ": using " + info.library +
                          ", the first in the order COLIBRI_PLUGIN_PATH sets");
    } else {
      const std::string msg =
          "the propulsion model '" + info.name + "' is provided by two libraries, " + used +
          " and " + here +
          ": remove one of them, or put the folder of the one to use on COLIBRI_PLUGIN_PATH "
          "(searched first; a duplicate found through it is used with a warning)";
      conflicts_.push_back(msg);
      info.conflict += (info.conflict.empty() ? "" : "; ") + msg;
    }
  }
}

const PluginRegistry::Entry* PluginRegistry::FindEntry(const std::string& model) const {
  for (const auto& e : entries_)
    if (e.info.name == model) return &e;
  return nullptr;
}

std::vector<PluginModelInfo> PluginRegistry::Models() const {
  std::vector<PluginModelInfo> out;
  for (const auto& e : entries_) out.push_back(e.info);
  return out;
}

PluginModelInfo PluginRegistry::Find(const std::string& model) const {
  if (const Entry* e = FindEntry(model)) {
    if (!e->info.conflict.empty()) throw ConfigError(e->info.conflict);
    return e->info;
  }
  std::ostringstream os;
  os << "no plugin provides the propulsion model '" << model << "'; looked in:";
  for (const auto& d : search_path_) {
    os << ' ' << d.dir << " (" << OriginName(d.origin);
    if (d.origin == PluginOrigin::kDescription)
      os << ", for " << (d.models.empty() ? "no model" : Join(d.models));
    os << ')';
  }
  os << " (set COLIBRI_PLUGIN_PATH to add folders)";
  os << "; models found:";
  if (entries_.empty()) os << " none";
  for (const auto& e : entries_) os << ' ' << e.info.name << " (" << e.info.library << ')';
  for (const auto& p : problems_) os << "; could not use " << p;
  throw ConfigError(os.str());
}

BlockPtr PluginRegistry::Create(const std::string& model, const PropulsionConfig& config) const {
  const Entry* e = FindEntry(model);
  if (!e || !e->info.conflict.empty()) Find(model);  // throws the full explanation
  const ColibriPluginModel& m = e->lib->manifest->models[e->index];
  PropulsionConfig c = config;
  if (c.input.empty()) c.input = c.name + "." + m.input.name;
  char error[1024] = {0};
  Block* b = m.create(&c, error, sizeof(error));
  if (!b)
    throw ConfigError(std::string(error[0] ? error : "the plugin could not create the model") +
                      " [plugin " + e->lib->path + "]");
  BlockDeleter del;
  del.keep_alive = e->lib;  // the library stays loaded while the block lives
  del.destroy = m.destroy;
  return BlockPtr(b, del);
}

std::string DescribePlugins(const PluginRegistry& reg) {
  std::ostringstream os;
  os << "colibri " << kVersion << "\n";
  os << "search path, in order:\n";
  if (reg.search_path().empty()) os << "  (none)\n";
  for (const auto& d : reg.search_path()) {
    std::error_code ec;
    os << "  " << d.dir << "  [" << OriginName(d.origin);
    if (d.origin == PluginOrigin::kDescription)
      os << "; only for the models it names: " << (d.models.empty() ? "none" : Join(d.models));
    os << "]" << (fs::is_directory(d.dir, ec) ? "" : " (no such folder)") << "\n";
  }
  const auto models = reg.Models();
  os << "models (" << models.size() << "):\n";
  for (const auto& m : models) {
    os << "  " << m.name << "  (" << m.library_name << ' ' << m.version << ", " << m.library
       << ")\n";
    os << "    " << m.description << "\n";
    os << "    found: " << OriginName(m.origin) << "\n";
    os << "    input: <name>." << m.input.Describe()
       << (m.input.description.empty() ? "" : ": " + m.input.description) << "\n";
    for (const auto& p : m.params) {
      char line[512];
      std::snprintf(line, sizeof(line), "    %-12s [%s] %s%s\n", p.name, SiUnit(p.dimension).c_str(),
                    p.description ? p.description : "", p.required ? " (required)" : "");
      os << line;
    }
    for (const auto& d : m.duplicates)
      os << "    also provided by " << d << (m.conflict.empty() ? ": not used" : ": CONFLICT")
         << "\n";
  }
  for (const auto& w : reg.warnings()) os << "warning: " << w << "\n";
  for (const auto& c : reg.conflicts()) os << "error: " << c << "\n";
  for (const auto& i : reg.ignored()) os << "ignored: " << i << "\n";
  for (const auto& p : reg.problems()) os << "could not use: " << p << "\n";
  return os.str();
}

}  // namespace colibri

namespace colibri {

std::shared_ptr<const ComponentKind> PluginRegistry::FindKind(const std::string& element,
                                                              const std::string& model) const {
  if (element != "colibri:propulsion") return nullptr;
  if (model.empty())
    throw ConfigError("missing required attribute 'model' (accepted: a propulsion model a plugin "
                      "provides; `colibri plugins` lists them)");
  const PluginModelInfo info = Find(model);
  PropulsionModelDeclaration d;
  d.name = info.name;
  d.description = info.description;
  d.library = info.library + " (" + info.library_name + " " + info.version + ")";
  d.params = info.params;
  d.input_name = info.input.name;
  d.input_dimension = info.input.dimension;
  d.input_min = info.input.min;
  d.input_max = info.input.max;
  d.input_description = info.input.description;
  return MakePropulsionKind(d, [this, model](const PropulsionConfig& c) { return Create(model, c); });
}

std::vector<std::string> PluginRegistry::Elements() const {
  if (entries_.empty()) return {};
  return {"colibri:propulsion"};
}

}  // namespace colibri
