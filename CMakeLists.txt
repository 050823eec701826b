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
# plugins in <libdir>/colibri/plugins) under <build>/<libdir> (lib for the
# default prefix), executables under <build>/bin, the data the models find by
# name under <build>/<datadir>/colibri (share/colibri). The plugin loader and
# the airfoil look-up search next to the libcolibri they run from
# (<folder of libcolibri.so>/colibri/plugins and <that folder>/<libdir-to-datadir
# path>/colibri, found at run time), so the build tree and an installed tree
# each find their own files and nothing else: no path of this build or of the
# install prefix is compiled in (docs/plugins.md, "Search path").
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
# Where the shipped plugins are written in the build tree.
set(COLIBRI_BUILD_PLUGIN_DIR "${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/colibri/plugins")
# The data folder, relative to the library folder (the same in both trees).
file(RELATIVE_PATH COLIBRI_DATA_FROM_LIBDIR "${CMAKE_INSTALL_FULL_LIBDIR}" "${CMAKE_INSTALL_FULL_DATADIR}")
set(COLIBRI_BUILD_DATA_DIR "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_DATADIR}/colibri")
file(COPY "${PROJECT_SOURCE_DIR}/data/airfoils" DESTINATION "${COLIBRI_BUILD_DATA_DIR}")
file(GLOB colibri_data_files CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/data/airfoils/*")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${colibri_data_files})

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
