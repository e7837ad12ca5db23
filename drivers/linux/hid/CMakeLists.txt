# suitkf::linux_hid: a HID device through hidapi's hidraw backend as a hal::BytePort, with
# feature reports (docs/drivers_linux.md, "HID (hidapi, hidraw)").
add_library(suitkf_linux_hid src/hid_status.cpp src/hid_enumerate.cpp src/hid_device.cpp)
add_library(suitkf::linux_hid ALIAS suitkf_linux_hid)
target_include_directories(suitkf_linux_hid PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(suitkf_linux_hid PUBLIC suitkf::hal PkgConfig::HIDAPI)
target_compile_features(suitkf_linux_hid PUBLIC cxx_std_17)
