#pragma once
/// @file
/// Finding and loading propulsion plugins (SPEC §8).
///
/// Search path, in order: the folders in the environment variable
/// `COLIBRI_PLUGIN_PATH` (colon separated), the folder of the aircraft
/// description, the plugin folder next to the loaded libcolibri
/// (`<libdir>/colibri/plugins`, wherever it was installed), the configured
/// install folder, and this build's own plugin folder. Every `libcolibri_*.so` found is opened
/// (RTLD_NOW | RTLD_LOCAL) and its manifest checked against the host's ABI
/// stamp; models are found by their registered name. Every object a plugin
/// creates keeps its library loaded until the object is destroyed (by the
/// plugin's own destroy function).

#include <memory>
#include <string>
#include <vector>

#include "colibri/core/aircraft.hpp"
#include "colibri/propulsion/propulsion_model.hpp"

namespace colibri {

struct PluginModelInfo {
  std::string name, description;
  std::string library;       ///< path of the shared library
  std::string library_name;  ///< the plugin's own name and version
  std::string version;
  std::vector<PropulsionParamSpec> params;
};

class PluginRegistry {
 public:
  /// The default search path, with `description_dir` (may be empty) in its place.
  static std::vector<std::string> DefaultSearchPath(const std::string& description_dir = "");

  /// Scans the folders for plugins. Libraries that cannot be used (missing
  /// symbol, ABI mismatch, not loadable) are recorded as problems, not errors:
  /// they become errors only when a model they might provide is asked for.
  explicit PluginRegistry(std::vector<std::string> search_path);
  ~PluginRegistry();
  PluginRegistry(const PluginRegistry&) = delete;
  PluginRegistry& operator=(const PluginRegistry&) = delete;

  /// Loads one library by path; throws ConfigError naming it and the reason.
  void LoadLibrary(const std::string& path);

  const std::vector<std::string>& search_path() const { return search_path_; }
  std::vector<PluginModelInfo> Models() const;
  /// "path: reason" for every library that could not be used.
  const std::vector<std::string>& problems() const { return problems_; }

  /// The model's information; throws ConfigError listing where it looked, what
  /// it found, and the libraries it could not use, if no plugin provides it.
  PluginModelInfo Find(const std::string& model) const;
  /// Creates a model's block. Errors (unknown or missing parameters, ...) come
  /// back as ConfigError with the plugin's message.
  BlockPtr Create(const std::string& model, const PropulsionConfig& config) const;

 private:
  struct Library;
  std::vector<std::string> search_path_;
  std::vector<std::shared_ptr<Library>> libraries_;
  std::vector<std::string> problems_;
};

}  // namespace colibri
