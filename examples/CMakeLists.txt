add_subdirectory(host_app)
