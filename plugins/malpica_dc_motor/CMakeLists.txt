colibri_add_plugin(malpica_dc_motor SOURCES malpica_dc_motor.cpp)
install(TARGETS malpica_dc_motor LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/colibri/plugins)
