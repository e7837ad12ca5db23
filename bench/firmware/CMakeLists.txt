# The firmware benchmark images (bench_image.cpp), a cross project of their own like boards/:
#   cmake -S bench/firmware -B build/mcu/bench-cortex-m4f --toolchain cmake/toolchains/cortex-m4f.cmake
#   cmake -S bench/firmware -B build/mcu/bench-cortex-m3  --toolchain cmake/toolchains/cortex-m3.cmake
# (`suitkf bench firmware` does both.) The Cortex-M4F build makes suitkf-bench-float.elf (our
# filter, float, as on mps2-an386) and suitkf-bench-dense.elf (the plain dense baseline of
# host-tools/src/bench, float); the Cortex-M3 build makes suitkf-bench-fixed.elf (Fixed32, as on
# mps2-an385). They link like the board images: the boards' startup and MPS2 memory map, the heap
# trap, -O2. The TCG plugin that counts their instructions is host code: plugin/ (host.cmake).
cmake_minimum_required(VERSION 3.20)
project(suitkf_bench_firmware LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(SUITKF_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../..)
include(${SUITKF_ROOT}/cmake/mcu_image.cmake)

set(boards ${SUITKF_ROOT}/boards)
add_library(bench_common INTERFACE)
target_include_directories(bench_common INTERFACE
  ${CMAKE_CURRENT_SOURCE_DIR}/include ${boards}/common/include ${SUITKF_ROOT}/firmware/include
  ${SUITKF_ROOT}/estimator/include ${SUITKF_ROOT}/hal/include ${SUITKF_ROOT}/drivers/protocol/include
  ${SUITKF_ROOT}/host-tools/src
  /usr/include/eigen3)
# As the board images (boards/CMakeLists.txt): EIGEN_NO_MALLOC, NDEBUG, -O2.
target_compile_definitions(bench_common INTERFACE EIGEN_NO_MALLOC NDEBUG)
target_compile_options(bench_common INTERFACE -O2 -Wall -Wextra -Werror=return-type)

# name; scalar; filter; board whose linker script (memory map) the image uses
if(CMAKE_CXX_FLAGS MATCHES "fpv4-sp-d16")
  set(images "float|float|ours|mps2-an386" "dense|float|dense|mps2-an386")
else()
  set(images "fixed|fixed|ours|mps2-an385")
endif()
foreach(entry IN LISTS images)
  string(REPLACE "|" ";" cfg "${entry}")
  list(GET cfg 0 name)
  list(GET cfg 1 scalar)
  list(GET cfg 2 filter)
  list(GET cfg 3 board)
  set(image suitkf-bench-${name})
  set(sources bench_image.cpp ${boards}/common/src/startup.cpp)
  if(filter STREQUAL "dense")
    list(APPEND sources ${SUITKF_ROOT}/host-tools/src/bench/dense_baseline.cpp)
  endif()
  add_executable(${image} ${sources})
  target_link_libraries(${image} PRIVATE bench_common)
  target_compile_definitions(${image} PRIVATE SUITKF_BENCH_SCALAR_${scalar}
                             SUITKF_BENCH_FILTER_${filter})
  suitkf_mcu_image(${image} LINKER_SCRIPT ${boards}/${board}/linker.ld
                   SEARCH_DIRS ${boards}/common)
endforeach()
