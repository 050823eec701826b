colibri_add_plugin(dc_motor_inductance SOURCES dc_motor_inductance.cpp)
install(TARGETS dc_motor_inductance LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/colibri/plugins)
