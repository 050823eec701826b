#pragma once
/// @file
/// Registration macro for propulsion plugins. Include it in exactly one source
/// file of the plugin, after the model classes:
///
///     COLIBRI_PLUGIN("my_motors", "1.0.0",
///         COLIBRI_PLUGIN_MODEL(MyMotor, "my_motor", "what it models"),
///         COLIBRI_PLUGIN_MODEL(OtherMotor, "other_motor", "..."))
///
/// A model class derives from colibri::PropulsionModel, is constructible from
/// `const colibri::PropulsionConfig&`, and has a static member
/// `static const std::vector<colibri::PropulsionParamSpec>& Parameters();`.
/// It may declare the input it reads with a static member
/// `static colibri::PropulsionInputSpec Input();` (e.g. `return
/// colibri::ThrottleInput();` for a dimensionless throttle in [0, 1]); a class
/// without one reads a voltage of any value (`colibri::VoltageInput()`), so
/// that models written before the declaration existed compile unchanged.
/// The macro defines the library's only exported symbol. Exceptions thrown by a
/// model's constructor are caught inside the plugin and reported by the host.

#include <cstring>
#include <exception>
#include <type_traits>

#include "colibri/plugin/plugin_abi.hpp"

namespace colibri::internal {

template <class Model>
Block* CreateModel(const PropulsionConfig* config, char* error, int error_size) {
  static_assert(std::is_base_of<PropulsionModel, Model>::value,
                "a colibri plugin model must derive from colibri::PropulsionModel");
  try {
    return new Model(*config);
  } catch (const std::exception& e) {
    std::strncpy(error, e.what(), static_cast<size_t>(error_size) - 1);
    error[error_size - 1] = '\0';
  } catch (...) {
    std::strncpy(error, "unknown exception", static_cast<size_t>(error_size) - 1);
    error[error_size - 1] = '\0';
  }
  return nullptr;
}

template <class Model>
void DestroyModel(Block* block) {
  delete static_cast<Model*>(block);
}

// Whether Model declares `static PropulsionInputSpec Input()`.
template <class Model, class = void>
struct DeclaresInput : std::false_type {};
template <class Model>
struct DeclaresInput<Model, std::void_t<decltype(Model::Input())>> : std::true_type {};

template <class Model>
PropulsionInputSpec ModelInput() {
  if constexpr (DeclaresInput<Model>::value) {
    static_assert(std::is_same<std::decay_t<decltype(Model::Input())>, PropulsionInputSpec>::value,
                  "a colibri plugin model's Input() must return colibri::PropulsionInputSpec");
    return Model::Input();
  } else {
    return VoltageInput();
  }
}

template <class Model>
ColibriPluginModel MakeModel(const char* name, const char* description) {
  const auto& p = Model::Parameters();
  return {name,
          description,
          p.data(),
          static_cast<int>(p.size()),
          &CreateModel<Model>,
          &DestroyModel<Model>,
          ModelInput<Model>()};
}

}  // namespace colibri::internal

#define COLIBRI_PLUGIN_MODEL(Class, name, description) \
  ::colibri::internal::MakeModel<Class>(name, description)

#define COLIBRI_PLUGIN(library, version, ...)                                               \
  extern "C" __attribute__((visibility("default"))) const ColibriPluginManifest*           \
  colibri_plugin_manifest_v1(void) {                                                        \
    static const ColibriPluginModel models[] = {__VA_ARGS__};                               \
    static const ColibriPluginManifest manifest = {                                         \
        ::colibri::internal::MakeStamp(), library, version,                                 \
        static_cast<int>(sizeof(models) / sizeof(models[0])), models};                      \
    return &manifest;                                                                       \
  }
