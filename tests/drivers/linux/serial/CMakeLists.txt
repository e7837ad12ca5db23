# In-process tests of suitkf::linux_serial against a umockdev-emulated CDC-ACM tty (libserialport
# runs unchanged on a pty; the modem-control ioctls a pty lacks are emulated), and the program
# that runs the same transport inside the QEMU kernel guest against real cdc-acm and a 16550.
suitkf_add_test(serial_umockdev_test
  SOURCES serial_umockdev_test.cpp umockdev_cdc_acm_device.cpp
  LIBS suitkf::linux_serial
  LABELS serial)
suitkf_link_umockdev(serial_umockdev_test)

# Runs inside the guest: /dev/ttyACM0 (dummy_hcd + the acm echo gadget) and /dev/ttyS1.
add_executable(serial_guest_test serial_guest_test.cpp)
target_link_libraries(serial_guest_test PRIVATE suitkf::linux_serial GTest::gtest_main)
target_include_directories(serial_guest_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/guest)
suitkf_add_guest_test(NAME serial_guest LABELS serial PROGRAM serial_guest_test)
