// A manifest with the right ABI version but sizeof(Jet) off by 8 bytes, as a
// plugin built with a different -march (Jet alignment) could have:
// "sizeof(Jet) (plugin <host+8>, host <host>)".

#include "stamp_manifest.hpp"

extern "C" __attribute__((visibility("default"))) const ColibriPluginManifest*
colibri_plugin_manifest_v1(void) {
  return broken::MakeManifest([](ColibriPluginStamp& s) { s.jet_size += 8; });
}
