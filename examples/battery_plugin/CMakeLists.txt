# A plugin of two kinds of block, built out of the colibri tree against an
# installed colibri: a battery (the component kind <colibri:battery>) and the
# motor it feeds (the propulsion model esc_dc_motor), in one library.
#   cmake -S examples/battery_plugin -B build-battery -DCMAKE_PREFIX_PATH=<install prefix>
#   cmake --build build-battery
# writes build-battery/libcolibri_battery.so and, beside it, its manifest
# libcolibri_battery.manifest.json. Point COLIBRI_PLUGIN_PATH at that folder
# (or install the plugin, below) and `colibri plugins` lists both.
cmake_minimum_required(VERSION 3.25)
project(battery_plugin VERSION 1.0.0 LANGUAGES CXX)

# colibriConfig.cmake brings colibri::colibri, colibri_add_plugin() and the
# manifest writer it runs after the link (colibri::plugin_manifest).
find_package(colibri 0.1 REQUIRED)

set(COLIBRI_PLUGIN_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
colibri_add_plugin(battery SOURCES battery_pack.cpp esc_dc_motor.cpp plugin.cpp)

# `cmake --install build-battery --prefix <colibri prefix>` puts the library and
# its manifest in the folder the colibri installed there searches.
colibri_install_plugin(battery)
