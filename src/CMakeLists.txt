# The colibri library: block templates live in headers and are instantiated
# here for double and Jet; solver glue (Ceres, IDA) is compiled.
add_library(colibri
  core/block.cpp
  core/aircraft.cpp
  blocks/rigid_body.cpp
  blocks/disk_rotor.cpp
  blocks/mixer.cpp
  solvers/trim.cpp
  solvers/linearize.cpp
  solvers/input_signal.cpp
  solvers/simulate.cpp
  solvers/eigen_linear_solver.cpp
)
add_library(colibri::colibri ALIAS colibri)
set_target_properties(colibri PROPERTIES VERSION ${PROJECT_VERSION}
                                         SOVERSION ${PROJECT_VERSION_MAJOR})
target_compile_features(colibri PUBLIC cxx_std_17)
target_include_directories(colibri PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(colibri
  PUBLIC Eigen3::Eigen Ceres::ceres
  PRIVATE colibri_warnings
          SUNDIALS::ida_shared SUNDIALS::nvecserial_shared
          SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared)
