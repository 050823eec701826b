# The TRV-80 rotor-stand demonstration figures (README.md in this folder).
add_executable(trv80_stand_figures stand_figures.cpp)
target_link_libraries(trv80_stand_figures PRIVATE colibri::colibri)
target_compile_definitions(trv80_stand_figures PRIVATE
  TRV80_STAND_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_features(trv80_stand_figures PRIVATE cxx_std_17)
if(TARGET colibri_warnings)
  target_link_libraries(trv80_stand_figures PRIVATE colibri_warnings)
endif()
