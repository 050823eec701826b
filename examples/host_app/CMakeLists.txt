# Builds in the colibri tree, or on its own against an installed colibri:
#   cmake -S examples/host_app -B build-host -DCMAKE_PREFIX_PATH=<install prefix>
cmake_minimum_required(VERSION 3.25)
project(colibri_host_app LANGUAGES CXX)
if(NOT TARGET colibri::colibri)
  find_package(colibri REQUIRED)
endif()
# The command line (--out DIR, --help) is CLI11's (Debian libcli11-dev).
# colibri does not export it (its own CLI links it privately), so the program
# finds it itself, in the tree as out of it.
find_package(CLI11 2.1 REQUIRED)
add_executable(host_app main.cpp)
target_link_libraries(host_app PRIVATE colibri::colibri CLI11::CLI11)
target_compile_features(host_app PRIVATE cxx_std_17)
