# The colibri library: block templates live in headers and are instantiated
# here for double and Jet; solver glue (Ceres, IDA) is compiled.
add_library(colibri
  core/block.cpp
  core/library_location.cpp
  core/aircraft.cpp
  core/names.cpp
  components/rigid_body.cpp
  components/rigid_body_element.cpp
  components/rotor_element.cpp
  components/disk_rotor_element.cpp
  components/blade_element_rotor_element.cpp
  components/mixer_element.cpp
  components/sas_element.cpp
  components/propulsion_element.cpp
  components/disk_rotor.cpp
  components/inflow.cpp
  components/mixer.cpp
  components/blade_element_rotor.cpp
  aero/airfoil.cpp
  solvers/trim.cpp
  solvers/trim_structure.cpp
  solvers/periodic.cpp
  solvers/linearize.cpp
  solvers/input_signal.cpp
  solvers/simulate.cpp
  solvers/eigen_linear_solver.cpp
  io/results.cpp
  io/mat_files.cpp
  core/errors.cpp
  core/units.cpp
  registry/element_reader.cpp
  registry/component_registry.cpp
  description/urdf_reader.cpp
  description/parse_aircraft.cpp
  description/elements_doc.cpp
  components/propulsion_model.cpp
  plugin/plugin_loader.cpp
  plugin/plugin_manifest.cpp
)
add_library(colibri::colibri ALIAS colibri)
set_target_properties(colibri PROPERTIES VERSION ${PROJECT_VERSION}
                                         SOVERSION ${PROJECT_VERSION_MAJOR})
target_compile_features(colibri PUBLIC cxx_std_17)
target_include_directories(colibri PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(colibri
  PUBLIC Eigen3::Eigen Ceres::ceres
  PRIVATE colibri_warnings
          SUNDIALS::ida_shared SUNDIALS::nvecserial_shared
          SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared
          ${urdfdom_LIBRARIES} tinyxml2::tinyxml2 ${CMAKE_DL_LIBS}
          nlohmann_json::nlohmann_json PkgConfig::MATIO)
target_compile_definitions(colibri PRIVATE
  COLIBRI_DATA_FROM_LIBDIR="${COLIBRI_DATA_FROM_LIBDIR}")
target_include_directories(colibri PRIVATE ${urdfdom_INCLUDE_DIRS})

# ---- installation ------------------------------------------------------------
include(CMakePackageConfigHelpers)
install(TARGETS colibri EXPORT colibriTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/colibri DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        PATTERN "*.in" EXCLUDE)
install(FILES ${PROJECT_BINARY_DIR}/include/colibri/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/colibri)
# Data the models find by name (the generic airfoil table: airfoil="generic").
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/airfoils DESTINATION ${CMAKE_INSTALL_DATADIR}/colibri)
install(EXPORT colibriTargets NAMESPACE colibri::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/colibri)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/colibriConfig.cmake.in
  ${PROJECT_BINARY_DIR}/colibriConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/colibri)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/colibriConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/colibriConfig.cmake
              ${PROJECT_BINARY_DIR}/colibriConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/colibriPluginHelpers.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/colibri)

# ---- the command-line tool ---------------------------------------------------
add_executable(colibri_cli
  cli/main.cpp
  cli/options.cpp
  cli/values.cpp
  cli/commands.cpp
  cli/progress_line.cpp
  cli/initial.cpp)
set_target_properties(colibri_cli PROPERTIES OUTPUT_NAME colibri
                      INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
target_link_libraries(colibri_cli PRIVATE colibri colibri_warnings CLI11::CLI11)
install(TARGETS colibri_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# ---- the plugin manifest writer ------------------------------------------------
# colibri_add_plugin (cmake/colibriPluginHelpers.cmake) runs it after every link
# of a plugin to write the plugin's declarative manifest beside it. Installed
# and exported as colibri::plugin_manifest, so that out-of-tree plugin projects
# get it from find_package(colibri); the in-tree alias has the same name.
add_executable(colibri_plugin_manifest plugin/colibri_plugin_manifest.cpp)
set_target_properties(colibri_plugin_manifest PROPERTIES
                      OUTPUT_NAME colibri-plugin-manifest EXPORT_NAME plugin_manifest
                      INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
target_link_libraries(colibri_plugin_manifest PRIVATE colibri colibri_warnings)
add_executable(colibri::plugin_manifest ALIAS colibri_plugin_manifest)
install(TARGETS colibri_plugin_manifest EXPORT colibriTargets
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
