# Benchmarks (not timed tests): run build/bin/colibri_benchmarks.
find_package(benchmark REQUIRED)
add_executable(colibri_benchmarks core_benchmarks.cpp)
target_include_directories(colibri_benchmarks PRIVATE "${PROJECT_SOURCE_DIR}/examples/host_app")
target_link_libraries(colibri_benchmarks PRIVATE colibri::colibri colibri_warnings benchmark::benchmark)

add_executable(colibri_blade_benchmarks blade_benchmarks.cpp)
target_link_libraries(colibri_blade_benchmarks PRIVATE colibri::colibri colibri_warnings benchmark::benchmark)
target_compile_definitions(colibri_blade_benchmarks PRIVATE COLIBRI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(colibri_blade_benchmarks malpica_dc_motor)
