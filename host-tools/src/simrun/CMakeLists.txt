# suitkf sim's library: a mocap clip through the simulated suit's sensors into the real firmware
# (an MCU image in QEMU, or the boards' loop built for the host) and back, with its figures.
# run_qemu is a library of its own: the firmware QEMU tests use it without the rest.
find_package(Threads REQUIRED)
add_library(suitkf_qemu_run STATIC qemu_process.cpp)
add_library(suitkf::qemu_run ALIAS suitkf_qemu_run)
target_include_directories(suitkf_qemu_run PUBLIC ${PROJECT_SOURCE_DIR}/host-tools/include)
target_link_libraries(suitkf_qemu_run PUBLIC Threads::Threads)

# The host side goes through LinkSession (the logger, built with SUITKF_LINUX_DRIVERS).
if(NOT TARGET suitkf::logger)
  return()
endif()
add_library(suitkf_simrun STATIC
            suit_sensor_model.cpp resample.cpp clip_input.cpp suit_sensors.cpp
            sensor_protocol.cpp host_board.cpp board_runner.cpp link_log.cpp device_motion.cpp
            sim_figures.cpp simulation.cpp functional_calibration.cpp sim_report.cpp sim_plots.cpp subprocess.cpp
            sensor_feed.cpp linux_board.cpp recording_input.cpp recording_figures.cpp
            device_bench.cpp heading_bench.cpp)
add_library(suitkf::simrun ALIAS suitkf_simrun)
target_include_directories(suitkf_simrun PUBLIC ${PROJECT_SOURCE_DIR}/host-tools/include
                                                ${PROJECT_SOURCE_DIR}/boards/common/include)
target_link_libraries(suitkf_simrun PUBLIC suitkf::sim suitkf::logger suitkf::log
                      suitkf::evaluation suitkf::metrics suitkf::edit suitkf::plot
                      suitkf::firmware suitkf::qemu_run suitkf::linux_tcp suitkf::io)
