# Device-loop tests. Unit tests run the loop on the host with fakes (label unit); the QEMU tests
# build each MCU board image with the cross toolchain and run it in qemu-system-arm on the real
# suit recording, comparing its pose frames with the host build of the same loop (label qemu).
set(SUITKF_BOARDS_INCLUDE ${PROJECT_SOURCE_DIR}/boards/common/include)

add_library(suitkf_firmware_test_support INTERFACE)
target_include_directories(suitkf_firmware_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}
                                                                  ${SUITKF_BOARDS_INCLUDE})
target_link_libraries(suitkf_firmware_test_support INTERFACE suitkf::firmware)

# With the Linux board's file store, the real one (a plain file, portable).
suitkf_add_test(device_loop_test SOURCES device_loop_test.cpp
                ${PROJECT_SOURCE_DIR}/boards/linux/src/file_config_store.cpp
                LIBS suitkf_firmware_test_support LABELS unit)
target_include_directories(device_loop_test PRIVATE ${PROJECT_SOURCE_DIR}/boards/linux/include)
suitkf_add_test(calibration_record_test SOURCES calibration_record_test.cpp
                LIBS suitkf_firmware_test_support LABELS unit)
# The stm32f405's configuration sector driver on the host, against a model of the flash interface
# (QEMU does not model it): the register accesses go to the test through cortex_m.hpp's host seam.
suitkf_add_test(stm32_flash_store_test SOURCES stm32_flash_store_test.cpp
                ${PROJECT_SOURCE_DIR}/boards/stm32f405/flash_store.cpp
                LIBS suitkf_firmware_test_support LABELS unit)
target_include_directories(stm32_flash_store_test PRIVATE ${PROJECT_SOURCE_DIR}/boards/stm32f405)
suitkf_add_test(xbus_bus_source_test SOURCES xbus_bus_source_test.cpp
                LIBS suitkf_firmware_test_support LABELS unit)
# The MPS2 sensor UART driver on the host, against a model of QEMU's CMSDK UART (the register
# accesses go to the test through cortex_m.hpp's host seam).
suitkf_add_test(cmsdk_uart_test SOURCES cmsdk_uart_test.cpp
                ${PROJECT_SOURCE_DIR}/boards/common/src/cmsdk_uart.cpp
                ${PROJECT_SOURCE_DIR}/boards/common/src/systick_clock.cpp
                LIBS suitkf_firmware_test_support LABELS unit)

if(SUITKF_HOST_TOOLS)
  add_library(suitkf_firmware_host_run STATIC host_run/suit_stream.cpp)
  target_link_libraries(suitkf_firmware_host_run PUBLIC suitkf_firmware_test_support suitkf::io)
  suitkf_add_test(loop_on_recording_test SOURCES loop_on_recording_test.cpp
                  LIBS suitkf_firmware_host_run LABELS unit)
  include(${CMAKE_CURRENT_SOURCE_DIR}/qemu_tests.cmake OPTIONAL)
endif()

# suitkf flash (its command lines and image checks; no chip can be flashed here) and suitkf bench
# firmware (instruction counts in QEMU, positive and the same in two runs).
if(SUITKF_HOST_TOOLS AND TARGET suitkf)
  suitkf_add_test(flash_cli_test SOURCES flash_cli_test.cpp LIBS LABELS unit)
  target_compile_definitions(flash_cli_test PRIVATE SUITKF_CLI="$<TARGET_FILE:suitkf>")
  add_dependencies(flash_cli_test suitkf)
  find_program(SUITKF_QEMU_ARM qemu-system-arm)
  find_program(SUITKF_ARM_GXX arm-none-eabi-g++)
  if(SUITKF_QEMU_ARM AND SUITKF_ARM_GXX)
    add_test(NAME bench_firmware_counts_are_positive_and_reproducible
             COMMAND ${CMAKE_COMMAND} -DSUITKF=$<TARGET_FILE:suitkf> -DFRAMES=100
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_firmware_reproducible.cmake)
    # The bench builds the board images in the QEMU tests' trees: after their fixtures, so that
    # two builds never run in one tree at once.
    set_tests_properties(bench_firmware_counts_are_positive_and_reproducible PROPERTIES
                         LABELS "qemu" TIMEOUT 900 RESOURCE_LOCK suitkf_mcu_bench
                         FIXTURES_REQUIRED "firmware_image_mps2-an386;firmware_image_mps2-an385")
    # The real stm32f405 image (the QEMU test's build) through the flash checks.
    add_test(NAME flash_dry_run_accepts_the_stm32f405_image
             COMMAND $<TARGET_FILE:suitkf> flash --board stm32f405 --dry-run
                     --image ${CMAKE_BINARY_DIR}/mcu/board-stm32f405/suitkf-stm32f405.bin)
    set_tests_properties(flash_dry_run_accepts_the_stm32f405_image PROPERTIES
                         LABELS "qemu;mcu" FIXTURES_REQUIRED firmware_image_stm32f405
                         PASS_REGULAR_EXPRESSION "RAM [0-9]+ of 131072 bytes \\(STM32F405RG\\); vector table ok\nopenocd -f interface/stlink.cfg -f target/stm32f4x.cfg -c 'program [^ ]+/suitkf-stm32f405.bin verify reset exit 0x08000000'")
  endif()
endif()
