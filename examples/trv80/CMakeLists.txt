# The TRV-80 example aircraft (README.md in this folder): trv80.urdf from C++.
add_executable(trv80_example trv80_example.cpp)
target_link_libraries(trv80_example PRIVATE colibri::colibri)
target_compile_definitions(trv80_example PRIVATE TRV80_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_features(trv80_example PRIVATE cxx_std_17)
if(TARGET colibri_warnings)
  target_link_libraries(trv80_example PRIVATE colibri_warnings)
endif()
# The motors are a plugin: build it with the example.
if(TARGET malpica_dc_motor)
  add_dependencies(trv80_example malpica_dc_motor)
endif()

# The example runs end to end (trims, four responses with each rotor model,
# linear models) and writes its files; it fails if a trim does not converge.
# The individual-blade responses take about 1 s of wall time per simulated
# second (the step is held to 10 deg of azimuth), so the test runs 3 s
# responses; make_figures.sh runs the full 10 s ones, which must also settle
# (trv80_example.cpp).
# (The top level enables testing after adding examples/: examples/CMakeLists.txt
# enables it for this folder.)
if(COLIBRI_BUILD_TESTS)
  add_test(NAME examples.trv80_runs
           COMMAND trv80_example ${CMAKE_CURRENT_BINARY_DIR}/results --duration 3)
  # Whole-aircraft time marching of eight individual-blade rotors (and, since
  # the inflow harmonics, a 10 s periodic trim): labelled `slow`, like the
  # TRV-80 test suites, so the sanitizer pass leaves it out.
  set_tests_properties(examples.trv80_runs PROPERTIES TIMEOUT 600 LABELS slow)
endif()
