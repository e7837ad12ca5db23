add_library(suitkf_logger link_session.cpp suit_logger.cpp transport.cpp transport_tcp.cpp
            transport_devices.cpp)
add_library(suitkf::logger ALIAS suitkf_logger)
target_include_directories(suitkf_logger PUBLIC ${PROJECT_SOURCE_DIR}/host-tools/include)
target_link_libraries(suitkf_logger PUBLIC suitkf::log suitkf::hal suitkf::protocol
                      PRIVATE suitkf::linux_tcp suitkf::linux_usb suitkf::linux_hid
                              suitkf::linux_serial)
