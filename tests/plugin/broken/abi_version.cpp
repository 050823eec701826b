// A manifest whose stamp claims ABI version 99 (the host's is
// COLIBRI_PLUGIN_ABI_VERSION = 4): "ABI version (plugin 99, host 4)".

#include "stamp_manifest.hpp"

extern "C" __attribute__((visibility("default"))) const ColibriPluginManifest*
colibri_plugin_manifest_v1(void) {
  return broken::MakeManifest([](ColibriPluginStamp& s) { s.abi_version = 99; });
}
