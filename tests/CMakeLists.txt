# One GoogleTest executable per *_test.cpp file below this folder; each test
# case is registered with CTest. The name is the file's path with '/' -> '_'.
include(GoogleTest)
file(GLOB_RECURSE colibri_test_sources CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
foreach(src IN LISTS colibri_test_sources)
  file(RELATIVE_PATH rel "${CMAKE_CURRENT_SOURCE_DIR}" "${src}")
  string(REPLACE "/" "_" name "${rel}")
  string(REPLACE ".cpp" "" name "${name}")
  add_executable(${name} "${src}")
  target_include_directories(${name} PRIVATE
    "${CMAKE_CURRENT_SOURCE_DIR}"
    "${PROJECT_SOURCE_DIR}/examples/host_app")
  target_link_libraries(${name} PRIVATE colibri::colibri colibri_warnings GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    COLIBRI_CLI_PATH="$<TARGET_FILE:colibri_cli>"
    COLIBRI_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    COLIBRI_BUILD_DATA_DIR="${COLIBRI_BUILD_DATA_DIR}")
  add_dependencies(${name} colibri_cli)
  # Long time-marching suites of whole aircraft with individual-blade rotors:
  # labelled `slow` so that the sanitizer pass (scripts/run_tests.sh
  # --sanitize) can leave them out; the code they run is exercised there by
  # the faster tests of the same blocks and solvers.
  set(labels "")
  if(name MATCHES "^(examples_trv80_consistency_test|examples_trv80_test|solvers_dissimilar_speeds_test)$")
    set(labels slow)
  endif()
  # Hermetic: no test sees the COLIBRI_PLUGIN_PATH of the shell that runs
  # ctest (the plugin tests set it themselves where they test it).
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600
                       ENVIRONMENT_MODIFICATION "COLIBRI_PLUGIN_PATH=unset:" LABELS "${labels}")
endforeach()

# Result files (JSON, MAT): extra libraries and the scipy/h5py round trip.
add_subdirectory(io)
# The command-line tests and the block-facts test read the result files with
# the JSON library.
foreach(t cli_cli_test solvers_block_facts_test registry_new_kind_test)
  if(TARGET ${t})
    target_link_libraries(${t} PRIVATE nlohmann_json::nlohmann_json)
  endif()
endforeach()

# The installed package: install this build to a scratch prefix, then configure,
# build and run examples/host_app against it, outside the build tree.
add_test(NAME install.host_app_builds_against_installed_tree
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
    -DSANITIZE=${COLIBRI_SANITIZE}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.cmake)
set_tests_properties(install.host_app_builds_against_installed_tree PROPERTIES TIMEOUT 900)

# Deliberately broken plugins (tests/plugin/broken) and the throttle/current
# input plugin (tests/plugin/throttle) for the loader's tests, each in a folder
# of its own; the plugin tests also need the shipped plugins built.
set(COLIBRI_BROKEN_PLUGIN_DIR "${CMAKE_CURRENT_BINARY_DIR}/broken_plugins")
add_subdirectory(plugin/broken)
set(COLIBRI_INPUT_PLUGIN_DIR "${CMAKE_CURRENT_BINARY_DIR}/input_plugins")
add_subdirectory(plugin/throttle)
# The battery example's plugin (examples/battery_plugin), built in tree.
set(COLIBRI_BATTERY_PLUGIN_DIR "${CMAKE_CURRENT_BINARY_DIR}/battery_plugin")
add_subdirectory(plugin/battery)
foreach(t plugin_plugin_loader_test plugin_throttle_input_test plugin_manifest_test
          plugin_battery_test plugin_battery_description_test)
  if(TARGET ${t})
    target_compile_definitions(${t} PRIVATE
      COLIBRI_BROKEN_PLUGIN_DIR="${COLIBRI_BROKEN_PLUGIN_DIR}"
      COLIBRI_INPUT_PLUGIN_DIR="${COLIBRI_INPUT_PLUGIN_DIR}"
      COLIBRI_BATTERY_PLUGIN_DIR="${COLIBRI_BATTERY_PLUGIN_DIR}"
      COLIBRI_MANIFEST_TOOL="$<TARGET_FILE:colibri_plugin_manifest>"
      COLIBRI_LIBRARY_DIR="$<TARGET_FILE_DIR:colibri>"
      COLIBRI_BUILD_DIR="${PROJECT_BINARY_DIR}")
    add_dependencies(${t} colibri_broken_plugins test_input_motors malpica_dc_motor
                     dc_motor_inductance battery colibri_plugin_manifest)
  endif()
endforeach()
# The battery's block tests construct its blocks directly: its sources are
# compiled into the test (not the registration, plugin.cpp).
if(TARGET plugin_battery_test)
  target_sources(plugin_battery_test PRIVATE
    "${PROJECT_SOURCE_DIR}/examples/battery_plugin/battery_pack.cpp"
    "${PROJECT_SOURCE_DIR}/examples/battery_plugin/esc_dc_motor.cpp")
  target_include_directories(plugin_battery_test PRIVATE "${PROJECT_SOURCE_DIR}/examples/battery_plugin")
endif()
# The end-to-end battery test reads trim.json with the JSON library.
if(TARGET plugin_battery_description_test)
  target_link_libraries(plugin_battery_description_test PRIVATE nlohmann_json::nlohmann_json)
endif()
# Both parse elements from XML text themselves (tests/plugin/fake_build_context.hpp).
foreach(t plugin_manifest_test plugin_battery_test)
  if(TARGET ${t})
    target_link_libraries(${t} PRIVATE tinyxml2::tinyxml2)
  endif()
endforeach()
foreach(t propulsion_dc_motor_test propulsion_geared_drive_test)
  if(TARGET ${t})
    add_dependencies(${t} malpica_dc_motor dc_motor_inductance)
  endif()
endforeach()

# A propulsion plugin built out of tree: install this build to a scratch prefix,
# build examples/custom_motor_plugin against it (find_package + colibri_add_plugin),
# and trim its stand with the installed CLI, the plugin found through COLIBRI_PLUGIN_PATH.
add_test(NAME install.custom_plugin_builds_and_trims_against_installed_tree
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/custom_plugin_test
    -DCONFIGURED_PREFIX=${CMAKE_INSTALL_PREFIX}
    -DSANITIZE=${COLIBRI_SANITIZE}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install/custom_plugin_test.cmake)
set_tests_properties(install.custom_plugin_builds_and_trims_against_installed_tree PROPERTIES TIMEOUT 900)

# A plugin of two kinds of block built out of tree: examples/battery_plugin
# (<colibri:battery> and esc_dc_motor) against the scratch install, listed from
# its manifest and trimmed with the installed CLI (free derivative of pack.soc).
add_test(NAME install.battery_plugin_builds_and_trims_against_installed_tree
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/battery_plugin_test
    -DSANITIZE=${COLIBRI_SANITIZE}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install/battery_plugin_test.cmake)
set_tests_properties(install.battery_plugin_builds_and_trims_against_installed_tree PROPERTIES TIMEOUT 900)

# The install tests install this build (and write its install_manifest.txt):
# never at the same time.
set_tests_properties(install.host_app_builds_against_installed_tree
                     install.custom_plugin_builds_and_trims_against_installed_tree
                     install.battery_plugin_builds_and_trims_against_installed_tree
                     PROPERTIES RESOURCE_LOCK colibri_install)
# None sees the COLIBRI_PLUGIN_PATH of the shell that runs ctest.
set_tests_properties(install.host_app_builds_against_installed_tree
                     install.custom_plugin_builds_and_trims_against_installed_tree
                     install.battery_plugin_builds_and_trims_against_installed_tree
                     PROPERTIES ENVIRONMENT_MODIFICATION "COLIBRI_PLUGIN_PATH=unset:")
# Labelled `install`: they test the package (install rules, find_package,
# out-of-tree builds, manifests), which the plain pass does; the sanitizer pass
# leaves them out (scripts/run_tests.sh --sanitize): rebuilding three projects
# instrumented costs CI minutes and finds nothing the in-tree tests of the same
# code would not.
set_tests_properties(install.host_app_builds_against_installed_tree
                     install.custom_plugin_builds_and_trims_against_installed_tree
                     install.battery_plugin_builds_and_trims_against_installed_tree
                     PROPERTIES LABELS install)

# Shipped XML files are well-formed for strict parsers too.
find_program(COLIBRI_PYTHON3 NAMES python3)
if(COLIBRI_PYTHON3)
  add_test(NAME xml.shipped_files_are_well_formed
           COMMAND ${COLIBRI_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/xml_well_formed.py ${PROJECT_SOURCE_DIR})
endif()

# Every sh/bash block of the README and the docs runs as written (or says, in a
# `<!-- doc-test: skip REASON -->` line, which test runs it instead):
# tests/docs/doc_commands.py, in a scratch copy of the checkout's top.
set(COLIBRI_DOC_PYTHON /usr/bin/python3)
if(NOT EXISTS ${COLIBRI_DOC_PYTHON})
  set(COLIBRI_DOC_PYTHON ${COLIBRI_PYTHON3})
endif()
foreach(doc README.md docs/plugins.md docs/cli.md examples/custom_motor_plugin/README.md
            examples/battery_plugin/README.md
            examples/trv80/README.md examples/trv80_rotor_stand/README.md)
  string(REGEX REPLACE "[/.]" "_" doc_id "${doc}")
  set(doc_skips "")
  if(doc STREQUAL "README.md")
    # The README opens with the two commands of a fresh machine, which .ci/run runs.
    set(doc_skips "--skip-block" "1=the two commands of a fresh machine: .ci/run runs them")
  endif()
  add_test(NAME docs.commands.${doc_id}
           COMMAND ${COLIBRI_DOC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs/doc_commands.py
                   ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${doc} ${doc_skips})
  set_tests_properties(docs.commands.${doc_id} PROPERTIES TIMEOUT 1200)
endforeach()
set_tests_properties(docs.commands.examples_trv80_README_md PROPERTIES LABELS slow)
# The harness itself: a failing block and a skip without a reason are failures.
# (The messages are the harness's; ls exits 2 for a missing file.)
set(doc_harness_failing_block "failing_block.md:8: FAILED with status 2")
set(doc_harness_skip_without_reason "skip_without_reason.md:5: 'doc-test: skip' needs a reason")
foreach(bad failing_block skip_without_reason)
  add_test(NAME docs.harness_rejects_${bad}
           COMMAND ${COLIBRI_DOC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs/doc_commands.py
                   ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} tests/docs/fixtures/${bad}.md)
  set_tests_properties(docs.harness_rejects_${bad} PROPERTIES
                       PASS_REGULAR_EXPRESSION "${doc_harness_${bad}}")
endforeach()
add_test(NAME docs.harness_runs_blocks_in_order_in_one_folder
         COMMAND ${COLIBRI_DOC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs/doc_commands.py
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} tests/docs/fixtures/passing.md)
# --skip-block: the failing fixture's second block skipped by number passes.
add_test(NAME docs.harness_skips_a_block_by_number
         COMMAND ${COLIBRI_DOC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs/doc_commands.py
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} tests/docs/fixtures/failing_block.md
                 --skip-block "2=the fixture's failing block")
