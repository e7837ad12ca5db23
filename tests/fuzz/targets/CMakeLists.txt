# The libFuzzer targets of the wire decoders and the host-side file parsers, as their own project so that they build with clang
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
    ${SUITKF_ROOT}/drivers/sensors/include ${SUITKF_ROOT}/tests/support
    ${SUITKF_ROOT}/estimator/include ${SUITKF_ROOT}/firmware/include)
# -O1 and frame pointers: the usual libFuzzer trade between speed and readable stacks.
set(sanitizers -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)

set(SUITKF_FUZZ_TARGETS cobs suit_link_frame suit_link_stream suit_can xsens_can xbus bno08x_rvc
    calibration_record)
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

# The host-side file parsers (host-tools/): their sources compiled here, with the same sanitizers
# and libFuzzer's coverage instrumentation (fuzzer-no-link: the parsers have no main), instead of
# the host tree's g++ libraries. Only the files each parser needs; the estimator and protocol
# headers are header-only, Eigen is the system's.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
set(host_sanitizers -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
set(host_src ${SUITKF_ROOT}/host-tools/src)
add_library(fuzz_host_parsers STATIC
  ${host_src}/bvh/bvh_reader.cpp ${host_src}/bvh/bvh_writer.cpp
  ${host_src}/io/suit_recording.cpp ${host_src}/io/joint_file.cpp
  ${host_src}/log/log_format.cpp ${host_src}/log/log_reader.cpp
  ${host_src}/sim/sensor_model_file.cpp)
target_include_directories(fuzz_host_parsers PUBLIC ${SUITKF_ROOT}/host-tools/include
                           ${SUITKF_ROOT}/estimator/include ${SUITKF_ROOT}/drivers/protocol/include)
target_link_libraries(fuzz_host_parsers PUBLIC Eigen3::Eigen)
target_compile_options(fuzz_host_parsers PRIVATE ${host_sanitizers} -O1 -g -fno-omit-frame-pointer)

set(SUITKF_FUZZ_HOST_TARGETS bvh suit_recording log joint_file sensor_model)
foreach(t ${SUITKF_FUZZ_HOST_TARGETS})
  add_executable(fuzz_${t} ${t}_fuzz.cpp)
  target_link_libraries(fuzz_${t} PRIVATE fuzz_host_parsers)
  target_compile_options(fuzz_${t} PRIVATE ${sanitizers} -O1 -g -fno-omit-frame-pointer -Wall
                         -Wextra)
  target_link_options(fuzz_${t} PRIVATE ${sanitizers})
endforeach()

# Seeds for the parser targets from the writers (format_sensor_model, write_joint_file, bvh::write,
# encode_record); linked with the instrumented parsers, so with the sanitizers but not libFuzzer.
add_executable(fuzz_host_seed_corpora host_seed_corpora.cpp)
target_link_libraries(fuzz_host_seed_corpora PRIVATE fuzz_host_parsers)
target_compile_options(fuzz_host_seed_corpora PRIVATE ${host_sanitizers} -O1 -Wall -Wextra)
target_link_options(fuzz_host_seed_corpora PRIVATE ${host_sanitizers})
