cmake_minimum_required(VERSION 3.25)
project(colibri VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Flight dynamics of rotorcraft-based multirotor UAS")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BUILD_SHARED_LIBS "Build colibri as a shared library" ON)
option(COLIBRI_BUILD_TESTS "Build the unit and verification tests" ON)
option(COLIBRI_BUILD_EXAMPLES "Build the example programs" ON)
option(COLIBRI_BUILD_BENCHMARKS "Build the benchmark programs" ON)
option(COLIBRI_BUILD_PLUGINS "Build the propulsion plugins shipped with colibri" ON)
option(COLIBRI_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (CI)" OFF)
option(COLIBRI_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(ColibriCompilerOptions)

# Every dependency is a Debian 12 package found through its own CMake config.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres 2.1 REQUIRED)
find_package(SUNDIALS 6.4 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)  # result files (JSON)
find_package(CLI11 2.1 REQUIRED)           # the command line
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio>=1.5.20)  # MAT-files (v5, v7.3)

# The version header every result file and `colibri --version` read.
configure_file(${PROJECT_SOURCE_DIR}/include/colibri/version.hpp.in
               ${PROJECT_BINARY_DIR}/include/colibri/version.hpp @ONLY)

include(GNUInstallDirs)
# The build tree is laid out like an install: libraries (libcolibri, the shipped
# plugins in lib/colibri/plugins) under <build>/lib, executables under
# <build>/bin. The plugin loader looks for its plugins next to the libcolibri it
# runs from (<folder of libcolibri.so>/colibri/plugins, found at run time), so
# the build tree and an installed tree each find their own plugins and nothing
# else: no path of this build or of the install prefix is compiled in
# (docs/plugins.md, "Search path").
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/lib")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
# Where the shipped plugins are written in the build tree.
set(COLIBRI_BUILD_PLUGIN_DIR "${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/colibri/plugins")

add_subdirectory(src)
if(COLIBRI_BUILD_PLUGINS)
  add_subdirectory(plugins)
endif()

if(COLIBRI_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(COLIBRI_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(COLIBRI_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
