# boards/linux: the suit controller's firmware as a Linux process (suitkf-linux-board), and the
# suit's CAN nodes played from a recording (suitkf-can-nodes). Part of the host build, over the
# Linux transports (docs/firmware.md, "The Linux board").
add_library(suitkf_linux_board STATIC
  src/acm_link.cpp
  src/board_host.cpp
  src/board_options.cpp
  src/board_sensors.cpp
  src/can_sync_source.cpp
  src/configfs_gadget.cpp
  src/fd_io.cpp
  src/file_config_store.cpp
  src/ffs_descriptors.cpp
  src/ffs_link.cpp
  src/gadget_link.cpp
  src/hid_link.cpp
  src/host_link_selector.cpp
  src/link_queues.cpp
  src/monotonic_clock.cpp
  src/tcp_host_link.cpp)
add_library(suitkf::linux_board ALIAS suitkf_linux_board)
target_include_directories(suitkf_linux_board PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                                     ${PROJECT_SOURCE_DIR}/boards/common/include
                                              PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
find_package(Threads REQUIRED)
target_link_libraries(suitkf_linux_board PUBLIC suitkf::firmware suitkf::linux_can suitkf::linux_tcp
                                                suitkf::linux_serial Threads::Threads)
target_compile_options(suitkf_linux_board PRIVATE -Wall -Wextra)

add_executable(suitkf-linux-board src/main.cpp)
target_link_libraries(suitkf-linux-board PRIVATE suitkf::linux_board)
target_compile_options(suitkf-linux-board PRIVATE -Wall -Wextra)

if(TARGET suitkf::io)
  add_executable(suitkf-can-nodes nodes/main.cpp nodes/recording_nodes.cpp)
  target_link_libraries(suitkf-can-nodes PRIVATE suitkf::linux_board suitkf::io)
  target_compile_options(suitkf-can-nodes PRIVATE -Wall -Wextra)
endif()
