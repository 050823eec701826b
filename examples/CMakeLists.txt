# The top level enables testing after this folder; examples that register a
# CTest test (trv80) need it here already.
if(COLIBRI_BUILD_TESTS)
  enable_testing()
endif()

# colibri_example_command_test(NAME TARGET EXIT [ARGS a b ...] [STDOUT regex]
#                              [STDERR regex] [FILE path FILE_REGEX regex])
# A test that runs the example program TARGET with ARGS and checks its exit
# status, its stdout and stderr and, optionally, a file it writes
# (check_command.cmake). Hermetic like the tests/ suites: the shell's
# COLIBRI_PLUGIN_PATH is unset, so the plugins come from this build.
function(colibri_example_command_test name target exit)
  cmake_parse_arguments(PARSE_ARGV 3 t "" "STDOUT;STDERR;FILE;FILE_REGEX" "ARGS")
  list(JOIN t_ARGS "|" args)
  set(defs "-DPROGRAM=$<TARGET_FILE:${target}>" "-DARGS=${args}" "-DEXIT=${exit}")
  foreach(k STDOUT STDERR FILE FILE_REGEX)
    if(DEFINED t_${k})
      list(APPEND defs "-D${k}=${t_${k}}")
    endif()
  endforeach()
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} ${defs}
                   -P ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/check_command.cmake)
  set_tests_properties(${name} PROPERTIES ENVIRONMENT_MODIFICATION "COLIBRI_PLUGIN_PATH=unset:")
endfunction()

add_subdirectory(host_app)
add_subdirectory(trv80_rotor_stand)
add_subdirectory(trv80)

# host_app's command line (CLI11). Registered here, not in host_app/, whose
# CMakeLists.txt is also the out-of-tree build a user copies. Exit statuses as
# main.cpp documents them: 0 done, 2 a bad command line (CLI11's message).
if(COLIBRI_BUILD_TESTS)
  colibri_example_command_test(examples.host_app_help host_app 0 ARGS --help
    STDOUT "Usage: host_app \\[OPTIONS\\].*--out DIR")
  colibri_example_command_test(examples.host_app_refuses_unknown_option host_app 2
    ARGS --output x STDERR "not expected: x --output")
  colibri_example_command_test(examples.host_app_out_needs_a_folder host_app 2
    ARGS --out STDERR "--out: 1 required TEXT missing")
  # --out DIR writes the result files there (the JSON library's trim file).
  colibri_example_command_test(examples.host_app_writes_results_to_out host_app 0
    ARGS --out ${CMAKE_CURRENT_BINARY_DIR}/host_app_results
    STDOUT "results written to [^\n]*host_app_results"
    FILE ${CMAKE_CURRENT_BINARY_DIR}/host_app_results/trim_hover.json
    FILE_REGEX "\"schema\": \"colibri.trim\"")
endif()
