# libFuzzer targets for every wire decoder (tests/fuzz/targets), built with clang++-14 as a
# separate tree by the fixture test fuzz_targets_build, then one bounded run per target.
# 7 targets x 8 s = 56 s of fuzzing, under 30 s of wall time on 2 cores with ctest -j2.
set(SUITKF_FUZZ_TARGETS cobs suit_link_frame suit_link_stream suit_can xsens_can xbus bno08x_rvc)
set(SUITKF_FUZZ_SECONDS 8 CACHE STRING "Seconds each fuzz test runs its target")
set(fuzz_dir ${CMAKE_BINARY_DIR}/fuzz)

find_program(SUITKF_CLANGXX_14 clang++-14)
if(NOT SUITKF_CLANGXX_14)
  add_test(NAME fuzz_toolchain_missing
           COMMAND sh -c "echo 'clang++-14 not found: install clang-14 and libclang-rt-14-dev (scripts/lib.sh PACKAGES) to build the libFuzzer targets' >&2; exit 1")
  set_tests_properties(fuzz_toolchain_missing PROPERTIES LABELS fuzz)
  return()
endif()

add_test(NAME fuzz_targets_build
         COMMAND sh -c "cmake -S '${CMAKE_CURRENT_SOURCE_DIR}/targets' -B '${fuzz_dir}/build' -DCMAKE_CXX_COMPILER='${SUITKF_CLANGXX_14}' -DCMAKE_BUILD_TYPE=None >/dev/null && cmake --build '${fuzz_dir}/build' -j2 && rm -rf '${fuzz_dir}/seeds' && '${fuzz_dir}/build/fuzz_seed_corpora' '${fuzz_dir}/seeds'")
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
