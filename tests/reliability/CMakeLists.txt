# Faults against the real firmware (docs/reliability.md): what the soak found in the Xbus bus
# source, and the soak itself for a few simulated seconds (label unit).
suitkf_add_test(xbus_source_faults_test SOURCES xbus_source_faults_test.cpp
                LIBS suitkf_firmware_test_support LABELS unit)
if(TARGET suitkf::soak)
  suitkf_add_test(soak_test SOURCES soak_test.cpp LIBS suitkf::soak LABELS unit)
endif()

# The sensor bus's faults into the Cortex-M4F image in QEMU (label qemu): the image is built by
# the firmware QEMU tests' fixture (tests/firmware/qemu_tests.cmake) in BUILD/mcu/board-mps2-an386.
if(TARGET suitkf_firmware_host_run AND TARGET suitkf::qemu_run AND SUITKF_ARM_GXX AND SUITKF_QEMU_ARM)
  add_executable(sensor_faults_qemu_test sensor_faults_qemu_test.cpp)
  target_link_libraries(sensor_faults_qemu_test PRIVATE suitkf_firmware_host_run suitkf::qemu_run
                        GTest::gtest GTest::gtest_main)
  target_compile_definitions(sensor_faults_qemu_test PRIVATE
    SUITKF_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    SUITKF_IMAGE="${CMAKE_BINARY_DIR}/mcu/board-mps2-an386/suitkf-mps2-an386.elf")
  add_test(NAME sensor_faults_qemu_mps2-an386 COMMAND sensor_faults_qemu_test)
  set_tests_properties(sensor_faults_qemu_mps2-an386 PROPERTIES LABELS "qemu"
                       FIXTURES_REQUIRED firmware_image_mps2-an386 TIMEOUT 120)
endif()

# The logger killed and restarted against the Linux board process over TCP (label unit).
if(TARGET suitkf_firmware_host_run AND SUITKF_LINUX_DRIVERS AND TARGET suitkf::logger)
  suitkf_add_test(logger_restart_test SOURCES logger_restart_test.cpp
                  LIBS suitkf_firmware_host_run suitkf::linux_tcp suitkf::log suitkf::simrun LABELS unit
                  SERIAL)  # a real-time board: alone, or it runs late
  target_include_directories(logger_restart_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/hil)
  target_compile_definitions(logger_restart_test PRIVATE
                             SUITKF_LINUX_BOARD="$<TARGET_FILE:suitkf-linux-board>"
                             SUITKF_CLI="$<TARGET_FILE:suitkf>")
  add_dependencies(logger_restart_test suitkf-linux-board suitkf)
endif()

# CAN faults and the USB unplug into the Linux board in the kernel guest (label hil), one boot.
if(SUITKF_LINUX_DRIVERS AND TARGET suitkf::log)
  add_executable(can_fault_tool can_fault_tool.cpp)
  add_executable(fault_log_check fault_log_check.cpp)
  target_link_libraries(fault_log_check PRIVATE suitkf::log)
  # Rows 1000..2199 of the recording, as linux_board_hil plays them (tests/hil).
  set(reliability_rows ${CMAKE_BINARY_DIR}/tests/hil/suit_rows_1000_2199.csv)
  add_dependencies(fault_log_check hil_recording_rows)
  suitkf_add_guest_test(NAME reliability_guest LABELS hil NO_GADGET
                        SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/reliability_guest.sh
                        PROGRAMS suitkf-linux-board suitkf-can-nodes suitkf can_fault_tool
                                 fault_log_check
                        ARGS ${reliability_rows} 60 FILES ${reliability_rows} TIMEOUT 90)
  # Alone: the guest's one software CPU runs everything in real time (tests/hil).
  set_tests_properties(reliability_guest PROPERTIES RUN_SERIAL TRUE)
endif()
