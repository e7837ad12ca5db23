# Device-loop tests. Unit tests run the loop on the host with fakes (label unit); the QEMU tests
# build each MCU board image with the cross toolchain and run it in qemu-system-arm on the real
# suit recording, comparing its pose frames with the host build of the same loop (label qemu).
set(SUITKF_BOARDS_INCLUDE ${PROJECT_SOURCE_DIR}/boards/common/include)

add_library(suitkf_firmware_test_support INTERFACE)
target_include_directories(suitkf_firmware_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}
                                                                  ${SUITKF_BOARDS_INCLUDE})
target_link_libraries(suitkf_firmware_test_support INTERFACE suitkf::firmware)

suitkf_add_test(device_loop_test SOURCES device_loop_test.cpp
                LIBS suitkf_firmware_test_support LABELS unit)
suitkf_add_test(xbus_bus_source_test SOURCES xbus_bus_source_test.cpp
                LIBS suitkf_firmware_test_support LABELS unit)

if(SUITKF_HOST_TOOLS)
  add_library(suitkf_firmware_host_run STATIC host_run/suit_stream.cpp)
  target_link_libraries(suitkf_firmware_host_run PUBLIC suitkf_firmware_test_support suitkf::io)
  suitkf_add_test(loop_on_recording_test SOURCES loop_on_recording_test.cpp
                  LIBS suitkf_firmware_host_run LABELS unit)
  include(${CMAKE_CURRENT_SOURCE_DIR}/qemu_tests.cmake OPTIONAL)
endif()
