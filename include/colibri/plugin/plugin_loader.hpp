#pragma once
/// @file
/// Finding and loading plugins: propulsion models and component kinds (SPEC §8,
/// docs/plugins.md).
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
///   3. the folder of the aircraft description being read, but only for what
///      that description names: a library found there is used only for the
///      propulsion models named by a `model` attribute of the description and
///      the kinds of the elements it uses that are not built in (a kind for a
///      built-in element with a `model`, e.g. `<colibri:rotor model="x">`, when
///      it names that model); any other library there is ignored.
///
/// Nothing else is searched: no folder fixed when colibri was configured, no
/// build tree. The scan reads manifests only — each `libcolibri_<name>.so`
/// found must have its declarative manifest `libcolibri_<name>.manifest.json`
/// beside it (plugin_manifest.hpp), whose ABI stamp must equal the host's — and
/// runs no plugin code: a library without a manifest, with an unreadable one or
/// with another stamp is recorded as a problem (`problems()`). The same file
/// reached twice (a symbolic link, a folder listed twice) counts once.
///
/// A library is opened (dlopen, RTLD_NOW | RTLD_LOCAL) only when one of its
/// models or kinds is asked for (`Find`, `Create`, `FindKind`); then its live
/// manifest is checked against the host's stamp and compared with the file (a
/// stale manifest is an error naming the file). `loaded()` lists the libraries
/// opened so far.
///
/// Two different libraries that provide the same model name, or a kind for the
/// same element and model: if either was found through `COLIBRI_PLUGIN_PATH`
/// (the user set an order), the first found is used and a warning names both
/// (`warnings()`); otherwise it is a conflict, recorded when scanning
/// (`conflicts()`, listed by `colibri plugins`) and raised as a ConfigError
/// naming both files when the model or kind is asked for, so that a conflict
/// nobody uses stops nothing.
///
/// Every object a plugin creates (a block, a kind, a component) keeps its
/// library loaded until it is destroyed.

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
  kDescription,    ///< an aircraft description's folder, for what it names only
};

/// "COLIBRI_PLUGIN_PATH", "next to libcolibri", "the description's folder".
std::string OriginName(PluginOrigin origin);

/// One folder of the search path.
struct PluginFolder {
  PluginFolder() = default;
  /// A folder `dir` (implicitly from a string: a folder the program chose,
  /// treated as one of COLIBRI_PLUGIN_PATH).
  PluginFolder(std::string dir, PluginOrigin origin = PluginOrigin::kPluginPath,
               std::vector<std::string> models = {}, std::vector<std::string> elements = {})
      : dir(std::move(dir)), origin(origin), models(std::move(models)),
        elements(std::move(elements)) {}
  std::string dir;
  PluginOrigin origin = PluginOrigin::kPluginPath;
  /// kDescription only: the values of the description's `model` attributes;
  /// the folder's libraries are used for these models (propulsion models, and
  /// kinds with these models) ...
  std::vector<std::string> models;
  /// ... and for the kinds of these elements (the description's elements that
  /// are not built in), and nothing else.
  std::vector<std::string> elements;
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
  /// The parameters as the manifest declares them (their strings belong to
  /// the registry: valid while it lives).
  std::vector<PropulsionParamSpec> params;
  PluginInputInfo input;
  /// Other libraries that provide the same model name, in search order, as
  /// "path (origin)": not used.
  std::vector<std::string> duplicates;
  /// Non-empty when those duplicates are a conflict (no library of the pair
  /// was found through COLIBRI_PLUGIN_PATH): the message Find and Create throw.
  std::string conflict;
};

/// A component kind a plugin provides, as its manifest declares it.
struct PluginKindInfo {
  std::string element;  ///< e.g. "colibri:battery"
  std::string model;    ///< "" for an element without models
  std::string description;
  ElementSpec spec;          ///< what the element accepts
  std::string library;       ///< path of the shared library (the one used)
  std::string library_name;  ///< the plugin's own name and version
  std::string version;
  PluginOrigin origin = PluginOrigin::kPluginPath;
  /// Other libraries that provide the same kind, "path (origin)": not used.
  std::vector<std::string> duplicates;
  /// Non-empty when those duplicates are a conflict: the message FindKind throws.
  std::string conflict;
  /// "<colibri:battery>" or "<colibri:rotor model='x'>".
  std::string Label() const;
};

class PluginRegistry {
 public:
  /// The default search path (file comment): the COLIBRI_PLUGIN_PATH folders,
  /// the folder next to libcolibri, and, if `description_dir` is not empty,
  /// that folder for the models `description_models` and the elements
  /// `description_elements` only.
  static std::vector<PluginFolder> DefaultSearchPath(
      const std::string& description_dir = "",
      const std::vector<std::string>& description_models = {},
      const std::vector<std::string>& description_elements = {});
  /// `<folder of the libcolibri in use>/colibri/plugins` ("" if dladdr fails).
  static std::string NextToLibraryDir();

  /// Scans the folders for plugins, reading their manifests only (no plugin
  /// code runs). Libraries that cannot be used (no manifest, an unreadable
  /// one, another ABI stamp) are recorded as problems, not errors: they become
  /// errors only when a model or kind they might provide is asked for.
  /// Duplicates are recorded as warnings or conflicts (file comment).
  explicit PluginRegistry(std::vector<PluginFolder> search_path);
  ~PluginRegistry();
  PluginRegistry(const PluginRegistry&) = delete;
  PluginRegistry& operator=(const PluginRegistry&) = delete;

  /// Loads one library by path now (as if found in a COLIBRI_PLUGIN_PATH
  /// folder, after those scanned): opens it and checks its live manifest; if
  /// its manifest file is beside it, that must agree (else a stale-manifest
  /// error); without one, the live manifest is used. Throws ConfigError naming
  /// it and the reason.
  void LoadLibrary(const std::string& path, PluginOrigin origin = PluginOrigin::kPluginPath);

  const std::vector<PluginFolder>& search_path() const { return search_path_; }
  /// Every model found, each name once, in search order; with the library
  /// used, its duplicates and any conflict.
  std::vector<PluginModelInfo> Models() const;
  /// Every component kind found, each (element, model) once, in search order.
  std::vector<PluginKindInfo> Kinds() const;
  /// The libraries opened so far (dlopen), in the order they were opened.
  std::vector<std::string> loaded() const;
  /// "path: reason" for every library that could not be used.
  const std::vector<std::string>& problems() const { return problems_; }
  /// Duplicates resolved by the order the user set (COLIBRI_PLUGIN_PATH), each
  /// naming the library used and the one not used. The CLI prints them on stderr.
  const std::vector<std::string>& warnings() const { return warnings_; }
  /// Duplicates that are errors (the messages Find and Create throw).
  const std::vector<std::string>& conflicts() const { return conflicts_; }
  /// Libraries in a description's folder that provide nothing the description
  /// names: "path (provides a, b; ...)". Not used.
  const std::vector<std::string>& ignored() const { return ignored_; }

  /// The model's information; loads its library (and checks it). Throws
  /// ConfigError naming both files if two libraries conflict on it, listing
  /// where it looked, what it found, and the libraries it could not use, if no
  /// plugin provides it, or naming the library and the reason if it cannot be
  /// loaded (a corrupt file, a stale manifest).
  PluginModelInfo Find(const std::string& model) const;
  /// Creates a model's block. An empty `config.input` becomes
  /// "<config.name>.<declared input name>". Errors (unknown or missing
  /// parameters, ...) come back as ConfigError with the plugin's message.
  BlockPtr Create(const std::string& model, const PropulsionConfig& config) const;

  /// The component kind a plugin provides for a description element and the
  /// value of its `model` attribute ("" if none): a propulsion model as the
  /// kind of `<colibri:propulsion model="...">` (MakePropulsionKind, with this
  /// model's declaration and a create function that keeps its library
  /// loaded), or a kind a plugin registers for an element of its own (with ""
  /// the kind without a model, or the element's default model). Loads the
  /// library; the kind, and every component and block made from it, keep it
  /// loaded. Cached: asking twice gives the same kind. nullptr if no plugin
  /// provides that element; for an element plugins provide but not that
  /// model, a ConfigError listing where it looked and what it found (as Find);
  /// for a conflict or a library that cannot be loaded, as Find.
  std::shared_ptr<const ComponentKind> FindKind(const std::string& element,
                                                const std::string& model) const;
  /// The description elements the plugins found provide, in search order:
  /// "colibri:propulsion" if any propulsion model was found, then the
  /// elements of the kinds (each once).
  std::vector<std::string> Elements() const;

 private:
  struct Library;
  struct Entry;
  struct KindEntry;
  struct Cache;
  std::shared_ptr<Library> Scan(const std::string& path, PluginOrigin origin);
  void Register(const std::shared_ptr<Library>& lib, const PluginFolder* only);
  const Entry* FindEntry(const std::string& model) const;
  [[noreturn]] void ThrowNotFound(const std::string& what, const std::string& found) const;
  std::string LookedIn() const;

  std::vector<PluginFolder> search_path_;
  std::vector<std::shared_ptr<Library>> libraries_;
  std::vector<Entry> entries_;
  std::vector<KindEntry> kinds_;
  std::vector<std::string> seen_;  ///< canonical paths of every file considered
  std::vector<std::string> problems_, warnings_, conflicts_, ignored_;
  std::unique_ptr<Cache> cache_;  ///< kinds made so far; what was loaded
};

/// The search path for the description file `path`: DefaultSearchPath with its
/// folder for the values of its `model` attributes and the `colibri:` elements
/// under `<robot>` that are not built in (ComponentRegistry::BuiltIn()).
/// Throws ConfigError if the file cannot be read as XML.
std::vector<PluginFolder> DescriptionPluginSearchPath(const std::string& path);

/// What `colibri plugins` prints, from the manifests (no plugin code runs):
/// colibri's version, the search path with the origin of each folder, each
/// model once with its library, the input it reads (dimension, range) and its
/// parameters, each kind once with its library, attributes, parameters and
/// child elements, then the duplicates (warnings and conflicts), the ignored
/// libraries and those that could not be used.
std::string DescribePlugins(const PluginRegistry& registry);

}  // namespace colibri
