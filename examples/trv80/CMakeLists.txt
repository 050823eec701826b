# The TRV-80 example aircraft (README.md in this folder): trv80.urdf from C++.
add_executable(trv80_example trv80_example.cpp)
target_link_libraries(trv80_example PRIVATE colibri::colibri CLI11::CLI11)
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
  # The duration is given with a unit, 3000 ms = 3 s (the ms of
  # colibri/core/units.hpp): the program says it runs 3 s responses
  # and timings.csv records 3 s simulated.
  colibri_example_command_test(examples.trv80_runs trv80_example 0
    ARGS ${CMAKE_CURRENT_BINARY_DIR}/results --duration 3000ms
    STDOUT "responses of 3 s"
    FILE ${CMAKE_CURRENT_BINARY_DIR}/results/timings.csv
    FILE_REGEX "simulate_lat,[^,]*,3 s simulated")
  # Whole-aircraft time marching of eight individual-blade rotors (and, since
  # the inflow harmonics, a 10 s periodic trim): labelled `slow`, like the
  # TRV-80 test suites, so the sanitizer pass leaves it out.
  set_tests_properties(examples.trv80_runs PROPERTIES TIMEOUT 600 LABELS slow)

  # The command line (CLI11): --help, and the refusals, which exit with
  # status 2 and CLI11's message naming the option (trv80_example.cpp) before
  # anything is computed.
  colibri_example_command_test(examples.trv80_example_help trv80_example 0 ARGS --help
    STDOUT "Usage: trv80_example \\[OPTIONS\\] OUT_DIR.*--duration T\\[UNIT\\].*--aircraft FILE.*--disk FILE")
  colibri_example_command_test(examples.trv80_example_needs_out_dir trv80_example 2
    STDERR "OUT_DIR is required")
  colibri_example_command_test(examples.trv80_example_refuses_a_duration_in_kg trv80_example 2
    ARGS out --duration 10kg
    STDERR "--duration: '10kg' has unit 'kg'. accepted: s, ms")
  colibri_example_command_test(examples.trv80_example_refuses_a_zero_duration trv80_example 2
    ARGS out --duration 0ms STDERR "--duration: must be > 0 s, got '0ms'")
  colibri_example_command_test(examples.trv80_example_refuses_a_missing_aircraft trv80_example 2
    ARGS out --aircraft ${CMAKE_CURRENT_BINARY_DIR}/no_such.urdf
    STDERR "--aircraft: File does not exist: [^\n]*no_such.urdf")
  colibri_example_command_test(examples.trv80_example_refuses_an_unknown_option trv80_example 2
    ARGS out --steps 3 STDERR "not expected: 3 --steps")
  # The committed results are in the current trim.json schema: the CLI reads
  # results/trim.json back as the starting point of trv80.urdf (README.md,
  # "Running it"); a format change that leaves them stale fails here.
  if(TARGET colibri_cli)
    colibri_example_command_test(examples.trv80_results_trim_reads_back colibri_cli 0
      ARGS simulate ${CMAKE_CURRENT_SOURCE_DIR}/trv80.urdf
           --initial ${CMAKE_CURRENT_SOURCE_DIR}/results/trim.json --duration 0.02
           --out ${CMAKE_CURRENT_BINARY_DIR}/results_initial
      STDOUT "starting from [^\n]*results/trim.json"
      FILE ${CMAKE_CURRENT_BINARY_DIR}/results_initial/time_history.csv
      FILE_REGEX "^time,")
  endif()
endif()
