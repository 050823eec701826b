# The result-file tests. The GoogleTest executables io_results_test and
# io_mat_files_test come from tests/CMakeLists.txt; they also read what they
# check with the libraries themselves (nlohmann-json, matio).
target_link_libraries(io_results_test PRIVATE nlohmann_json::nlohmann_json)
target_link_libraries(io_mat_files_test PRIVATE PkgConfig::MATIO)

# MAT-files read by independent readers: scipy.io.loadmat (version 5) and h5py
# (version 7.3). A Python with both is required, not optional: without it the
# round trip would go untested silently.
set(COLIBRI_SCIPY_PYTHON "/usr/bin/python3" CACHE FILEPATH
    "Python 3 with scipy and h5py, for the MAT-file round-trip test")
execute_process(COMMAND "${COLIBRI_SCIPY_PYTHON}" -c "import scipy.io, scipy.signal, h5py, numpy"
                RESULT_VARIABLE colibri_scipy_status OUTPUT_QUIET ERROR_VARIABLE colibri_scipy_error)
if(NOT colibri_scipy_status EQUAL 0)
  message(FATAL_ERROR
    "The MAT-file tests need Python 3 with scipy and h5py; '${COLIBRI_SCIPY_PYTHON}' "
    "-c 'import scipy.io, h5py' failed:\n${colibri_scipy_error}\n"
    "Install them with scripts/install_dependencies.sh (Debian: python3-scipy python3-h5py), "
    "point -DCOLIBRI_SCIPY_PYTHON=/path/to/python3 at an interpreter that has them, or "
    "configure with -DCOLIBRI_BUILD_TESTS=OFF.")
endif()

add_executable(io_write_result_files write_result_files.cpp)
target_link_libraries(io_write_result_files PRIVATE colibri::colibri colibri_warnings
                      nlohmann_json::nlohmann_json)
add_test(NAME io.mat_files_read_by_scipy_and_h5py
         COMMAND "${COLIBRI_SCIPY_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/check_mat_files.py"
                 $<TARGET_FILE:io_write_result_files> "${CMAKE_CURRENT_BINARY_DIR}/mat_files"
                 "${PROJECT_SOURCE_DIR}/examples/quadrotor/quadrotor.urdf")
set_tests_properties(io.mat_files_read_by_scipy_and_h5py PROPERTIES TIMEOUT 300)
