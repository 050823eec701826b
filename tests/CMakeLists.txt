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
    COLIBRI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${name} colibri_cli)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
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
