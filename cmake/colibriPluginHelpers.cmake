# colibri_add_plugin(<name> SOURCES <files...> [LIBRARIES <libs...>] [NO_MANIFEST])
#
# Builds a plugin (propulsion models and/or component kinds, docs/plugins.md):
# a module library named libcolibri_<name>.so, linked against colibri::colibri,
# with only the COLIBRI_PLUGIN entry symbol visible, and, after every link, its
# declarative manifest libcolibri_<name>.manifest.json beside it, written by
# colibri-plugin-manifest (the target colibri::plugin_manifest: in the colibri
# tree, or from the installed package), which loads the fresh library and
# dumps the manifest its COLIBRI_PLUGIN declares. colibri reads manifests, not
# libraries, when it looks for plugins: a library without one is not used.
# A library that cannot be loaded by this colibri (built with other flags)
# fails its build here. NO_MANIFEST leaves the manifest out (the loader's tests
# build deliberately broken libraries with it).
#
# Works in the colibri tree and in projects that find_package(colibri).
# COLIBRI_PLUGIN_OUTPUT_DIRECTORY, if set, is where the library (and its
# manifest) is written (otherwise CMake's default: CMAKE_LIBRARY_OUTPUT_DIRECTORY
# or the current binary folder). colibri finds a plugin on COLIBRI_PLUGIN_PATH,
# in the folder next to the libcolibri it runs with (<libdir>/colibri/plugins,
# where colibri_install_plugin puts it), or next to a description that names
# its model or element (docs/plugins.md).
function(colibri_add_plugin name)
  cmake_parse_arguments(ARG "NO_MANIFEST" "" "SOURCES;LIBRARIES" ${ARGN})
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
  if(NOT ARG_NO_MANIFEST)
    if(NOT TARGET colibri::plugin_manifest)
      message(FATAL_ERROR "colibri_add_plugin(${name}): no target colibri::plugin_manifest "
                          "(the manifest writer): use the colibri package's config "
                          "(find_package(colibri)) or the colibri tree")
    endif()
    add_custom_command(TARGET ${name} POST_BUILD
      COMMAND colibri::plugin_manifest "$<TARGET_FILE:${name}>"
      COMMENT "Writing the plugin manifest libcolibri_${name}.manifest.json"
      VERBATIM)
    set_property(TARGET ${name} APPEND PROPERTY ADDITIONAL_CLEAN_FILES
                 "$<TARGET_FILE_DIR:${name}>/libcolibri_${name}.manifest.json")
  endif()
endfunction()

# colibri_install_plugin(<name> [DESTINATION <dir>])
#
# Installs a plugin made by colibri_add_plugin together with its manifest, by
# default to <libdir>/colibri/plugins of the install prefix: the folder the
# colibri installed there searches.
function(colibri_install_plugin name)
  cmake_parse_arguments(ARG "" "DESTINATION" "" ${ARGN})
  if(NOT ARG_DESTINATION)
    include(GNUInstallDirs)
    set(ARG_DESTINATION "${CMAKE_INSTALL_LIBDIR}/colibri/plugins")
  endif()
  install(TARGETS ${name} LIBRARY DESTINATION "${ARG_DESTINATION}")
  install(FILES "$<TARGET_FILE_DIR:${name}>/libcolibri_${name}.manifest.json"
          DESTINATION "${ARG_DESTINATION}")
endfunction()
