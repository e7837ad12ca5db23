# The kernel-guest harness (README.md here): the gadget-side echo peers that /init starts, and
# the smoke test of the guest contract (gadget_env.hpp) itself.
add_executable(guest_peers peers/main.cpp peers/acm_echo.cpp peers/hid_echo.cpp
                           peers/ffs_echo.cpp peers/fd_util.cpp)
target_compile_options(guest_peers PRIVATE -Wall -Wextra)
find_package(Threads REQUIRED)
target_link_libraries(guest_peers PRIVATE Threads::Threads)

if(SUITKF_LINUX_DRIVERS)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(GUEST_LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)
  pkg_check_modules(GUEST_HIDAPI REQUIRED IMPORTED_TARGET hidapi-hidraw)
  # Runs only in the guest: a plain executable, not gtest-discovered on the host.
  add_executable(guest_environment_test guest_environment_test.cpp)
  target_include_directories(guest_environment_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(guest_environment_test PRIVATE GTest::gtest GTest::gtest_main
                                                       PkgConfig::GUEST_LIBUSB PkgConfig::GUEST_HIDAPI)
  suitkf_add_guest_test(NAME guest_environment LABELS guest PROGRAM guest_environment_test
                        ARGS --gtest_color=no TIMEOUT 60)
endif()
