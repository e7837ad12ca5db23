# suitkf::linux_usb: a vendor-class bulk device over libusb as a hal::BytePort
# (docs/drivers_linux.md, "USB vendor bulk (libusb)").
add_library(suitkf_linux_usb src/usb_status.cpp src/usb_vendor_interface.cpp src/usb_strings.cpp
                             src/usb_enumerate.cpp src/usb_bulk_device.cpp)
add_library(suitkf::linux_usb ALIAS suitkf_linux_usb)
target_include_directories(suitkf_linux_usb PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(suitkf_linux_usb PUBLIC suitkf::hal PkgConfig::LIBUSB)
target_compile_features(suitkf_linux_usb PUBLIC cxx_std_17)
