#pragma once
/// @file
/// The binary interface between colibri and a plugin (SPEC §8, docs/plugins.md).
///
/// A plugin is a shared library named `libcolibri_<something>.so` that exports
/// one C-linkage symbol, `colibri_plugin_manifest_v1`, returning its *live
/// manifest*: its ABI version, a stamp of everything that could silently
/// corrupt memory across the boundary — the sizes and alignments of the C++
/// types passed (`Block`, `ceres::Jet`, which changes alignment with flags such
/// as -march, `PropulsionConfig`, `EvalContext`, `PropulsionModel`, the
/// registry's `Component`, `ComponentKind`, `ElementSpec`, `ElementReader`,
/// `BlockFacts`, `StateSpec`, `std::string` and the libstdc++ string ABI), the
/// Eigen and Ceres versions and the compiler — then two tables:
///
///   - propulsion models, each with its parameters, the input it reads
///     (dimension and range) and a create/destroy pair (plain C types);
///   - component kinds (`colibri::ComponentKind`, registry/component.hpp): a
///     description element (and `model` value) with a function returning the
///     plugin's static kind object, which parses the element into a Component
///     that builds the block(s). These are C++ objects: the stamp makes host
///     and plugin agree on their layout.
///
/// The host reads the same information without running the plugin's code from
/// the *declarative manifest* beside the library, `libcolibri_<name>.manifest.json`
/// (plugin_manifest.hpp), which the build writes from the live one; it loads
/// a library only when a model or kind of it is asked for, and only if both
/// stamps equal its own and the two manifests agree.
///
/// Plugin authors do not write this by hand: see register_plugin.hpp.

#include <ceres/version.h>

#include <Eigen/Core>
#include <cstdint>

#include <string>

#include "colibri/core/block.hpp"
#include "colibri/components/propulsion_model.hpp"
#include "colibri/registry/component.hpp"

/// Bumped whenever the manifest or the types crossing the boundary change.
/// 2: PropulsionModel takes a DriveInertia (J r² and s J r) and declares
///    `<name>.drive_momentum`, which the rotor reads (geared drives).
/// 3: every model of the manifest declares its input (ColibriPluginModel::input,
///    a PropulsionInputSpec: name, dimension, range); the stamp carries
///    sizeof(PropulsionModel).
/// 4: the manifest carries component kinds (ColibriPluginKind) after the
///    models, and the stamp the layouts they bring across: Component,
///    ComponentKind, ElementSpec, ElementReader, BlockFacts, StateSpec,
///    std::string and _GLIBCXX_USE_CXX11_ABI.
#define COLIBRI_PLUGIN_ABI_VERSION 4
#define COLIBRI_PLUGIN_ENTRY_NAME "colibri_plugin_manifest_v1"

extern "C" {

/// One model a plugin provides.
struct ColibriPluginModel {
  const char* name;         ///< registered name, used in descriptions
  const char* description;  ///< one line
  const colibri::PropulsionParamSpec* params;
  int num_params;
  /// Creates the model; on failure returns null with a message in `error`.
  colibri::Block* (*create)(const colibri::PropulsionConfig* config, char* error, int error_size);
  /// Destroys an object `create` returned (inside the plugin that made it).
  void (*destroy)(colibri::Block* block);
  /// The input the model reads: default signal name, dimension, physical range.
  colibri::PropulsionInputSpec input;
};

/// One component kind a plugin provides: the description element it reads
/// (and the `model` value that selects it, "" for an element without models).
struct ColibriPluginKind {
  const char* element;      ///< e.g. "colibri:battery"
  const char* model;        ///< e.g. "" or "my_rotor"
  const char* description;  ///< one line
  /// The kind: a static object of the plugin (never destroyed by the host).
  /// Its spec() must read `element` and `model`.
  const colibri::ComponentKind* (*kind)(void);
};

/// The ABI stamp: compared field by field with the host's own.
struct ColibriPluginStamp {
  uint32_t abi_version;
  uint32_t block_size, block_align;
  uint32_t jet_size, jet_align;
  uint32_t config_size, context_size, model_size;
  uint32_t propulsion_model_size;
  int32_t eigen_world, eigen_major, eigen_minor;
  int32_t ceres_major, ceres_minor;
  char compiler[64];
  // ---- 4: the component registry's types ----
  uint32_t kind_entry_size;  ///< sizeof(ColibriPluginKind)
  uint32_t component_size, component_align;
  uint32_t component_kind_size, component_kind_align;
  uint32_t element_spec_size, element_spec_align;
  uint32_t element_reader_size, element_reader_align;
  uint32_t block_facts_size, block_facts_align;
  uint32_t state_spec_size, state_spec_align;
  uint32_t string_size, string_align;  ///< std::string
  int32_t cxx11_abi;  ///< _GLIBCXX_USE_CXX11_ABI (libstdc++'s dual string ABI), -1 if not libstdc++
};

struct ColibriPluginManifest {
  ColibriPluginStamp stamp;
  const char* library;  ///< the plugin's own name
  const char* version;  ///< the plugin's own version
  int num_models;
  const ColibriPluginModel* models;
  int num_kinds;
  const ColibriPluginKind* kinds;
};

typedef const ColibriPluginManifest* (*ColibriPluginEntry)(void);

}  // extern "C"

namespace colibri::internal {

/// The stamp of the code being compiled (host or plugin).
inline ColibriPluginStamp MakeStamp() {
  ColibriPluginStamp s{};
  s.abi_version = COLIBRI_PLUGIN_ABI_VERSION;
  s.block_size = sizeof(Block);
  s.block_align = alignof(Block);
  s.jet_size = sizeof(Jet);
  s.jet_align = alignof(Jet);
  s.config_size = sizeof(PropulsionConfig);
  s.context_size = sizeof(EvalContext);
  s.model_size = sizeof(ColibriPluginModel);
  s.propulsion_model_size = sizeof(colibri::PropulsionModel);
  s.eigen_world = EIGEN_WORLD_VERSION;
  s.eigen_major = EIGEN_MAJOR_VERSION;
  s.eigen_minor = EIGEN_MINOR_VERSION;
  s.ceres_major = CERES_VERSION_MAJOR;
  s.ceres_minor = CERES_VERSION_MINOR;
#if defined(__clang__)
  const char* c = "clang " __clang_version__;
#elif defined(__GNUC__)
  const char* c = "gcc " __VERSION__;
#else
  const char* c = "unknown compiler";
#endif
  for (int i = 0; i < 63 && c[i]; ++i) s.compiler[i] = c[i];
  s.kind_entry_size = sizeof(ColibriPluginKind);
  s.component_size = sizeof(Component);
  s.component_align = alignof(Component);
  s.component_kind_size = sizeof(ComponentKind);
  s.component_kind_align = alignof(ComponentKind);
  s.element_spec_size = sizeof(ElementSpec);
  s.element_spec_align = alignof(ElementSpec);
  s.element_reader_size = sizeof(ElementReader);
  s.element_reader_align = alignof(ElementReader);
  s.block_facts_size = sizeof(BlockFacts);
  s.block_facts_align = alignof(BlockFacts);
  s.state_spec_size = sizeof(StateSpec);
  s.state_spec_align = alignof(StateSpec);
  s.string_size = sizeof(std::string);
  s.string_align = alignof(std::string);
#if defined(_GLIBCXX_USE_CXX11_ABI)
  s.cxx11_abi = _GLIBCXX_USE_CXX11_ABI;
#else
  s.cxx11_abi = -1;
#endif
  return s;
}

}  // namespace colibri::internal
