# suitkf view in a real browser (headless Chromium through ChromeDriver): ctest label `browser`.
# Needs Debian's chromium and chromium-driver; fails, with that reason, where they are missing.
if(NOT TARGET suitkf::view OR NOT TARGET suitkf)
  return()
endif()
find_package(Python3 COMPONENTS Interpreter REQUIRED)

add_executable(make_view_test_log make_view_test_log.cpp)
target_link_libraries(make_view_test_log PRIVATE suitkf::log suitkf::bvh)

add_test(NAME view_browser
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/view_browser_test.py
          --suitkf $<TARGET_FILE:suitkf> --make-log $<TARGET_FILE:make_view_test_log>
          --clip ${PROJECT_SOURCE_DIR}/data/mocap/cmu/02_01.bvh
          --out ${CMAKE_CURRENT_BINARY_DIR}/view)
set_tests_properties(view_browser PROPERTIES LABELS browser TIMEOUT 90)

# The server, API and tracks without a browser.
suitkf_add_test(view_server_test SOURCES view_server_test.cpp LIBS suitkf::view LABELS unit)
