#pragma once
/// @file
/// Finding and loading propulsion plugins (SPEC §8, docs/plugins.md).
///
/// The default search path, in order:
///
///   1. the folders of the environment variable `COLIBRI_PLUGIN_PATH` (colon
///      separated), in their order;
///   2. the plugin folder next to the libcolibri in use,
///      `<folder of libcolibri.so>/colibri/plugins`, found at run time with
///      dladdr — `<prefix>/lib/colibri/plugins` for an installed colibri
///      wherever it was installed, `<build>/lib/colibri/plugins` in a build
///      tree (which is laid out like the install);
///   3. the folder of the aircraft description being read, but only for the
///      propulsion models that description names: a library found there is
///      opened to read its manifest and used only if it provides one of those
///      models (only those of its models are registered); any other library
///      there is closed again and ignored.
///
/// Nothing else is searched: no folder fixed when colibri was configured, no
/// build tree. Every `libcolibri_*.so` found is opened (RTLD_NOW | RTLD_LOCAL)
/// once — the same file reached twice (a symbolic link, a folder listed twice)
/// counts once — and its manifest is checked against the host's ABI stamp.
///
/// Two different libraries that provide the same model name: if either was
/// found through `COLIBRI_PLUGIN_PATH` (the user set an order), the first found
/// is used and a warning names both (`warnings()`); otherwise it is a conflict,
/// recorded when scanning (`conflicts()`, listed by `colibri plugins`) and
/// raised as a ConfigError naming both files when the model is asked for
/// (`Find`, `Create`), so that a conflict on a model nobody uses stops nothing.
///
/// Every object a plugin creates keeps its library loaded until the object is
/// destroyed (by the plugin's own destroy function).

#include <memory>
#include <string>
#include <vector>

#include "colibri/core/aircraft.hpp"
#include "colibri/registry/component.hpp"
#include "colibri/components/propulsion_model.hpp"

namespace colibri {

/// Why a folder is on the search path.
enum class PluginOrigin {
  kPluginPath,     ///< a folder of COLIBRI_PLUGIN_PATH, or given by the program: an order the user set
  kNextToLibrary,  ///< <folder of libcolibri>/colibri/plugins
  kDescription,    ///< an aircraft description's folder, for the models it names only
};

/// "COLIBRI_PLUGIN_PATH", "next to libcolibri", "the description's folder".
std::string OriginName(PluginOrigin origin);

/// One folder of the search path.
struct PluginFolder {
  PluginFolder() = default;
  /// A folder `dir` (implicitly from a string: a folder the program chose,
  /// treated as one of COLIBRI_PLUGIN_PATH).
  PluginFolder(std::string dir, PluginOrigin origin = PluginOrigin::kPluginPath,
               std::vector<std::string> models = {})
      : dir(std::move(dir)), origin(origin), models(std::move(models)) {}
  std::string dir;
  PluginOrigin origin = PluginOrigin::kPluginPath;
  /// kDescription only: the models the description names; the folder's
  /// libraries are used for these and nothing else.
  std::vector<std::string> models;
};

/// The input a model reads, as its plugin declares it (host-owned copy of the
/// manifest's PropulsionInputSpec).
struct PluginInputInfo {
  std::string name;  ///< default signal "<block>.<name>"
  Dimension dimension = Dimension::kVoltage;
  double min = 0.0, max = 0.0;  ///< physical range [SI]; ±infinity where open
  std::string description;
  /// e.g. "throttle [-] in [0, 1]", "voltage [V], any value", "voltage [V] >= 0".
  std::string Describe() const;
};

struct PluginModelInfo {
  std::string name, description;
  std::string library;       ///< path of the shared library (the one used)
  std::string library_name;  ///< the plugin's own name and version
  std::string version;
  PluginOrigin origin = PluginOrigin::kPluginPath;  ///< how that library was found
  std::vector<PropulsionParamSpec> params;
  PluginInputInfo input;
  /// Other libraries that provide the same model name, in search order, as
  /// "path (origin)": not used.
  std::vector<std::string> duplicates;
  /// Non-empty when those duplicates are a conflict (no library of the pair
  /// was found through COLIBRI_PLUGIN_PATH): the message Find and Create throw.
  std::string conflict;
};

class PluginRegistry {
 public:
  /// The default search path (file comment): the COLIBRI_PLUGIN_PATH folders,
  /// the folder next to libcolibri, and, if `description_dir` is not empty,
  /// that folder for the models `description_models` only.
  static std::vector<PluginFolder> DefaultSearchPath(
      const std::string& description_dir = "",
      const std::vector<std::string>& description_models = {});
  /// `<folder of the libcolibri in use>/colibri/plugins` ("" if dladdr fails).
  static std::string NextToLibraryDir();

  /// Scans the folders for plugins. Libraries that cannot be used (missing
  /// symbol, ABI mismatch, not loadable) are recorded as problems, not errors:
  /// they become errors only when a model they might provide is asked for.
  /// Duplicate model names are recorded as warnings or conflicts (file comment).
  explicit PluginRegistry(std::vector<PluginFolder> search_path);
  ~PluginRegistry();
  PluginRegistry(const PluginRegistry&) = delete;
  PluginRegistry& operator=(const PluginRegistry&) = delete;

  /// Loads one library by path (as if found in a COLIBRI_PLUGIN_PATH folder,
  /// after those scanned); throws ConfigError naming it and the reason.
  void LoadLibrary(const std::string& path, PluginOrigin origin = PluginOrigin::kPluginPath);

  const std::vector<PluginFolder>& search_path() const { return search_path_; }
  /// Every model found, each name once, in search order; with the library
  /// used, its duplicates and any conflict.
  std::vector<PluginModelInfo> Models() const;
  /// "path: reason" for every library that could not be used.
  const std::vector<std::string>& problems() const { return problems_; }
  /// Duplicates resolved by the order the user set (COLIBRI_PLUGIN_PATH), each
  /// naming the library used and the one not used. The CLI prints them on stderr.
  const std::vector<std::string>& warnings() const { return warnings_; }
  /// Duplicates that are errors (the messages Find and Create throw).
  const std::vector<std::string>& conflicts() const { return conflicts_; }
  /// Libraries in a description's folder that provide none of the models the
  /// description names: "path (provides a, b)". Closed, not used.
  const std::vector<std::string>& ignored() const { return ignored_; }

  /// The model's information; throws ConfigError naming both files if two
  /// libraries conflict on it, or listing where it looked, what it found, and
  /// the libraries it could not use, if no plugin provides it.
  PluginModelInfo Find(const std::string& model) const;
  /// Creates a model's block. An empty `config.input` becomes
  /// "<config.name>.<declared input name>". Errors (unknown or missing
  /// parameters, ...) come back as ConfigError with the plugin's message.
  BlockPtr Create(const std::string& model, const PropulsionConfig& config) const;

  /// The component kind a plugin provides for a description element and the
  /// value of its `model` attribute ("" if none): a propulsion model as the
  /// kind of `<colibri:propulsion model="...">` (MakePropulsionKind), or a
  /// kind a plugin registers for an element of its own. nullptr if no plugin
  /// provides that element; for an element plugins provide but not that
  /// model, a ConfigError listing where it looked and what it found (as Find).
  std::shared_ptr<const ComponentKind> FindKind(const std::string& element,
                                                const std::string& model) const;
  /// The description elements the plugins found provide, e.g. "colibri:propulsion".
  std::vector<std::string> Elements() const;

 private:
  struct Library;
  struct Entry;
  std::shared_ptr<Library> Open(const std::string& path) const;
  void Register(const std::shared_ptr<Library>& lib, const std::vector<std::string>& only);
  const Entry* FindEntry(const std::string& model) const;

  std::vector<PluginFolder> search_path_;
  std::vector<std::shared_ptr<Library>> libraries_;
  std::vector<Entry> entries_;
  std::vector<std::string> seen_;  ///< canonical paths of every file considered
  std::vector<std::string> problems_, warnings_, conflicts_, ignored_;
};

/// The search path for the description file `path`: DefaultSearchPath with its
/// folder for the models its `<colibri:propulsion model="...">` elements name.
/// Throws ConfigError if the file cannot be read as XML.
std::vector<PluginFolder> DescriptionPluginSearchPath(const std::string& path);

/// What `colibri plugins` prints: colibri's version, the search path with the
/// origin of each folder, each model once with its library, the input it
/// reads (dimension, range) and its parameters, then the duplicates (warnings
/// and conflicts), the ignored libraries and those that could not be used.
std::string DescribePlugins(const PluginRegistry& registry);

}  // namespace colibri
