# In-process tests of suitkf::linux_usb against a umockdev-emulated device (libusb's real Linux
# backend), and the program that runs the same transport inside the QEMU kernel guest.
suitkf_add_test(usb_bulk_umockdev_test
  SOURCES usb_bulk_umockdev_test.cpp umockdev_vendor_bulk_device.cpp
  LIBS suitkf::linux_usb
  LABELS usb)
suitkf_link_umockdev(usb_bulk_umockdev_test)

# Runs inside the guest against dummy_hcd and the FunctionFS echo gadget (tests/guest).
add_executable(usb_guest_test usb_guest_test.cpp)
target_link_libraries(usb_guest_test PRIVATE suitkf::linux_usb GTest::gtest_main)
target_include_directories(usb_guest_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/guest)
suitkf_add_guest_test(NAME usb_guest LABELS usb PROGRAM usb_guest_test ARGS --gtest_color=no
                      TIMEOUT 120)
