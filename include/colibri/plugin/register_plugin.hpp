#pragma once
/// @file
/// Registration macro for plugins. Include it in exactly one source file of
/// the plugin, after the model classes and kinds:
///
///     COLIBRI_PLUGIN("my_motors", "1.0.0",
///         COLIBRI_PLUGIN_MODEL(MyMotor, "my_motor", "what it models"),
///         COLIBRI_PLUGIN_MODEL(OtherMotor, "other_motor", "..."),
///         COLIBRI_PLUGIN_KIND(BatteryKind, "colibri:battery", "", "a battery pack"))
///
/// Entries of the two sorts may come in any order.
///
/// **Propulsion models** (COLIBRI_PLUGIN_MODEL): 
/// A model class derives from colibri::PropulsionModel, is constructible from
/// `const colibri::PropulsionConfig&`, and has a static member
/// `static const std::vector<colibri::PropulsionParamSpec>& Parameters();`.
/// It may declare the input it reads with a static member
/// `static colibri::PropulsionInputSpec Input();` (e.g. `return
/// colibri::ThrottleInput();` for a dimensionless throttle in [0, 1]); a class
/// without one reads a voltage of any value (`colibri::VoltageInput()`), so
/// that models written before the declaration existed compile unchanged.
/// Exceptions thrown by a model's constructor are caught inside the plugin and
/// reported by the host.
///
/// **Component kinds** (COLIBRI_PLUGIN_KIND(factory, element, model, doc)):
/// `factory` is a function `const colibri::ComponentKind* factory()` returning
/// a static object of the plugin (a function-local static: it is made on first
/// call and lives as long as the library), whose `spec()` reads `element` and
/// `model` ("" for an element without models). Its Parse returns a Component
/// whose Build adds the block(s) (registry/component.hpp); the host keeps the
/// library loaded while any Component or Block made from it lives. C++ objects
/// and exceptions (ConfigError from the ElementReader) cross the boundary here:
/// the ABI stamp guarantees that both sides lay them out alike.
///
/// The macro defines the library's only exported symbol. The build writes the
/// declarative manifest beside the library from it (colibri_add_plugin).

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

/// One entry of COLIBRI_PLUGIN: a model or a kind.
struct PluginItem {
  bool is_kind = false;
  ColibriPluginModel model{};
  ColibriPluginKind kind{};
};

template <class Model>
PluginItem MakeModel(const char* name, const char* description) {
  const auto& p = Model::Parameters();
  PluginItem item;
  item.model = {name,
                description,
                p.data(),
                static_cast<int>(p.size()),
                &CreateModel<Model>,
                &DestroyModel<Model>,
                ModelInput<Model>()};
  return item;
}

inline PluginItem MakeKind(const ComponentKind* (*factory)(void), const char* element,
                           const char* model, const char* description) {
  PluginItem item;
  item.is_kind = true;
  item.kind = {element, model, description, factory};
  return item;
}

/// The items split into the manifest's two tables.
template <size_t N>
struct PluginTables {
  ColibriPluginModel models[N];
  ColibriPluginKind kinds[N];
  int num_models = 0, num_kinds = 0;
  explicit PluginTables(const PluginItem (&items)[N]) : models{}, kinds{} {
    for (const PluginItem& it : items) {
      if (it.is_kind) kinds[num_kinds++] = it.kind;
      else models[num_models++] = it.model;
    }
  }
};

}  // namespace colibri::internal

#define COLIBRI_PLUGIN_MODEL(Class, name, description) \
  ::colibri::internal::MakeModel<Class>(name, description)

#define COLIBRI_PLUGIN_KIND(factory, element, model, description) \
  ::colibri::internal::MakeKind(&factory, element, model, description)

#define COLIBRI_PLUGIN(library, version, ...)                                               \
  extern "C" __attribute__((visibility("default"))) const ColibriPluginManifest*           \
  colibri_plugin_manifest_v1(void) {                                                        \
    static const ::colibri::internal::PluginItem items[] = {__VA_ARGS__};                   \
    static const ::colibri::internal::PluginTables<sizeof(items) / sizeof(items[0])> t(items); \
    static const ColibriPluginManifest manifest = {                                         \
        ::colibri::internal::MakeStamp(), library, version, t.num_models, t.models,         \
        t.num_kinds, t.kinds};                                                              \
    return &manifest;                                                                       \
  }
