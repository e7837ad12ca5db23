find_package(GTest REQUIRED)
include(GoogleTest)

# suitkf_add_test(NAME SOURCES a.cpp b.cpp LIBS x y LABELS unit)
function(suitkf_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE SUITKF_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  gtest_discover_tests(${name} PROPERTIES LABELS "${T_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

include(${PROJECT_SOURCE_DIR}/cmake/guest_test.cmake)

add_subdirectory(estimator)
add_subdirectory(drivers)
if(SUITKF_HOST_TOOLS)
  add_subdirectory(host-tools)
endif()
