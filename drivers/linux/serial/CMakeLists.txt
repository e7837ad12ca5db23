# suitkf::linux_serial: a hal::BytePort over libserialport (USB CDC-ACM ports and native UARTs).
# docs/drivers_linux.md, section "Serial (libserialport)".
add_library(suitkf_linux_serial
  src/serial_errno.cpp
  src/serial_port_list.cpp
  src/serial_port_match.cpp
  src/serial_port.cpp)
add_library(suitkf::linux_serial ALIAS suitkf_linux_serial)
target_include_directories(suitkf_linux_serial PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(suitkf_linux_serial PUBLIC suitkf::hal PRIVATE PkgConfig::LIBSERIALPORT suitkf::linux_common)
target_compile_features(suitkf_linux_serial PUBLIC cxx_std_17)
