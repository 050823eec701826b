#include "colibri/plugin/plugin_loader.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "colibri/core/errors.hpp"
#include "colibri/plugin/plugin_abi.hpp"

#ifndef COLIBRI_PLUGIN_INSTALL_DIR
#define COLIBRI_PLUGIN_INSTALL_DIR ""
#endif
#ifndef COLIBRI_PLUGIN_BUILD_DIR
#define COLIBRI_PLUGIN_BUILD_DIR ""
#endif

namespace colibri {

// An open library; closed when the last object made from it is gone.
struct PluginRegistry::Library {
  std::string path;
  void* handle = nullptr;
  const ColibriPluginManifest* manifest = nullptr;
  ~Library() {
    if (handle) dlclose(handle);
  }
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

}  // namespace

namespace {
// The folder libcolibri was loaded from, found at run time, so that an
// installed colibri finds <its libdir>/colibri/plugins wherever it was
// installed (cmake --install --prefix moves it after configuration).
std::string LoadedPluginDir() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&LoadedPluginDir), &info) == 0 || !info.dli_fname)
    return "";
  std::error_code ec;
  const std::filesystem::path lib = std::filesystem::weakly_canonical(info.dli_fname, ec);
  if (ec) return "";
  return (lib.parent_path() / "colibri" / "plugins").string();
}
}  // namespace

std::vector<std::string> PluginRegistry::DefaultSearchPath(const std::string& description_dir) {
  std::vector<std::string> path;
  if (const char* env = std::getenv("COLIBRI_PLUGIN_PATH")) {
    std::stringstream ss(env);
    std::string dir;
    while (std::getline(ss, dir, ':'))
      if (!dir.empty()) path.push_back(dir);
  }
  if (!description_dir.empty()) path.push_back(description_dir);
  auto add = [&](const std::string& dir) {
    if (!dir.empty() && std::find(path.begin(), path.end(), dir) == path.end()) path.push_back(dir);
  };
  add(LoadedPluginDir());  // installed: <libdir>/colibri/plugins next to libcolibri
  add(COLIBRI_PLUGIN_INSTALL_DIR);
  add(COLIBRI_PLUGIN_BUILD_DIR);
  return path;
}

PluginRegistry::PluginRegistry(std::vector<std::string> search_path)
    : search_path_(std::move(search_path)) {
  namespace fs = std::filesystem;
  std::vector<std::string> seen;
  for (const auto& dir : search_path_) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      const std::string f = e.path().filename().string();
      if (f.rfind("libcolibri_", 0) == 0 && e.path().extension() == ".so")
        files.push_back(fs::weakly_canonical(e.path(), ec).string());
    }
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      if (std::find(seen.begin(), seen.end(), f) != seen.end()) continue;
      seen.push_back(f);
      try {
        LoadLibrary(f);
      } catch (const ConfigError& e) {
        problems_.push_back(e.what());
      }
    }
  }
}

PluginRegistry::~PluginRegistry() = default;

void PluginRegistry::LoadLibrary(const std::string& path) {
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
  for (int k = 0; k < m->num_models; ++k)
    if (!m->models[k].name || !m->models[k].create || !m->models[k].destroy)
      throw ConfigError(path + ": model " + std::to_string(k) + " of the manifest is incomplete");
  lib->manifest = m;
  libraries_.push_back(std::move(lib));
}

std::vector<PluginModelInfo> PluginRegistry::Models() const {
  std::vector<PluginModelInfo> out;
  for (const auto& lib : libraries_)
    for (int k = 0; k < lib->manifest->num_models; ++k) {
      const ColibriPluginModel& m = lib->manifest->models[k];
      PluginModelInfo info;
      info.name = m.name;
      info.description = m.description ? m.description : "";
      info.library = lib->path;
      info.library_name = lib->manifest->library ? lib->manifest->library : "";
      info.version = lib->manifest->version ? lib->manifest->version : "";
      info.params.assign(m.params, m.params + m.num_params);
      out.push_back(std::move(info));
    }
  return out;
}

PluginModelInfo PluginRegistry::Find(const std::string& model) const {
  for (const auto& info : Models())
    if (info.name == model) return info;
  std::ostringstream os;
  os << "no plugin provides the propulsion model '" << model << "'; looked in:";
  for (const auto& d : search_path_) os << ' ' << d;
  os << " (set COLIBRI_PLUGIN_PATH to add folders)";
  const auto models = Models();
  os << "; models found:";
  if (models.empty()) os << " none";
  for (const auto& m : models) os << ' ' << m.name << " (" << m.library << ')';
  for (const auto& p : problems_) os << "; could not use " << p;
  throw ConfigError(os.str());
}

BlockPtr PluginRegistry::Create(const std::string& model, const PropulsionConfig& config) const {
  for (const auto& lib : libraries_)
    for (int k = 0; k < lib->manifest->num_models; ++k) {
      const ColibriPluginModel& m = lib->manifest->models[k];
      if (model != m.name) continue;
      char error[1024] = {0};
      Block* b = m.create(&config, error, sizeof(error));
      if (!b)
        throw ConfigError(std::string(error[0] ? error : "the plugin could not create the model") +
                          " [plugin " + lib->path + "]");
      BlockDeleter del;
      del.keep_alive = lib;  // the library stays loaded while the block lives
      del.destroy = m.destroy;
      return BlockPtr(b, del);
    }
  Find(model);  // throws the full explanation
  throw ConfigError("no plugin provides '" + model + "'");
}

}  // namespace colibri
