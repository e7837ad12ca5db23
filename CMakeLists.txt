cmake_minimum_required(VERSION 3.20)
project(suitkf VERSION 0.1.0 LANGUAGES C CXX)

# A board image from the repository root (cmake --preset mps2-an386, CMakePresets.json): a cross
# build of boards/ alone, without Eigen's package lookup, the host tools or the tests. Without
# SUITKF_BOARD (every host build) nothing here changes.
if(SUITKF_BOARD)
  add_subdirectory(boards)
  return()
endif()

# The estimator is C++17 so that it builds with every embedded toolchain we target.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(SUITKF_HOST_TOOLS "Build the host tools (suitkf CLI)" ON)
option(SUITKF_TESTS "Build the tests" ON)
# A second tree for the in-process tests under AddressSanitizer and UndefinedBehaviorSanitizer
# (ctest label sanitize; scripts/test builds it as build/sanitize).
option(SUITKF_SANITIZE "Build with ASan and UBSan; register only the in-process tests" OFF)
if(SUITKF_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  option(SUITKF_LINUX_DRIVERS "Build the Linux transports (libusb, hidapi, libserialport, SocketCAN)" ON)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_subdirectory(hal)
add_subdirectory(estimator)
add_subdirectory(drivers/protocol)
add_subdirectory(drivers/sensors)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/firmware/CMakeLists.txt)
  add_subdirectory(firmware)
endif()
if(SUITKF_LINUX_DRIVERS)
  add_subdirectory(drivers/linux)
endif()
if(SUITKF_HOST_TOOLS)
  add_subdirectory(host-tools)
endif()
if(SUITKF_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SUITKF_LINUX_DRIVERS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/boards/linux/CMakeLists.txt)
  add_subdirectory(boards/linux)
endif()
