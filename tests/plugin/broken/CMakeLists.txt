# Deliberately broken propulsion plugins for tests/plugin/plugin_loader_test.cpp.
# They are written to their own folder, never to the build's plugin folder, so
# that the default search path (and every other test) never sees them.
include(colibriPluginHelpers)
set(COLIBRI_PLUGIN_OUTPUT_DIRECTORY "${COLIBRI_BROKEN_PLUGIN_DIR}")
# Those colibri-plugin-manifest refuses (no entry symbol, another stamp, an empty
# input range) get no manifest: the tests load them by path (LoadLibrary) or
# give them manifests of their own. throwing.cpp is a valid plugin.
colibri_add_plugin(broken_no_entry SOURCES no_entry.cpp NO_MANIFEST)
colibri_add_plugin(broken_abi_version SOURCES abi_version.cpp NO_MANIFEST)
colibri_add_plugin(broken_jet_size SOURCES jet_size.cpp NO_MANIFEST)
colibri_add_plugin(broken_throwing SOURCES throwing.cpp)
colibri_add_plugin(broken_input SOURCES input_range.cpp NO_MANIFEST)
foreach(t broken_no_entry broken_abi_version broken_jet_size broken_throwing broken_input)
  target_link_libraries(${t} PRIVATE colibri_warnings)
endforeach()
add_custom_target(colibri_broken_plugins DEPENDS
  broken_no_entry broken_abi_version broken_jet_size broken_throwing broken_input)
