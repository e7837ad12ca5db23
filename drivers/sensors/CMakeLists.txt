# Header-only wire-format decoders for orientation sensors (Xbus, BNO08x UART-RVC, Xsens CAN)
# and the suit's own CAN protocol. Freestanding C++17; see docs/sensor_protocols.md.
add_library(suitkf_sensors INTERFACE)
add_library(suitkf::sensors ALIAS suitkf_sensors)
target_include_directories(suitkf_sensors INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(suitkf_sensors INTERFACE cxx_std_17)
target_link_libraries(suitkf_sensors INTERFACE suitkf::hal)
