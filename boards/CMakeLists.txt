# The MCU board images, a project of its own built with a cross toolchain file:
#   cmake -S boards -B build/mps2-an386 --toolchain cmake/toolchains/cortex-m4f.cmake \
#         -DSUITKF_BOARD=mps2-an386        (or: cmake --preset mps2-an386)
# SUITKF_BOARD: mps2-an386 (Cortex-M4F, float), mps2-an385 (Cortex-M3, fixed point),
# stm32f405 (Cortex-M4F, float; QEMU netduinoplus2). SUITKF_SEMIHOSTING (default ON) builds the
# images the QEMU tests run: they end through semihosting when their sensor input ends.
cmake_minimum_required(VERSION 3.20)
project(suitkf_boards LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(SUITKF_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/..)
include(${SUITKF_ROOT}/cmake/mcu_image.cmake)

set(SUITKF_BOARD mps2-an386 CACHE STRING "Board: mps2-an386, mps2-an385 or stm32f405")
option(SUITKF_SEMIHOSTING "End the run through semihosting when the sensor input ends (QEMU)" ON)

set(common ${CMAKE_CURRENT_SOURCE_DIR}/common)
add_library(board_common OBJECT ${common}/src/startup.cpp ${common}/src/systick_clock.cpp)
target_include_directories(board_common PUBLIC
  ${common}/include ${SUITKF_ROOT}/firmware/include ${SUITKF_ROOT}/estimator/include
  ${SUITKF_ROOT}/hal/include ${SUITKF_ROOT}/drivers/protocol/include
  ${SUITKF_ROOT}/drivers/sensors/include /usr/include/eigen3)
# EIGEN_NO_MALLOC and NDEBUG as for the estimator's MCU check (tests/estimator/mcu).
target_compile_definitions(board_common PUBLIC EIGEN_NO_MALLOC NDEBUG
                           $<$<BOOL:${SUITKF_SEMIHOSTING}>:SUITKF_SEMIHOSTING>)
target_compile_options(board_common PUBLIC -O2 -Wall -Wextra -Werror=return-type)

set(board_dir ${CMAKE_CURRENT_SOURCE_DIR}/${SUITKF_BOARD})
if(SUITKF_BOARD MATCHES "^mps2-an38[56]$")
  set(board_sources ${board_dir}/board.cpp ${common}/src/mps2_board.cpp ${common}/src/cmsdk_uart.cpp)
elseif(SUITKF_BOARD STREQUAL "stm32f405")
  set(board_sources ${board_dir}/board.cpp ${board_dir}/stm32_usart.cpp ${board_dir}/rcc.cpp
                    ${board_dir}/flash_store.cpp)
  # The CAN and USB drivers are compiled (and must stay compilable) but not linked: QEMU cannot
  # run them.
  add_library(stm32_bxcan OBJECT ${board_dir}/bxcan.cpp ${board_dir}/usb_otg_fs.cpp)
  target_link_libraries(stm32_bxcan PRIVATE board_common)
else()
  message(FATAL_ERROR "unknown SUITKF_BOARD '${SUITKF_BOARD}'")
endif()

set(image suitkf-${SUITKF_BOARD})
add_executable(${image} ${board_sources} $<TARGET_OBJECTS:board_common>)
target_link_libraries(${image} PRIVATE board_common)
suitkf_mcu_image(${image} LINKER_SCRIPT ${board_dir}/linker.ld SEARCH_DIRS ${common})
