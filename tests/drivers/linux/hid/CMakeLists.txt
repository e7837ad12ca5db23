# In-process tests of suitkf::linux_hid against hidraw nodes emulated with umockdev (hidapi's
# real hidraw backend), and the program that runs the same transport inside the QEMU guest.
suitkf_add_test(hid_umockdev_test
  SOURCES hid_umockdev_test.cpp umockdev_hid_device.cpp
  LIBS suitkf::linux_hid
  LABELS hid)
suitkf_link_umockdev(hid_umockdev_test)

# Runs inside the guest against dummy_hcd and the f_hid echo gadget (tests/guest).
add_executable(hid_guest_test hid_guest_test.cpp)
target_link_libraries(hid_guest_test PRIVATE suitkf::linux_hid GTest::gtest_main)
target_include_directories(hid_guest_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/guest)
suitkf_add_guest_test(NAME hid_guest LABELS hid PROGRAM hid_guest_test ARGS --gtest_color=no
                      TIMEOUT 120)
