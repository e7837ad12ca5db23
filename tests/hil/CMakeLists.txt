# End-to-end tests of the Linux board (boards/linux): over TCP on loopback (label unit), and in
# the QEMU kernel guest with vcan0, the board's own USB gadget and the host logger on all three
# USB transports (label hil).
add_library(suitkf_hil_log_check STATIC log_check.cpp)
target_link_libraries(suitkf_hil_log_check PUBLIC suitkf::log)

add_executable(hil_log_check hil_log_check.cpp)
target_link_libraries(hil_log_check PRIVATE suitkf_hil_log_check)

if(TARGET suitkf_firmware_host_run AND TARGET suitkf::logger)
  suitkf_add_test(linux_board_tcp_test SOURCES linux_board_tcp_test.cpp
                  LIBS suitkf_hil_log_check suitkf_firmware_host_run suitkf::linux_tcp suitkf::simrun
                  LABELS unit SERIAL)  # a real-time board fed over TCP: alone, or it runs late
  target_compile_definitions(linux_board_tcp_test PRIVATE
                             SUITKF_LINUX_BOARD="$<TARGET_FILE:suitkf-linux-board>"
                             SUITKF_CLI="$<TARGET_FILE:suitkf>")
  add_dependencies(linux_board_tcp_test suitkf-linux-board suitkf)
endif()

# suitkf bench logging, short (2 suits x 3 s at 240 Hz, one logger); alone, like the test above.
if(TARGET suitkf::logbench)
  suitkf_add_test(logging_bench_test SOURCES logging_bench_test.cpp LIBS suitkf::logbench
                  LABELS hil SERIAL)
  target_compile_definitions(logging_bench_test PRIVATE
                             SUITKF_LINUX_BOARD="$<TARGET_FILE:suitkf-linux-board>"
                             SUITKF_CLI="$<TARGET_FILE:suitkf>")
  add_dependencies(logging_bench_test suitkf-linux-board suitkf)
endif()

# Rows 1000..2199 of the real recording (12 s at 100 Hz; the nodes loop over them): the whole
# 12 MB file would take the emulated guest seconds to parse.
set(hil_rows ${CMAKE_CURRENT_BINARY_DIR}/suit_rows_1000_2199.csv)
add_custom_command(OUTPUT ${hil_rows}
                   COMMAND sh -c "sed -n '1p;1002,2201p' \"$1\" > \"$2\"" sh
                           ${PROJECT_SOURCE_DIR}/data/suit/qmt_fullbody_16imu_100hz.csv ${hil_rows}
                   DEPENDS ${PROJECT_SOURCE_DIR}/data/suit/qmt_fullbody_16imu_100hz.csv VERBATIM)
add_custom_target(hil_recording_rows DEPENDS ${hil_rows})
add_dependencies(hil_log_check hil_recording_rows)

# 60 Hz (the loop's lowest rate), 5 s per transport: the emulated guest runs the nodes, the
# board, the logger and both sides of USB on one software CPU, and at 100 Hz a loaded build
# machine made the board overrun frames (docs/firmware.md, "The Linux board").
suitkf_add_guest_test(NAME linux_board_hil LABELS hil NO_GADGET
                      SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/hil_guest.sh
                      PROGRAMS suitkf-linux-board suitkf-can-nodes suitkf hil_log_check
                      ARGS ${hil_rows} 60 5 200
                      FILES ${hil_rows} TIMEOUT 90)
# Alone: the guest's one software CPU runs everything in real time (see above).
set_tests_properties(linux_board_hil PROPERTIES RUN_SERIAL TRUE)

# suitkf calibrate --device against the Linux board fed by a simulated wearer in real time.
if(TARGET suitkf::logger AND TARGET suitkf::simrun)
  suitkf_add_test(device_calibration_test SOURCES device_calibration_test.cpp
                  LIBS suitkf::simrun suitkf::calibration suitkf::linux_tcp LABELS hil SERIAL)
  target_compile_definitions(device_calibration_test PRIVATE
                             SUITKF_LINUX_BOARD="$<TARGET_FILE:suitkf-linux-board>"
                             SUITKF_CLI="$<TARGET_FILE:suitkf>")
  add_dependencies(device_calibration_test suitkf-linux-board suitkf)
endif()
