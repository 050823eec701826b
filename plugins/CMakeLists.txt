# Propulsion plugins shipped with colibri. They are written to the build's
# plugin folder, <build>/lib/colibri/plugins, next to the build's libcolibri
# (where the loader of that libcolibri finds them without installation), and
# installed to <prefix>/<libdir>/colibri/plugins, next to the installed one.
include(colibriPluginHelpers)
set(COLIBRI_PLUGIN_OUTPUT_DIRECTORY "${COLIBRI_BUILD_PLUGIN_DIR}")
add_subdirectory(malpica_dc_motor)
add_subdirectory(dc_motor_inductance)
