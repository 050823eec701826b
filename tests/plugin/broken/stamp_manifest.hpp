#pragma once
// A hand-written manifest (not COLIBRI_PLUGIN) whose ABI stamp is altered by
// `Alter`, with one valid-looking model, so that only the stamp is wrong.

#include <colibri/plugin/plugin_abi.hpp>

namespace broken {

inline colibri::Block* NeverCreate(const colibri::PropulsionConfig*, char* error, int error_size) {
  if (error_size > 0) error[0] = '\0';
  return nullptr;
}
inline void NeverDestroy(colibri::Block*) {}

template <class Alter>
const ColibriPluginManifest* MakeManifest(Alter alter) {
  static const ColibriPluginModel models[] = {
      {"broken_stamp_model", "never created: the stamp is wrong", nullptr, 0, &NeverCreate,
       &NeverDestroy, colibri::VoltageInput()}};
  static const ColibriPluginManifest manifest = [&] {
    ColibriPluginManifest m{};
    m.stamp = colibri::internal::MakeStamp();
    alter(m.stamp);
    m.library = "broken_stamp";
    m.version = "0";
    m.num_models = 1;
    m.models = models;
    return m;
  }();
  return &manifest;
}

}  // namespace broken
