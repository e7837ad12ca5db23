# Tests of the Linux transports: in-process (umockdev, the CAN contract peer) with gtest, and in
# the QEMU kernel guest (suitkf_add_guest_test, tests/guest/README.md).
find_package(PkgConfig REQUIRED)
pkg_check_modules(UMOCKDEV REQUIRED IMPORTED_TARGET umockdev-1.0)

# Links umockdev's preload library into a test binary so that it needs no LD_PRELOAD wrapper.
function(suitkf_link_umockdev target)
  target_link_libraries(${target} PRIVATE PkgConfig::UMOCKDEV)
  target_link_options(${target} PRIVATE "LINKER:--push-state,--no-as-needed"
                      "LINKER:-lumockdev-preload" "LINKER:--pop-state")
endfunction()

foreach(transport can serial usb hid tcp)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${transport}/CMakeLists.txt)
    add_subdirectory(${transport})
  endif()
endforeach()
