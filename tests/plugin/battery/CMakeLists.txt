# The battery example (examples/battery_plugin: <colibri:battery> and
# esc_dc_motor) built as a plugin inside the colibri build, for
# tests/plugin/battery_test.cpp and tests/plugin/manifest_test.cpp: the same
# sources as the out-of-tree project, written with their manifest to a folder
# of their own (COLIBRI_BATTERY_PLUGIN_DIR), never the build's plugin folder.
include(colibriPluginHelpers)
set(COLIBRI_PLUGIN_OUTPUT_DIRECTORY "${COLIBRI_BATTERY_PLUGIN_DIR}")
set(example "${PROJECT_SOURCE_DIR}/examples/battery_plugin")
colibri_add_plugin(battery SOURCES
  "${example}/battery_pack.cpp" "${example}/esc_dc_motor.cpp" "${example}/plugin.cpp")
target_link_libraries(battery PRIVATE colibri_warnings)
