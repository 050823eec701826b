// The plugin registry (plugin_loader.hpp): scanning folders by manifest,
// loading a library when one of its models or kinds is used, duplicates, the
// kinds' lifetime wrappers, and the `colibri plugins` listing.

#include "colibri/plugin/plugin_loader.hpp"

#include <dlfcn.h>
#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <sstream>

#include "colibri/core/errors.hpp"
#include "colibri/plugin/plugin_abi.hpp"
#include "colibri/plugin/plugin_manifest.hpp"
#include "../core/library_location.hpp"
#include "colibri/version.hpp"

namespace colibri {

namespace fs = std::filesystem;

// A library found by its manifest; opened when one of its models or kinds is
// used, and closed when the last object made from it is gone.
struct PluginRegistry::Library {
  std::string path;           ///< the .so
  std::string file;           ///< its file name (of the file itself, not of a link to it)
  std::string manifest_path;  ///< its manifest file ("" when LoadLibrary found none)
  PluginOrigin origin = PluginOrigin::kPluginPath;
  PluginManifest manifest;  ///< from the file; never changed after construction
  /// Per model, the parameter table with its strings in `manifest`.
  std::vector<std::vector<PropulsionParamSpec>> params;

  std::mutex mutex;  ///< guards the rest (loading happens on first use)
  bool tried = false;
  std::string error;  ///< why it cannot be loaded, once tried
  void* handle = nullptr;
  const ColibriPluginManifest* live = nullptr;

  Library() = default;
  Library(const Library&) = delete;
  Library& operator=(const Library&) = delete;
  ~Library() {
    if (handle) dlclose(handle);
  }

  void SetManifest(PluginManifest m) {
    manifest = std::move(m);
    params.clear();
    for (const auto& model : manifest.models) {
      std::vector<PropulsionParamSpec> table;
      for (const auto& p : model.params)
        table.push_back({p.name.c_str(), p.dimension, p.required, p.default_value,
                         p.description.c_str()});
      params.push_back(std::move(table));
    }
  }

  // Opens the library once, checks its live manifest against the host's stamp
  // and against the manifest file; returns whether this call opened it.
  // Throws the reason (the same every time) if it cannot be used.
  bool Load() {
    std::lock_guard<std::mutex> lock(mutex);
    bool opened = false;
    if (!tried) {
      tried = true;
      try {
        dlerror();
        handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
          const char* why = dlerror();
          throw ConfigError(path + ": cannot load the plugin library: " +
                            (why ? why : "unknown reason"));
        }
        dlerror();
        void* sym = dlsym(handle, COLIBRI_PLUGIN_ENTRY_NAME);
        if (!sym)
          throw ConfigError(path + ": not a colibri plugin: it exports no symbol '" +
                            COLIBRI_PLUGIN_ENTRY_NAME +
                            "' (define one with COLIBRI_PLUGIN in colibri/plugin/register_plugin.hpp)");
        ColibriPluginEntry entry;
        std::memcpy(&entry, &sym, sizeof(entry));
        const ColibriPluginManifest* m = entry();
        if (!m) throw ConfigError(path + ": the plugin's manifest function returned null");
        PluginManifest described = DescribeLiveManifest(*m, path);
        described.file = file;
        if (!manifest_path.empty()) {
          const std::vector<std::string> diffs = PluginManifestDifferences(manifest, described);
          if (!diffs.empty()) {
            std::string where;
            for (const auto& d : diffs) where += (where.empty() ? "" : ", ") + d;
            throw ConfigError(manifest_path +
                              ": stale plugin manifest: it does not describe " + path +
                              " as the library describes itself (they differ at " + where +
                              "); rebuild the plugin (colibri_add_plugin rewrites the manifest "
                              "after every link) or rewrite it with `colibri-plugin-manifest " +
                              path + "`");
          }
        } else {
          SetManifest(std::move(described));
        }
        live = m;
        opened = true;
      } catch (const ConfigError& e) {
        error = e.what();
        live = nullptr;
        if (handle) dlclose(handle);
        handle = nullptr;
      }
    }
    if (!error.empty()) throw ConfigError(error);
    return opened;
  }

  // Creates model `index`'s block; the block keeps `self` (this library) loaded.
  static BlockPtr Create(const std::shared_ptr<Library>& self, int index,
                         const PropulsionConfig& config) {
    const ColibriPluginModel& m = self->live->models[index];
    PropulsionConfig c = config;
    if (c.input.empty()) c.input = c.name + "." + m.input.name;
    char error[1024] = {0};
    Block* b = m.create(&c, error, sizeof(error));
    if (!b)
      throw ConfigError(std::string(error[0] ? error : "the plugin could not create the model") +
                        " [plugin " + self->path + "]");
    BlockDeleter del;
    del.keep_alive = self;  // the library stays loaded while the block lives
    del.destroy = m.destroy;
    return BlockPtr(b, del);
  }
};

// One model name: the library that provides it (the first found) and what its
// manifest says about the model.
struct PluginRegistry::Entry {
  PluginModelInfo info;
  std::shared_ptr<Library> lib;
  int index = 0;  ///< in lib->manifest.models (and in the live table: they agree)
};

// One kind (element, model): the library that provides it and its manifest entry.
struct PluginRegistry::KindEntry {
  PluginKindInfo info;
  std::shared_ptr<Library> lib;
  int index = 0;  ///< in lib->manifest.kinds
};

// What is made and loaded on use (the registry's lookups are const).
struct PluginRegistry::Cache {
  std::mutex mutex;
  std::map<std::pair<std::string, std::string>, std::shared_ptr<const ComponentKind>> kinds;
  std::vector<std::string> loaded;
};

namespace {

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
// (symbolic links resolved); the path itself if it cannot be resolved.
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

std::string KindLabel(const std::string& element, const std::string& model) {
  return "<" + element + (model.empty() ? "" : " model='" + model + "'") + ">";
}

// ---- a plugin's kind, as the host hands it out ---------------------------------------
// The kind, every component it parses and every block those build hold the
// library (`keep`) so that the plugin's code and vtables outlive them.

// Runs plugin code and rethrows what it throws as an exception made here: an
// exception object made in the plugin may point into the plugin (the vtable
// of a type the plugin compiled itself), and the library may be closed while
// the exception is on its way to its handler (the description, and with it
// the last object holding the library, is unwound first).
template <class F>
auto Guarded(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const ConfigError& e) {
    throw ConfigError(e.what());
  } catch (const ModelError& e) {
    throw ModelError(e.what());
  } catch (const SolverError& e) {
    throw SolverError(e.what());
  } catch (const std::exception& e) {
    throw ConfigError(e.what());
  } catch (...) {
    throw ConfigError("a plugin's component kind threw an exception that is not a std::exception");
  }
}

// Forwards to the caller's BuildContext; blocks added get `keep` in their deleter.
class KeepAliveContext final : public BuildContext {
 public:
  KeepAliveContext(BuildContext& inner, std::shared_ptr<void> keep)
      : inner_(inner), keep_(std::move(keep)) {}
  const DescriptionContext& description() const override { return inner_.description(); }
  void Add(BlockPtr block, int rank) override {
    BlockDeleter del = block.get_deleter();
    Block* raw = block.release();
    if (raw) {
      if (del.keep_alive)
        del.keep_alive = std::make_shared<std::pair<std::shared_ptr<void>, std::shared_ptr<void>>>(
            del.keep_alive, keep_);
      else
        del.keep_alive = keep_;
    }
    inner_.Add(BlockPtr(raw, std::move(del)), rank);
  }
  std::vector<const Block*> blocks() const override { return inner_.blocks(); }
  const Block* FindBlock(const std::string& name) const override { return inner_.FindBlock(name); }
  void AddInput(const InputSpec& input) override { inner_.AddInput(input); }
  const std::vector<InputSpec>& inputs() const override { return inner_.inputs(); }
  void Route(const std::string& signal, const std::string& replacement) override {
    inner_.Route(signal, replacement);
  }
  std::string Routed(const std::string& signal) const override { return inner_.Routed(signal); }
  void Drive(const std::string& command) override { inner_.Drive(command); }
  std::vector<CommandRead> Commands() const override { return inner_.Commands(); }

 private:
  BuildContext& inner_;
  std::shared_ptr<void> keep_;
};

// A component a plugin's kind parsed. The parser sets `where` and `kind` on
// this wrapper after Parse: they are handed on before each call.
class PluginComponent final : public Component {
 public:
  PluginComponent(std::unique_ptr<Component> inner, std::shared_ptr<void> keep)
      : keep_(std::move(keep)), inner_(std::move(inner)) {
    where = inner_->where;
    kind = inner_->kind;
    block_names = inner_->block_names;
  }
  // The plugin's component sees the other components of its plugin as they
  // are (not wrapped), so that a family of kinds can find each other.
  void Resolve(const std::vector<Component*>& all) override {
    Sync();
    std::vector<Component*> unwrapped;
    for (Component* c : all) {
      auto* p = dynamic_cast<PluginComponent*>(c);
      unwrapped.push_back(p ? p->inner_.get() : c);
    }
    Guarded([&] { inner_->Resolve(unwrapped); });
    block_names = inner_->block_names;
  }
  void Declare(BuildContext& ctx) const override {
    Sync();
    KeepAliveContext c(ctx, keep_);
    Guarded([&] { inner_->Declare(c); });
  }
  int build_stage() const override { return inner_->build_stage(); }
  int block_rank() const override { return inner_->block_rank(); }
  void Build(BuildContext& ctx) const override {
    Sync();
    KeepAliveContext c(ctx, keep_);
    Guarded([&] { inner_->Build(c); });
  }

 private:
  void Sync() const {
    inner_->where = where;
    inner_->kind = kind;
    inner_->block_names = block_names;
  }
  std::shared_ptr<void> keep_;        // declared first: released after inner_
  std::unique_ptr<Component> inner_;  // made and destroyed by the plugin's code
};

class PluginKind final : public ComponentKind {
 public:
  PluginKind(const ComponentKind* kind, std::shared_ptr<void> keep)
      : keep_(std::move(keep)), kind_(kind) {}
  const ElementSpec& spec() const override { return kind_->spec(); }
  std::unique_ptr<Component> Parse(const ElementReader& element,
                                   DescriptionContext& ctx) const override {
    std::unique_ptr<Component> c = Guarded([&] { return kind_->Parse(element, ctx); });
    if (!c) element.Fail("the plugin's kind returned no component");
    return std::make_unique<PluginComponent>(std::move(c), keep_);
  }

 private:
  std::shared_ptr<void> keep_;
  const ComponentKind* kind_;  // a static object of the plugin
};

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

std::string PluginKindInfo::Label() const { return KindLabel(element, model); }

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
    const std::string& description_dir, const std::vector<std::string>& description_models,
    const std::vector<std::string>& description_elements) {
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
    std::vector<std::string> models, elements;
    for (const auto& m : description_models)
      if (!Contains(models, m)) models.push_back(m);
    for (const auto& e : description_elements)
      if (!Contains(elements, e)) elements.push_back(e);
    path.emplace_back(description_dir, PluginOrigin::kDescription, models, elements);
  }
  return path;
}

std::vector<PluginFolder> DescriptionPluginSearchPath(const std::string& path) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS)
    throw ConfigError(path + ": cannot read the description: " +
                      (doc.ErrorStr() ? doc.ErrorStr() : "unknown error"));
  std::vector<std::string> models, elements;
  const ComponentRegistry& built_in = ComponentRegistry::BuiltIn();
  // Every `model` attribute, at any depth, but those of built-in kinds (a
  // `<colibri:rotor model="disk">`); a propulsion model is always a plugin's.
  auto walk = [&](const tinyxml2::XMLElement* e, auto&& self) -> void {
    for (; e; e = e->NextSiblingElement()) {
      if (const char* m = e->Attribute("model")) {
        const std::string element = e->Name();
        const bool built = element != "colibri:propulsion" && built_in.Find(element, m) != nullptr;
        if (!built && !Contains(models, m)) models.push_back(m);
      }
      self(e->FirstChildElement(), self);
    }
  };
  if (const tinyxml2::XMLElement* robot = doc.RootElement()) {
    walk(robot->FirstChildElement(), walk);
    for (const tinyxml2::XMLElement* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string name = e->Name();
      // (Propulsion models are named by their model attribute.)
      if (name.rfind("colibri:", 0) == 0 && name != "colibri:propulsion" &&
          !built_in.KnowsElement(name) && !Contains(elements, name))
        elements.push_back(name);
    }
  }
  const std::string dir = fs::path(path).parent_path().string();
  return PluginRegistry::DefaultSearchPath(dir.empty() ? "." : dir, models, elements);
}

PluginRegistry::PluginRegistry(std::vector<PluginFolder> search_path)
    : search_path_(std::move(search_path)), cache_(std::make_unique<Cache>()) {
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
        lib = Scan(f, folder.origin);
      } catch (const ConfigError& e) {
        problems_.push_back(e.what());
        continue;
      }
      if (folder.origin == PluginOrigin::kDescription) {
        bool wanted = false;
        std::vector<std::string> provides;
        for (const auto& m : lib->manifest.models) {
          provides.push_back(m.name);
          wanted |= Contains(folder.models, m.name);
        }
        for (const auto& k : lib->manifest.kinds) {
          provides.push_back(KindLabel(k.element, k.model));
          wanted |= Contains(folder.elements, k.element) ||
                    (!k.model.empty() && Contains(folder.models, k.model));
        }
        if (!wanted) {
          ignored_.push_back(f + " (provides " + Join(provides) +
                             "; the description names none of them)");
          continue;
        }
        Register(lib, &folder);
      } else {
        Register(lib, nullptr);
      }
      libraries_.push_back(std::move(lib));
    }
  }
}

PluginRegistry::~PluginRegistry() = default;

std::shared_ptr<PluginRegistry::Library> PluginRegistry::Scan(const std::string& path,
                                                              PluginOrigin origin) {
  const std::string manifest_path = PluginManifestPath(path);
  std::error_code ec;
  if (!fs::exists(manifest_path, ec))
    throw ConfigError(path + ": no plugin manifest beside it (" + manifest_path +
                      "): a plugin library ships with its declarative manifest, written when "
                      "colibri_add_plugin builds it; rebuild the plugin with colibri_add_plugin, "
                      "or write the manifest with `colibri-plugin-manifest " + path + "`");
  PluginManifest m;
  try {
    m = ReadPluginManifest(manifest_path);
  } catch (const ConfigError& e) {
    throw ConfigError(path + ": its manifest cannot be read: " + e.what());
  }
  const std::string diff = CompareStamps(m.stamp, internal::MakeStamp());
  if (!diff.empty())
    throw ConfigError(path + ": ABI mismatch, rebuild the plugin against this colibri:" + diff +
                      " (from its manifest " + manifest_path + ")");
  const std::string file = fs::path(path).filename().string();
  if (m.file != file)
    throw ConfigError(path + ": its manifest " + manifest_path + " describes '" + m.file +
                      "', not " + file +
                      " (a renamed library needs its manifest rewritten: `colibri-plugin-manifest " +
                      path + "`)");
  try {
    CheckPluginManifest(m, manifest_path);
  } catch (const ConfigError& e) {
    throw ConfigError(path + ": its manifest is not usable: " + e.what());
  }
  auto lib = std::make_shared<Library>();
  lib->path = path;
  lib->file = file;
  lib->manifest_path = manifest_path;
  lib->origin = origin;
  lib->SetManifest(std::move(m));
  return lib;
}

void PluginRegistry::LoadLibrary(const std::string& path, PluginOrigin origin) {
  const std::string canonical = Canonical(path);
  for (const auto& l : libraries_)
    if (SameFile(Canonical(l->path), canonical)) return;  // already found: the same file
  auto lib = std::make_shared<Library>();
  lib->path = path;
  lib->file = fs::path(canonical).filename().string();
  lib->origin = origin;
  // Beside the file itself (a link's target), named as the build named it.
  const std::string manifest_path = PluginManifestPath(canonical);
  std::error_code ec;
  if (fs::exists(manifest_path, ec)) {
    PluginManifest m = ReadPluginManifest(manifest_path);
    const std::string diff = CompareStamps(m.stamp, internal::MakeStamp());
    if (!diff.empty())
      throw ConfigError(path + ": ABI mismatch, rebuild the plugin against this colibri:" + diff +
                        " (from its manifest " + manifest_path + ")");
    lib->manifest_path = manifest_path;
    lib->SetManifest(std::move(m));
  }
  lib->Load();  // throws the reason; without a manifest file, takes the live one
  {
    std::lock_guard<std::mutex> lock(cache_->mutex);
    cache_->loaded.push_back(path);
  }
  seen_.push_back(canonical);
  Register(lib, nullptr);
  libraries_.push_back(std::move(lib));
}

void PluginRegistry::Register(const std::shared_ptr<Library>& lib, const PluginFolder* only) {
  const PluginManifest& man = lib->manifest;
  const std::string here = lib->path + " (" + OriginName(lib->origin) + ")";
  // Whether a second provider is resolved by the user's order (a warning) or
  // is a conflict; returns the conflict message or "".
  auto duplicate = [&](const std::string& what, const std::string& used_path, PluginOrigin used_origin,
                       std::vector<std::string>& duplicates) -> std::string {
    const std::string used = used_path + " (" + OriginName(used_origin) + ")";
    duplicates.push_back(here);
    if (used_origin == PluginOrigin::kPluginPath || lib->origin == PluginOrigin::kPluginPath) {
      warnings_.push_back(what + " is provided by " + used + " and by " + here + ": using " +
                          used_path + ", the first in the order COLIBRI_PLUGIN_PATH sets");
      return "";
    }
    const std::string msg =
        what + " is provided by two libraries, " + used + " and " + here +
        ": remove one of them, or put the folder of the one to use on COLIBRI_PLUGIN_PATH "
        "(searched first; a duplicate found through it is used with a warning)";
    conflicts_.push_back(msg);
    return msg;
  };
  for (size_t k = 0; k < man.models.size(); ++k) {
    const PluginManifest::Model& m = man.models[k];
    if (only && !Contains(only->models, m.name)) continue;
    Entry* existing = nullptr;
    for (auto& e : entries_)
      if (e.info.name == m.name) existing = &e;
    if (!existing) {
      Entry e;
      PluginModelInfo& info = e.info;
      info.name = m.name;
      info.description = m.description;
      info.library = lib->path;
      info.library_name = man.library;
      info.version = man.version;
      info.origin = lib->origin;
      info.params = lib->params[k];
      info.input.name = m.input.name;
      info.input.dimension = m.input.dimension;
      info.input.min = m.input.min;
      info.input.max = m.input.max;
      info.input.description = m.input.description;
      e.lib = lib;
      e.index = static_cast<int>(k);
      entries_.push_back(std::move(e));
      continue;
    }
    PluginModelInfo& info = existing->info;
    const std::string msg = duplicate("the propulsion model '" + info.name + "'", info.library,
                                      info.origin, info.duplicates);
    if (!msg.empty()) info.conflict += (info.conflict.empty() ? "" : "; ") + msg;
  }
  const ComponentRegistry& built_in = ComponentRegistry::BuiltIn();
  for (size_t k = 0; k < man.kinds.size(); ++k) {
    const PluginManifest::Kind& kd = man.kinds[k];
    if (only && !Contains(only->elements, kd.element) &&
        !(!kd.model.empty() && Contains(only->models, kd.model)))
      continue;
    const std::string label = KindLabel(kd.element, kd.model);
    if (built_in.KnowsElement(kd.element) &&
        (kd.model.empty() || Contains(built_in.Models(kd.element), kd.model))) {
      warnings_.push_back("the kind " + label + " of " + here +
                          " is built into colibri: the built-in one is used");
      continue;
    }
    KindEntry* existing = nullptr;
    for (auto& e : kinds_)
      if (e.info.element == kd.element && e.info.model == kd.model) existing = &e;
    if (!existing) {
      KindEntry e;
      PluginKindInfo& info = e.info;
      info.element = kd.element;
      info.model = kd.model;
      info.description = kd.description;
      info.spec = kd.spec;
      info.library = lib->path;
      info.library_name = man.library;
      info.version = man.version;
      info.origin = lib->origin;
      e.lib = lib;
      e.index = static_cast<int>(k);
      kinds_.push_back(std::move(e));
      continue;
    }
    PluginKindInfo& info = existing->info;
    const std::string msg =
        duplicate("the kind " + label, info.library, info.origin, info.duplicates);
    if (!msg.empty()) info.conflict += (info.conflict.empty() ? "" : "; ") + msg;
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

std::vector<PluginKindInfo> PluginRegistry::Kinds() const {
  std::vector<PluginKindInfo> out;
  for (const auto& e : kinds_) out.push_back(e.info);
  return out;
}

std::vector<std::string> PluginRegistry::loaded() const {
  std::lock_guard<std::mutex> lock(cache_->mutex);
  return cache_->loaded;
}

std::vector<std::string> PluginRegistry::Elements() const {
  std::vector<std::string> out;
  if (!entries_.empty()) out.push_back("colibri:propulsion");
  for (const auto& k : kinds_)
    if (!Contains(out, k.info.element)) out.push_back(k.info.element);
  return out;
}

std::string PluginRegistry::LookedIn() const {
  std::ostringstream os;
  os << "looked in:";
  for (const auto& d : search_path_) {
    os << ' ' << d.dir << " (" << OriginName(d.origin);
    if (d.origin == PluginOrigin::kDescription) {
      std::vector<std::string> names = d.models;
      for (const auto& e : d.elements) names.push_back("<" + e + ">");
      os << ", for " << (names.empty() ? "no model" : Join(names));
    }
    os << ')';
  }
  os << " (set COLIBRI_PLUGIN_PATH to add folders)";
  return os.str();
}

void PluginRegistry::ThrowNotFound(const std::string& what, const std::string& found) const {
  std::ostringstream os;
  os << "no plugin provides " << what << "; " << LookedIn() << "; " << found;
  for (const auto& p : problems_) os << "; could not use " << p;
  throw ConfigError(os.str());
}

PluginModelInfo PluginRegistry::Find(const std::string& model) const {
  const Entry* e = FindEntry(model);
  if (!e) {
    std::string found = "models found:";
    if (entries_.empty()) found += " none";
    for (const auto& x : entries_) found += " " + x.info.name + " (" + x.info.library + ")";
    ThrowNotFound("the propulsion model '" + model + "'", found);
  }
  if (!e->info.conflict.empty()) throw ConfigError(e->info.conflict);
  bool opened = false;
  try {
    opened = e->lib->Load();
  } catch (const ConfigError& err) {
    throw ConfigError("the propulsion model '" + model + "' cannot be used: " + err.what());
  }
  if (opened) {
    std::lock_guard<std::mutex> lock(cache_->mutex);
    cache_->loaded.push_back(e->lib->path);
  }
  return e->info;
}

BlockPtr PluginRegistry::Create(const std::string& model, const PropulsionConfig& config) const {
  Find(model);  // throws the full explanation; loads the library
  const Entry* e = FindEntry(model);
  return Library::Create(e->lib, e->index, config);
}

std::shared_ptr<const ComponentKind> PluginRegistry::FindKind(const std::string& element,
                                                              const std::string& model) const {
  if (element == "colibri:propulsion") {
    // Always a plugin's: a model no plugin provides is Find's explanation.
    if (model.empty()) {
      std::string found;
      for (const auto& x : entries_) found += (found.empty() ? "" : ", ") + x.info.name;
      throw ConfigError("missing required attribute 'model' (accepted: a propulsion model a plugin "
                        "provides; `colibri plugins` lists them: " + found + ")");
    }
    const PluginModelInfo info = Find(model);  // throws; loads the library
    std::lock_guard<std::mutex> lock(cache_->mutex);
    auto& cached = cache_->kinds[{element, model}];
    if (cached) return cached;
    const Entry* e = FindEntry(model);
    PropulsionModelDeclaration d;
    d.name = info.name;
    d.description = info.description;
    d.library = info.library + " (" + info.library_name + " " + info.version + ")";
    d.params = info.params;  // strings in e->lib's manifest, which the create function holds
    d.input_name = info.input.name;
    d.input_dimension = info.input.dimension;
    d.input_min = info.input.min;
    d.input_max = info.input.max;
    d.input_description = info.input.description;
    std::shared_ptr<Library> lib = e->lib;
    const int index = e->index;
    // The create function holds the library: the kind, its components and
    // their blocks keep it loaded (and the parameter strings of `d` valid).
    cached = MakePropulsionKind(std::move(d), [lib, index](const PropulsionConfig& config) {
      return Library::Create(lib, index, config);
    });
    return cached;
  }

  const KindEntry* match = nullptr;
  bool element_known = false;
  for (const auto& k : kinds_) {
    if (k.info.element != element) continue;
    element_known = true;
    if (model.empty() ? (k.info.model.empty() || k.info.spec.default_model) : k.info.model == model) {
      match = &k;
      break;
    }
  }
  if (!element_known) return nullptr;
  if (!match) {
    std::string found = "kinds found for <" + element + ">:";
    for (const auto& k : kinds_)
      if (k.info.element == element) found += " " + k.info.Label() + " (" + k.info.library + ")";
    ThrowNotFound(KindLabel(element, model), found);
  }
  if (!match->info.conflict.empty()) throw ConfigError(match->info.conflict);
  bool opened = false;
  try {
    opened = match->lib->Load();
  } catch (const ConfigError& err) {
    throw ConfigError("the kind " + match->info.Label() + " cannot be used: " + err.what());
  }
  std::lock_guard<std::mutex> lock(cache_->mutex);
  if (opened) cache_->loaded.push_back(match->lib->path);
  auto& cached = cache_->kinds[{element, model}];
  if (!cached) {
    const ComponentKind* kind = match->lib->live->kinds[match->index].kind();
    cached = std::make_shared<PluginKind>(kind, match->lib);
  }
  return cached;
}

namespace {

void DescribeSpec(std::ostringstream& os, const ElementSpec& s, const std::string& indent) {
  for (const auto& a : s.attributes) {
    std::vector<std::string> notes;
    if (a.required) notes.push_back("required");
    if (!a.accepted.empty()) notes.push_back(a.accepted);
    os << indent << "attribute " << a.name << (notes.empty() ? "" : " (" + Join(notes, "; ") + ")")
       << (a.doc.empty() ? "" : ": " + a.doc) << "\n";
  }
  for (const auto& p : s.params) {
    char line[512];
    std::snprintf(line, sizeof(line), "%s%-12s [%s] %s%s\n", indent.c_str(), p.name.c_str(),
                  SiUnit(p.dimension).c_str(), p.doc.c_str(),
                  p.required ? " (required)" : (" (default " + Number(p.default_value) + ")").c_str());
    os << line;
  }
  for (const auto& c : s.children) {
    os << indent << "<" << c.element << ">" << (c.doc.empty() ? "" : ": " + c.doc) << "\n";
    DescribeSpec(os, c, indent + "  ");
  }
}

}  // namespace

std::string DescribePlugins(const PluginRegistry& reg) {
  std::ostringstream os;
  os << "colibri " << kVersion << "\n";
  os << "search path, in order:\n";
  if (reg.search_path().empty()) os << "  (none)\n";
  for (const auto& d : reg.search_path()) {
    std::error_code ec;
    os << "  " << d.dir << "  [" << OriginName(d.origin);
    if (d.origin == PluginOrigin::kDescription) {
      os << "; only for the models it names: " << (d.models.empty() ? "none" : Join(d.models));
      if (!d.elements.empty()) {
        std::vector<std::string> names;
        for (const auto& e : d.elements) names.push_back("<" + e + ">");
        os << "; and the elements: " << Join(names);
      }
    }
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
  const auto kinds = reg.Kinds();
  if (!kinds.empty()) {
    os << "kinds (" << kinds.size() << "):\n";
    for (const auto& k : kinds) {
      os << "  " << k.Label() << "  (" << k.library_name << ' ' << k.version << ", " << k.library
         << ")\n";
      os << "    " << k.description << "\n";
      os << "    found: " << OriginName(k.origin) << "\n";
      DescribeSpec(os, k.spec, "    ");
      for (const auto& d : k.duplicates)
        os << "    also provided by " << d << (k.conflict.empty() ? ": not used" : ": CONFLICT")
           << "\n";
    }
  }
  for (const auto& w : reg.warnings()) os << "warning: " << w << "\n";
  for (const auto& c : reg.conflicts()) os << "error: " << c << "\n";
  for (const auto& i : reg.ignored()) os << "ignored: " << i << "\n";
  for (const auto& p : reg.problems()) os << "could not use: " << p << "\n";
  return os.str();
}

}  // namespace colibri
