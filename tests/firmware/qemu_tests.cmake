# The QEMU tests (label qemu). Each board image is built in its own tree below this one with the
# cross toolchain (a fixture test, as tests/estimator does for the estimator's MCU check), then
# firmware_qemu_runner runs it on the real suit recording and compares it with the host build.
# run_qemu (serving the image's two UARTs) is host-tools/src/simrun, shared with suitkf sim.
add_executable(firmware_qemu_runner qemu_runner/qemu_runner.cpp)
target_include_directories(firmware_qemu_runner PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(firmware_qemu_runner PRIVATE suitkf_firmware_host_run suitkf::qemu_run)

find_program(SUITKF_ARM_GXX arm-none-eabi-g++)
find_program(SUITKF_QEMU_ARM qemu-system-arm)
if(NOT SUITKF_ARM_GXX OR NOT SUITKF_QEMU_ARM)
  message(WARNING "arm-none-eabi-g++ or qemu-system-arm not found: the QEMU firmware tests are not registered")
  return()
endif()

set(SUITKF_QEMU_BOARDS
# board; QEMU machine; toolchain; scalar; runner options (qemu_runner.cpp: --constraint-weight)
    "mps2-an386|mps2-an386|cortex-m4f|float"
    "mps2-an385|mps2-an385|cortex-m3|fixed"
    "stm32f405|netduinoplus2|cortex-m4f|float")
foreach(entry IN LISTS SUITKF_QEMU_BOARDS)
  string(REPLACE "|" ";" cfg "${entry}")
  list(GET cfg 0 board)
  list(GET cfg 1 machine)
  list(GET cfg 2 core)
  list(GET cfg 3 scalar)
  set(extra "")  # runner options, if any
  list(LENGTH cfg n)
  if(n GREATER 4)
    list(SUBLIST cfg 4 -1 extra)
  endif()
  if(NOT EXISTS ${PROJECT_SOURCE_DIR}/boards/${board}/board.cpp)
    continue()
  endif()
  set(dir ${CMAKE_BINARY_DIR}/mcu/board-${board})
  add_test(NAME firmware_image_builds_for_${board}
           COMMAND sh -c "cmake -S '${PROJECT_SOURCE_DIR}/boards' -B '${dir}' --toolchain '${PROJECT_SOURCE_DIR}/cmake/toolchains/${core}.cmake' -DSUITKF_BOARD=${board} >/dev/null && cmake --build '${dir}'")
  set_tests_properties(firmware_image_builds_for_${board} PROPERTIES LABELS "qemu;mcu"
                       FIXTURES_SETUP firmware_image_${board})
  add_test(NAME firmware_qemu_${board}_matches_host_on_the_suit_recording
           COMMAND firmware_qemu_runner --machine ${machine} --board ${board} --elf ${dir}/suitkf-${board}.elf
                   --scalar ${scalar} --data ${PROJECT_SOURCE_DIR}/data/suit/qmt_fullbody_16imu_100hz.csv
                   --frames 300 --first-row 1000 --work ${dir} --timeout-s 100 ${extra})
  set_tests_properties(firmware_qemu_${board}_matches_host_on_the_suit_recording PROPERTIES
                       LABELS "qemu" FIXTURES_REQUIRED firmware_image_${board} TIMEOUT 120)
endforeach()

# Start held back 3 s while the sensor bytes flow: the image's sensor ring is full and its receive
# interrupt masked when the first frame reads it (verified with the QEMU monitor). A byte that
# arrived while the first read unmasked it raised no interrupt, and the image waited in WFI for
# good after one pose frame (issue 8; about 1 run in 30 under load, tests/firmware/cmsdk_uart_test
# reproduces it deterministically). Its own work directory: its sockets must not meet the other
# test's.
if(EXISTS ${PROJECT_SOURCE_DIR}/boards/mps2-an386/board.cpp)
  set(dir ${CMAKE_BINARY_DIR}/mcu/board-mps2-an386)
  add_test(NAME firmware_qemu_mps2-an386_with_the_sensor_ring_full_at_start
           COMMAND firmware_qemu_runner --machine mps2-an386 --board mps2-an386
                   --elf ${dir}/suitkf-mps2-an386.elf --scalar float
                   --data ${PROJECT_SOURCE_DIR}/data/suit/qmt_fullbody_16imu_100hz.csv
                   --frames 30 --first-row 1000 --work ${CMAKE_CURRENT_BINARY_DIR}
                   --timeout-s 40 --host-delay-ms 3000)
  set_tests_properties(firmware_qemu_mps2-an386_with_the_sensor_ring_full_at_start PROPERTIES
                       LABELS "qemu" FIXTURES_REQUIRED firmware_image_mps2-an386 TIMEOUT 60)
endif()
