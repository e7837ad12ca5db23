# suitkf_add_guest_test(NAME <name> LABELS <label>... PROGRAM <target> [ARGS <arg>...]
#                       [TIMEOUT <seconds>] [FILES <absolute host path>...])
#
# Registers a ctest test that boots the QEMU x86_64 guest (Debian's own kernel, a small busybox
# initramfs; tests/guest/README.md), in which /init loads the CAN and USB gadget modules, brings
# up vcan0, builds the configfs gadget of tests/guest/gadget_env.hpp and starts its echo peers,
# then runs <target>'s binary as root with ARGS. The test passes iff that program exits 0.
# Where the guest cannot start (no qemu-system-x86_64, no kernel package) the test FAILS and says
# why: it never passes silently.
#
# TIMEOUT (default 60) bounds the boot plus the program; FILES are copied into the guest at the
# same absolute paths (data files a test opens). Every guest test also gets the label "guest"
# (so `ctest -LE guest` leaves the slow ones out) and requires the fixture guest_kernel_fetch,
# which fetches and unpacks the kernel once per build tree. Building <target> builds the
# gadget-side peers too.
#
# Implementation: tests/guest/ (owned by the guest harness).
set(SUITKF_GUEST_SOURCE_DIR ${CMAKE_CURRENT_LIST_DIR}/../tests/guest)
get_filename_component(SUITKF_GUEST_SOURCE_DIR ${SUITKF_GUEST_SOURCE_DIR} ABSOLUTE)
set(SUITKF_GUEST_BINARY_DIR ${CMAKE_BINARY_DIR}/guest)

# The fixture that every guest test requires: defined once, by whichever call comes first.
function(_suitkf_guest_fixture)
  get_property(defined GLOBAL PROPERTY SUITKF_GUEST_FIXTURE_DEFINED)
  if(defined)
    return()
  endif()
  set_property(GLOBAL PROPERTY SUITKF_GUEST_FIXTURE_DEFINED TRUE)
  add_test(NAME guest_kernel_fetch COMMAND ${SUITKF_GUEST_SOURCE_DIR}/fetch_kernel.sh
                                           ${SUITKF_GUEST_BINARY_DIR})
  # A first download is 70 MB; later runs only check the version.
  set_tests_properties(guest_kernel_fetch PROPERTIES FIXTURES_SETUP suitkf_guest_kernel
                                                     LABELS "guest" TIMEOUT 600)
endfunction()

function(suitkf_add_guest_test)
  cmake_parse_arguments(G "" "NAME;PROGRAM;TIMEOUT" "LABELS;ARGS;FILES" ${ARGN})
  if(NOT G_NAME OR NOT G_PROGRAM)
    message(FATAL_ERROR "suitkf_add_guest_test: NAME and PROGRAM are required")
  endif()
  if(NOT G_TIMEOUT)
    set(G_TIMEOUT 60)
  endif()
  _suitkf_guest_fixture()
  set(file_args)
  foreach(f IN LISTS G_FILES)
    list(APPEND file_args --file ${f})
  endforeach()
  add_test(NAME ${G_NAME}
           COMMAND ${SUITKF_GUEST_SOURCE_DIR}/run_guest.sh
                   --kernel-dir ${SUITKF_GUEST_BINARY_DIR}/kernel
                   --work ${SUITKF_GUEST_BINARY_DIR}/runs/${G_NAME}
                   --peers $<TARGET_FILE:guest_peers> --timeout ${G_TIMEOUT} ${file_args}
                   -- $<TARGET_FILE:${G_PROGRAM}> ${G_ARGS})
  # The runner stops QEMU at TIMEOUT and says so; ctest's own limit is only a backstop.
  math(EXPR ctest_timeout "${G_TIMEOUT} + 30")
  set_tests_properties(${G_NAME} PROPERTIES LABELS "guest;${G_LABELS}"
                                            FIXTURES_REQUIRED suitkf_guest_kernel
                                            TIMEOUT ${ctest_timeout})
  # Deferred, so that PROGRAM may be defined after this call in the same directory (EVAL: a
  # deferred call would read its variables only when it runs).
  cmake_language(EVAL CODE "cmake_language(DEFER CALL add_dependencies [[${G_PROGRAM}]] guest_peers)")
endfunction()
