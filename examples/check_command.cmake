# Runs one example program and checks what it did (the command-line tests of
# examples/CMakeLists.txt, colibri_example_command_test):
#
#   cmake -DPROGRAM=<exe> [-DARGS=a|b|c] -DEXIT=<status>
#         [-DSTDOUT=<regex>] [-DSTDERR=<regex>] [-DFILE=<path> -DFILE_REGEX=<regex>]
#         -P check_command.cmake
#
# ARGS separates the program's arguments with '|' (a CMake list would be split
# by add_test). The test fails, printing the program's output, unless its exit
# status is EXIT, its stdout matches STDOUT, its stderr matches STDERR and, when
# FILE is given, that file exists afterwards and its text matches FILE_REGEX.
if(NOT PROGRAM OR NOT DEFINED EXIT)
  message(FATAL_ERROR "check_command.cmake needs -DPROGRAM=... and -DEXIT=...")
endif()
set(args "")
if(DEFINED ARGS AND NOT ARGS STREQUAL "")
  string(REPLACE "|" ";" args "${ARGS}")
endif()
if(FILE)
  file(REMOVE "${FILE}")  # a file left by an earlier run proves nothing
endif()
execute_process(COMMAND "${PROGRAM}" ${args}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(what "${PROGRAM} ${args}\n--- stdout:\n${out}\n--- stderr:\n${err}")
if(NOT rc STREQUAL "${EXIT}")
  message(FATAL_ERROR "exit status ${rc}, expected ${EXIT}: ${what}")
endif()
if(DEFINED STDOUT AND NOT out MATCHES "${STDOUT}")
  message(FATAL_ERROR "stdout does not match '${STDOUT}': ${what}")
endif()
if(DEFINED STDERR AND NOT err MATCHES "${STDERR}")
  message(FATAL_ERROR "stderr does not match '${STDERR}': ${what}")
endif()
if(FILE)
  if(NOT EXISTS "${FILE}")
    message(FATAL_ERROR "${FILE} was not written: ${what}")
  endif()
  file(READ "${FILE}" text)
  if(NOT text MATCHES "${FILE_REGEX}")
    message(FATAL_ERROR "${FILE} does not match '${FILE_REGEX}': ${what}")
  endif()
endif()
