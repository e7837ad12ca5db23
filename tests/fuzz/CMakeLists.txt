# libFuzzer targets for every wire decoder and host-side file parser (tests/fuzz/targets), built
# with clang++-14 as a separate tree by the fixture test fuzz_targets_build, then one bounded run
# per target. 8 decoders x 8 s + 5 parsers x 6 s = 94 s of fuzzing, about 60 s of wall time on
# 2 cores with ctest -j2.
set(SUITKF_FUZZ_TARGETS cobs suit_link_frame suit_link_stream suit_can xsens_can xbus bno08x_rvc
    calibration_record)
set(SUITKF_FUZZ_SECONDS 8 CACHE STRING "Seconds each fuzz test runs a wire-decoder target")
# The parsers of host-tools/, each with its longest input (a few frames of a CMU clip need 8 KiB)
# and the committed seeds of tests/fuzz/corpus/<target>/ (the log has none: a binary format).
set(SUITKF_FUZZ_HOST_TARGETS bvh suit_recording log joint_file sensor_model)
set(SUITKF_FUZZ_HOST_SECONDS 6 CACHE STRING "Seconds each fuzz test runs a host-parser target")
set(fuzz_max_len_bvh 8192)
set(fuzz_max_len_suit_recording 4096)
set(fuzz_max_len_log 4096)
set(fuzz_max_len_joint_file 4096)
set(fuzz_max_len_sensor_model 2048)
set(fuzz_dir ${CMAKE_BINARY_DIR}/fuzz)

find_program(SUITKF_CLANGXX_14 clang++-14)
if(NOT SUITKF_CLANGXX_14)
  add_test(NAME fuzz_toolchain_missing
           COMMAND sh -c "echo 'clang++-14 not found: install clang-14 and libclang-rt-14-dev (scripts/lib.sh PACKAGES) to build the libFuzzer targets' >&2; exit 1")
  set_tests_properties(fuzz_toolchain_missing PROPERTIES LABELS fuzz)
  return()
endif()

add_test(NAME fuzz_targets_build
         COMMAND sh -c "cmake -S '${CMAKE_CURRENT_SOURCE_DIR}/targets' -B '${fuzz_dir}/build' -DCMAKE_CXX_COMPILER='${SUITKF_CLANGXX_14}' -DCMAKE_BUILD_TYPE=None >/dev/null && cmake --build '${fuzz_dir}/build' -j2 && rm -rf '${fuzz_dir}/seeds' && '${fuzz_dir}/build/fuzz_seed_corpora' '${fuzz_dir}/seeds' && '${fuzz_dir}/build/fuzz_host_seed_corpora' '${fuzz_dir}/seeds'")
set_tests_properties(fuzz_targets_build PROPERTIES LABELS fuzz FIXTURES_SETUP fuzz_targets
                     TIMEOUT 600)

foreach(t ${SUITKF_FUZZ_TARGETS})
  add_test(NAME fuzz_${t}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh ${fuzz_dir}/build/fuzz_${t}
                   ${fuzz_dir}/corpus/${t} ${fuzz_dir}/seeds/${t} ${fuzz_dir}/artifacts
                   ${SUITKF_FUZZ_SECONDS})
  set_tests_properties(fuzz_${t} PROPERTIES LABELS fuzz FIXTURES_REQUIRED fuzz_targets
                       TIMEOUT 120)
endforeach()

foreach(t ${SUITKF_FUZZ_HOST_TARGETS})
  add_test(NAME fuzz_${t}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh ${fuzz_dir}/build/fuzz_${t}
                   ${fuzz_dir}/corpus/${t} ${fuzz_dir}/seeds/${t} ${fuzz_dir}/artifacts
                   ${SUITKF_FUZZ_HOST_SECONDS} ${fuzz_max_len_${t}}
                   ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
  set_tests_properties(fuzz_${t} PROPERTIES LABELS fuzz FIXTURES_REQUIRED fuzz_targets
                       TIMEOUT 120)
endforeach()
