# The TRV-80 rotor-stand demonstration figures (README.md in this folder).
add_executable(trv80_stand_figures stand_figures.cpp)
target_link_libraries(trv80_stand_figures PRIVATE colibri::colibri CLI11::CLI11)
target_compile_definitions(trv80_stand_figures PRIVATE
  TRV80_STAND_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_features(trv80_stand_figures PRIVATE cxx_std_17)
if(TARGET colibri_warnings)
  target_link_libraries(trv80_stand_figures PRIVATE colibri_warnings)
endif()
if(TARGET malpica_dc_motor)
  add_dependencies(trv80_stand_figures malpica_dc_motor)
endif()

# The program runs end to end (trims of both rotor models, the collective
# sweep, the voltage steps, the derived check) in about 2 s; STAND_DIR given
# explicitly (the source folder, also the default).
if(COLIBRI_BUILD_TESTS)
  colibri_example_command_test(examples.trv80_stand_figures_runs trv80_stand_figures 0
    ARGS ${CMAKE_CURRENT_BINARY_DIR}/results ${CMAKE_CURRENT_SOURCE_DIR}
    FILE ${CMAKE_CURRENT_BINARY_DIR}/results/derived_check.csv
    FILE_REGEX "^model,theta0_deg,[^\n]*\nblades,[^\n]*\ndisk,")
  set_tests_properties(examples.trv80_stand_figures_runs PROPERTIES TIMEOUT 120)
  # The command line (CLI11): --help and the refusals (exit status 2 with
  # CLI11's message, stand_figures.cpp).
  colibri_example_command_test(examples.trv80_stand_figures_help trv80_stand_figures 0
    ARGS --help STDOUT "Usage: trv80_stand_figures \\[OPTIONS\\] OUT_DIR \\[STAND_DIR\\]")
  colibri_example_command_test(examples.trv80_stand_figures_needs_out_dir trv80_stand_figures 2
    STDERR "OUT_DIR is required")
  colibri_example_command_test(examples.trv80_stand_figures_refuses_a_missing_stand_dir
    trv80_stand_figures 2 ARGS out ${CMAKE_CURRENT_BINARY_DIR}/no_such_folder
    STDERR "STAND_DIR: Directory does not exist: [^\n]*no_such_folder")
  colibri_example_command_test(examples.trv80_stand_figures_refuses_a_third_argument
    trv80_stand_figures 2 ARGS out ${CMAKE_CURRENT_SOURCE_DIR} extra
    STDERR "not expected: extra")
endif()
