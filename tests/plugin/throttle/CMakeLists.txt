# The throttle/current-input test plugin (throttle_motor.cpp) for
# tests/plugin/throttle_input_test.cpp, in a folder of its own
# (COLIBRI_INPUT_PLUGIN_DIR): never in the build's plugin folder, so that the
# default search path never sees it; the tests copy it where they need it.
include(colibriPluginHelpers)
set(COLIBRI_PLUGIN_OUTPUT_DIRECTORY "${COLIBRI_INPUT_PLUGIN_DIR}")
colibri_add_plugin(test_input_motors SOURCES throttle_motor.cpp)
target_link_libraries(test_input_motors PRIVATE colibri_warnings)
