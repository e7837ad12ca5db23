# Host-only code: may allocate and use the standard library freely.
add_subdirectory(src/bvh)
add_subdirectory(src/metrics)
add_subdirectory(src/edit)
add_subdirectory(src/io)
add_subdirectory(src/bench)
add_subdirectory(src/plot)
add_subdirectory(src/log)
add_subdirectory(src/sim)
# The logger needs the Linux transports (configure with SUITKF_LINUX_DRIVERS=ON, the default).
if(SUITKF_LINUX_DRIVERS)
  add_subdirectory(src/logger)
endif()
add_subdirectory(src/cli)
