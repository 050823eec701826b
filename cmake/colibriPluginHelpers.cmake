# colibri_add_plugin(<name> SOURCES <files...> [LIBRARIES <libs...>])
#
# Builds a propulsion plugin: a module library named libcolibri_<name>.so,
# linked against colibri::colibri, with only the COLIBRI_PLUGIN entry symbol
# visible. Works in the colibri tree and in projects that find_package(colibri).
# COLIBRI_PLUGIN_OUTPUT_DIRECTORY, if set, is where the library is written
# (otherwise CMake's default: CMAKE_LIBRARY_OUTPUT_DIRECTORY or the current
# binary folder). colibri finds a plugin on COLIBRI_PLUGIN_PATH, in the folder
# next to the libcolibri it runs with (<libdir>/colibri/plugins, where the
# install rule below puts it), or next to a description that names its model
# (docs/plugins.md).
function(colibri_add_plugin name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "colibri_add_plugin(${name}): no SOURCES")
  endif()
  add_library(${name} MODULE ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES
    PREFIX "lib"
    OUTPUT_NAME "colibri_${name}"
    SUFFIX ".so"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  if(COLIBRI_PLUGIN_OUTPUT_DIRECTORY)
    set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${COLIBRI_PLUGIN_OUTPUT_DIRECTORY}")
  endif()
  target_compile_features(${name} PRIVATE cxx_std_17)
  target_link_libraries(${name} PRIVATE colibri::colibri ${ARG_LIBRARIES})
endfunction()
