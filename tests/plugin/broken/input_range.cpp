// A manifest (right ABI stamp) whose only model declares an empty input range,
// min 1 > max 0: the loader must refuse the library with a message naming the
// model and the range, "declares the input range [1, 0]".

#include <colibri/plugin/plugin_abi.hpp>

namespace {

colibri::Block* NeverCreate(const colibri::PropulsionConfig*, char* error, int error_size) {
  if (error_size > 0) error[0] = '\0';
  return nullptr;
}
void NeverDestroy(colibri::Block*) {}

}  // namespace

extern "C" __attribute__((visibility("default"))) const ColibriPluginManifest*
colibri_plugin_manifest_v1(void) {
  static const ColibriPluginModel models[] = {
      {"backwards_throttle_motor",
       "its input range is empty",
       nullptr,
       0,
       &NeverCreate,
       &NeverDestroy,
       {"throttle", colibri::Dimension::kNone, 1.0, 0.0, "min > max"}}};
  static const ColibriPluginManifest manifest = {
      colibri::internal::MakeStamp(), "broken_input", "0", 1, models, 0, nullptr};
  return &manifest;
}
