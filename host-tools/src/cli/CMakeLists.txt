add_executable(suitkf main.cpp args.cpp cmd_edit.cpp cmd_calibrate.cpp recording_input.cpp cmd_bench.cpp cmd_bench_accuracy.cpp cmd_figures.cpp cmd_export.cpp
               cmd_view.cpp)
target_compile_definitions(suitkf PRIVATE SUITKF_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
target_link_libraries(suitkf PRIVATE suitkf::edit suitkf::calibration suitkf::metrics suitkf::bench suitkf::io suitkf::plot suitkf::log
                      suitkf::view suitkf::evaluation)
if(TARGET suitkf::logger)
  target_sources(suitkf PRIVATE cmd_log.cpp)
  target_link_libraries(suitkf PRIVATE suitkf::logger suitkf::view_live)
  target_compile_definitions(suitkf PRIVATE SUITKF_HAVE_LOGGER)
  target_sources(suitkf PRIVATE cmd_sim.cpp cmd_bench_logging.cpp cmd_bench_device.cpp cmd_bench_heading.cpp
                                cmd_calibrate_device.cpp device_take.cpp)
  target_link_libraries(suitkf PRIVATE suitkf::simrun suitkf::logbench)
  target_compile_definitions(suitkf PRIVATE SUITKF_HAVE_BENCH_LOGGING)
  target_compile_definitions(suitkf PRIVATE SUITKF_BUILD_DIR="${CMAKE_BINARY_DIR}")
  # suitkf bench soak (docs/reliability.md)
  add_subdirectory(${PROJECT_SOURCE_DIR}/host-tools/src/soak ${CMAKE_CURRENT_BINARY_DIR}/soak)
  target_sources(suitkf PRIVATE cmd_bench_soak.cpp)
  target_link_libraries(suitkf PRIVATE suitkf::soak)
  target_compile_definitions(suitkf PRIVATE SUITKF_HAVE_SOAK)
endif()
# suitkf bench firmware and suitkf flash, with the QEMU instruction-counting plugin.
include(${PROJECT_SOURCE_DIR}/bench/firmware/host.cmake)
