#pragma once
/// @file
/// The binary interface between colibri and a propulsion plugin (SPEC §8).
///
/// A plugin is a shared library named `libcolibri_<something>.so` that exports
/// one C-linkage symbol, `colibri_plugin_manifest_v1`, returning a manifest:
/// its ABI version, a stamp of everything that could silently corrupt memory
/// across the boundary — the sizes and alignments of the C++ types passed
/// (`Block`, `ceres::Jet`, which changes alignment with flags such as -march,
/// `PropulsionConfig`, `EvalContext`, `PropulsionModel`), the Eigen and Ceres
/// versions and the compiler — and a table of models, each with its
/// parameters, the input it reads (dimension and range) and a factory.
/// The host loads a library only if the stamp equals its own.
///
/// Plugin authors do not write this by hand: see register_plugin.hpp.

#include <ceres/version.h>

#include <Eigen/Core>
#include <cstdint>

#include "colibri/core/block.hpp"
#include "colibri/components/propulsion_model.hpp"

/// Bumped whenever the manifest or the types crossing the boundary change.
/// 2: PropulsionModel takes a DriveInertia (J r² and s J r) and declares
///    `<name>.drive_momentum`, which the rotor reads (geared drives).
/// 3: every model of the manifest declares its input (ColibriPluginModel::input,
///    a PropulsionInputSpec: name, dimension, range); the stamp carries
///    sizeof(PropulsionModel).
#define COLIBRI_PLUGIN_ABI_VERSION 3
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
};

struct ColibriPluginManifest {
  ColibriPluginStamp stamp;
  const char* library;  ///< the plugin's own name
  const char* version;  ///< the plugin's own version
  int num_models;
  const ColibriPluginModel* models;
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
  return s;
}

}  // namespace colibri::internal
