#pragma once
/// @file
/// The declarative manifest of a plugin (SPEC §8, docs/plugins.md "The manifest").
///
/// Every plugin library `libcolibri_<name>.so` ships with a JSON file beside it,
/// `libcolibri_<name>.manifest.json`, that says what the library provides
/// without running its code:
///
///     {
///       "schema": "colibri.plugin_manifest", "schema_version": 1,
///       "library": "<the plugin's name>", "version": "<its version>",
///       "file": "libcolibri_<name>.so",
///       "stamp": { "abi_version": 4, "sizeof_block": ..., ..., "compiler": "gcc ..." },
///       "models": [ { "name", "description",
///                     "params": [ { "name", "dimension", "si_unit", "required",
///                                   "default", "description" } ],
///                     "input": { "name", "dimension", "si_unit", "min", "max",
///                                "description" } } ],
///       "kinds":  [ { "element", "model", "description",
///                     "spec": <the kind's ElementSpec: element, model,
///                              default_model, doc, unique, required,
///                              component_file, attributes, params, children> } ]
///     }
///
/// Dimensions are written by name ("back_emf", "charge", ManifestDimensionName),
/// with the SI unit beside them for the reader; an open end of an input range
/// is the string "-infinity" or "infinity" (JSON has no infinity).
///
/// The build writes it (colibri_add_plugin runs `colibri-plugin-manifest` on the
/// fresh library, which dlopens it and dumps its live manifest, plugin_abi.hpp).
/// The host reads manifests only when it scans folders (PluginRegistry), so that
/// listing plugins runs no plugin code and a library is loaded only when a model
/// or kind of it is used; it then compares the live manifest with the file and
/// refuses a stale one.

#include <string>
#include <vector>

#include "colibri/core/units.hpp"
#include "colibri/plugin/plugin_abi.hpp"
#include "colibri/registry/component.hpp"

namespace colibri {

inline constexpr const char* kPluginManifestSchema = "colibri.plugin_manifest";
inline constexpr int kPluginManifestSchemaVersion = 1;

/// What a plugin library provides, as plain host-owned data (no pointer into
/// the plugin): read from its manifest file or from its live manifest.
struct PluginManifest {
  struct Param {
    std::string name;
    Dimension dimension = Dimension::kNone;
    bool required = false;
    double default_value = 0.0;  ///< SI
    std::string description;
  };
  struct Input {
    std::string name;  ///< the default signal is "<block>.<name>"
    Dimension dimension = Dimension::kVoltage;
    double min = 0.0, max = 0.0;  ///< SI; ±infinity for an open end
    std::string description;
  };
  struct Model {
    std::string name, description;
    std::vector<Param> params;
    Input input;
  };
  struct Kind {
    std::string element;  ///< e.g. "colibri:battery"
    std::string model;    ///< "" for an element without models
    std::string description;
    ElementSpec spec;  ///< what the element accepts
  };

  std::string library, version;  ///< the plugin's own name and version
  std::string file;              ///< the library's file name, "libcolibri_<name>.so"
  ColibriPluginStamp stamp{};
  std::vector<Model> models;
  std::vector<Kind> kinds;
};

/// The manifest file of a library: `<folder>/libcolibri_<name>.manifest.json`
/// for `<folder>/libcolibri_<name>.so`.
std::string PluginManifestPath(const std::string& library);

/// The manifest as JSON text (the layout in the file comment), two-space indented.
std::string PluginManifestToJson(const PluginManifest& manifest);

/// Parses a manifest; `path` names it in messages. ConfigError "<path>: what
/// is wrong" for text that is not JSON, another schema or schema version, a
/// missing or mistyped field, an unknown dimension name. The stamp is read
/// field by field only when its abi_version is this host's (an older layout
/// may have other fields): check `stamp.abi_version` first.
PluginManifest PluginManifestFromJson(const std::string& text, const std::string& path);

/// Reads and parses a manifest file (ConfigError if it cannot be read).
PluginManifest ReadPluginManifest(const std::string& path);

/// The live manifest of a library (plugin_abi.hpp) as data; `path` names the
/// library in messages. Checks what the host relies on and throws ConfigError
/// "<path>: what": the stamp must equal the host's ("ABI mismatch, rebuild
/// the plugin against this colibri: <each differing field>"), every model must
/// have a name, create and destroy functions and a usable input declaration,
/// every kind a `colibri:` element and a kind whose spec reads that element and
/// model, and no name may be registered twice. Runs the plugin's kind
/// functions (to read their specs).
PluginManifest DescribeLiveManifest(const ColibriPluginManifest& live, const std::string& path);

/// Loads the library at `path` (RTLD_NOW | RTLD_LOCAL), reads and checks its
/// live manifest (DescribeLiveManifest), closes it and returns the manifest
/// with `file` set: what `colibri-plugin-manifest` writes. ConfigError naming
/// the library if it cannot be loaded, exports no entry symbol or fails a check.
PluginManifest LoadLivePluginManifest(const std::string& path);

/// The fields in which a stamp differs from another, as " <label> (plugin P,
/// host H)" each ("" if none); only the ABI version when that differs.
std::string CompareStamps(const ColibriPluginStamp& plugin, const ColibriPluginStamp& host);

/// Checks a manifest read from a file as DescribeLiveManifest checks a live
/// one (names, inputs, kinds, duplicates; not the stamp). ConfigError "<path>: what".
void CheckPluginManifest(const PluginManifest& manifest, const std::string& path);

/// The JSON-pointer paths at which two manifests differ ("/models/0/params/1/default"),
/// at most `max_count` of them; empty if they are the same.
std::vector<std::string> PluginManifestDifferences(const PluginManifest& a,
                                                   const PluginManifest& b,
                                                   size_t max_count = 8);

/// The name a manifest writes for a dimension: "none", "length", ..., "back_emf",
/// "charge" (the enumerator without its k, in snake case).
std::string ManifestDimensionName(Dimension d);
/// The dimension of a manifest name; false if it is none.
bool ManifestDimensionFromName(const std::string& name, Dimension* d);

}  // namespace colibri
