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
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()
