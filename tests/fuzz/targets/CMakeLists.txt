# The libFuzzer targets of the wire decoders, as their own project so that they build with clang
# while the host tree keeps g++. Configured and built by the ctest test fuzz_targets_build
# (tests/fuzz/CMakeLists.txt); docs/testing.md, "Fuzzing", says how to run one by hand.
cmake_minimum_required(VERSION 3.20)
project(suitkf_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "libFuzzer needs clang: configure with -DCMAKE_CXX_COMPILER=clang++-14")
endif()
set(SUITKF_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../../..)
set(decoder_includes ${SUITKF_ROOT}/hal/include ${SUITKF_ROOT}/drivers/protocol/include
    ${SUITKF_ROOT}/drivers/sensors/include)
# -O1 and frame pointers: the usual libFuzzer trade between speed and readable stacks.
set(sanitizers -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)

set(SUITKF_FUZZ_TARGETS cobs suit_link_frame suit_link_stream suit_can xsens_can xbus bno08x_rvc)
foreach(t ${SUITKF_FUZZ_TARGETS})
  add_executable(fuzz_${t} ${t}_fuzz.cpp)
  target_include_directories(fuzz_${t} PRIVATE ${decoder_includes})
  target_compile_options(fuzz_${t} PRIVATE ${sanitizers} -O1 -g -fno-omit-frame-pointer -Wall
                         -Wextra)
  target_link_options(fuzz_${t} PRIVATE ${sanitizers})
endforeach()

add_executable(fuzz_seed_corpora seed_corpora.cpp)
target_include_directories(fuzz_seed_corpora PRIVATE ${decoder_includes})
target_compile_options(fuzz_seed_corpora PRIVATE -O1 -Wall -Wextra)
