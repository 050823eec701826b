# A propulsion plugin built out of the colibri tree, against an installed colibri:
#   cmake -S examples/custom_motor_plugin -B build-motor -DCMAKE_PREFIX_PATH=<install prefix>
#   cmake --build build-motor
# writes build-motor/libcolibri_esc_brushless_motor.so and its manifest
# libcolibri_esc_brushless_motor.manifest.json beside it. Point COLIBRI_PLUGIN_PATH
# at that folder (or install the plugin, below) and `colibri plugins` lists the model.
cmake_minimum_required(VERSION 3.25)
project(esc_brushless_motor_plugin VERSION 1.0.0 LANGUAGES CXX)

# colibriConfig.cmake brings the target colibri::colibri, colibri_add_plugin() and
# the manifest writer it runs after the link (colibri::plugin_manifest).
find_package(colibri 0.1 REQUIRED)

# The library lands in the top of the build folder, one folder to put on the path.
set(COLIBRI_PLUGIN_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
colibri_add_plugin(esc_brushless_motor SOURCES esc_brushless_motor.cpp)

# `cmake --install build-motor --prefix <colibri prefix>` puts it and its manifest
# in the folder the colibri installed there searches.
colibri_install_plugin(esc_brushless_motor)
