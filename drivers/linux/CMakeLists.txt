# The Linux transports (docs/drivers_linux.md): SocketCAN, libserialport, libusb, hidapi-hidraw.
# Used by the Linux suit controller (boards/linux) and the host tools. One folder per transport,
# each a library suitkf::linux_<name> over suitkf::hal.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)
pkg_check_modules(HIDAPI REQUIRED IMPORTED_TARGET hidapi-hidraw)
pkg_check_modules(LIBSERIALPORT REQUIRED IMPORTED_TARGET libserialport)

add_subdirectory(common)
foreach(transport can serial usb hid tcp)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${transport}/CMakeLists.txt)
    add_subdirectory(${transport})
  endif()
endforeach()
