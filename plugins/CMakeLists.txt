# Propulsion plugins shipped with colibri. They are written to the build's
# plugin folder (found by the loader without installation) and installed to
# <prefix>/lib/colibri/plugins.
include(colibriPluginHelpers)
set(COLIBRI_PLUGIN_OUTPUT_DIRECTORY "${COLIBRI_PLUGIN_BUILD_DIR}")
add_subdirectory(malpica_dc_motor)
add_subdirectory(dc_motor_inductance)
