find_package(GTest REQUIRED)
include(GoogleTest)

if(SUITKF_SANITIZE)
  # The sanitizer tree (build/sanitize) runs, under ASan and UBSan, the suites of everything that
  # takes outside input or manages memory by hand: the wire decoders, the parsers, the log, the
  # transports, the logger, the device loop and the filter's fault tests, all labelled sanitize.
  # The numerical suites run in the host tree only: all of them again with sanitizers would not
  # fit scripts/test's time on two cores (docs/testing.md). Build: --target sanitize_tests.
  set(SUITKF_SANITIZE_TESTS
      protocol_test sensors_test log_test log_export_test link_session_test bvh_test
      suit_recording_test joint_file_test sensor_model_test sim_sensor_model_test tcp_stream_test
      can_test serial_umockdev_test usb_bulk_umockdev_test hid_umockdev_test device_loop_test
      xbus_bus_source_test filter_faults_test view_server_test xbus_source_faults_test
      calibration_record_test stm32_flash_store_test)
  add_custom_target(sanitize_tests)
  # Tests that drive other programs (QEMU images, the kernel guest, the browser, the fuzzers,
  # the MCU builds) are add_test() calls: they run in the host tree, so here they do nothing.
  function(add_test)
  endfunction()
  function(set_tests_properties)
  endfunction()
endif()

# suitkf_add_test(NAME SOURCES a.cpp b.cpp LIBS x y LABELS unit [SERIAL])
# SERIAL: ctest runs it alone, for tests of real-time processes whose frames depend on the
# machine keeping up (say why where it is used).
function(suitkf_add_test name)
  cmake_parse_arguments(T "SERIAL" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE SUITKF_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  if(SUITKF_SANITIZE)
    if(NOT name IN_LIST SUITKF_SANITIZE_TESTS)
      set_target_properties(${name} PROPERTIES EXCLUDE_FROM_ALL TRUE)
      return()
    endif()
    add_dependencies(sanitize_tests ${name})
    set(T_LABELS sanitize)
  endif()
  set(serial FALSE)
  if(T_SERIAL)
    set(serial TRUE)
  endif()
  set(environment "")
  if(SUITKF_SANITIZE)
    set(environment "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/sanitize/lsan.supp")
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS "${T_LABELS}" RUN_SERIAL ${serial}
                       ENVIRONMENT "${environment}" DISCOVERY_TIMEOUT 60)
endfunction()

include(${PROJECT_SOURCE_DIR}/cmake/guest_test.cmake)

add_subdirectory(estimator)
add_subdirectory(drivers)
if(SUITKF_HOST_TOOLS)
  add_subdirectory(host-tools)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/guest/CMakeLists.txt)
  add_subdirectory(guest)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/firmware/CMakeLists.txt)
  add_subdirectory(firmware)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/browser/CMakeLists.txt)
  add_subdirectory(browser)
endif()
if(SUITKF_LINUX_DRIVERS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/hil/CMakeLists.txt)
  add_subdirectory(hil)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sim/CMakeLists.txt)
  add_subdirectory(sim)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/reliability/CMakeLists.txt)
  add_subdirectory(reliability)
endif()
