# In-process tests of suitkf::linux_can: against the CAN_RAW contract peer (this machine's
# kernel has no AF_CAN), the control-message parsing, and a real vcan0 where there is one; and
# the program that runs the port inside the QEMU kernel guest against a real vcan0.
suitkf_add_test(can_test
  SOURCES can_raw_contract_test.cpp can_raw_contract_peer.cpp can_receive_metadata_test.cpp
          can_frame_codec_test.cpp socket_can_vcan_test.cpp
  LIBS suitkf::linux_can
  LABELS can)

# Runs inside the guest, where vcan0 is up with nobody else on it (tests/guest).
add_executable(can_guest_test can_guest_test.cpp)
target_link_libraries(can_guest_test PRIVATE suitkf::linux_can GTest::gtest_main)
target_include_directories(can_guest_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/guest)
suitkf_add_guest_test(NAME can_guest LABELS can PROGRAM can_guest_test)
