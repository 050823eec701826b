// A shared library named like a plugin that exports no manifest entry point:
// the loader must refuse it with "exports no symbol 'colibri_plugin_manifest_v1'".

extern "C" __attribute__((visibility("default"))) int colibri_not_a_manifest(void) { return 42; }
