# suitkf::linux_can: a hal::CanPort over SocketCAN CAN_RAW. Socket creation is behind
# CanSocketFactory so that tests on a kernel without AF_CAN inject a contract peer.
# docs/drivers_linux.md, section "SocketCAN".
add_library(suitkf_linux_can
  src/can_errno.cpp
  src/can_filter.cpp
  src/can_frame_codec.cpp
  src/can_receive_metadata.cpp
  src/kernel_can_socket_factory.cpp
  src/socket_can_port.cpp)
add_library(suitkf::linux_can ALIAS suitkf_linux_can)
target_include_directories(suitkf_linux_can PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(suitkf_linux_can PUBLIC suitkf::hal PRIVATE suitkf::linux_common)
target_compile_features(suitkf_linux_can PUBLIC cxx_std_17)
