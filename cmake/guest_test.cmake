# suitkf_add_guest_test(NAME <name> LABELS <label>... PROGRAM <target> [ARGS <arg>...]
#                       [TIMEOUT <seconds>] [FILES <absolute host path>...]
#                       [SCRIPT <sh script>] [PROGRAMS <target>...] [NO_GADGET])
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
# For tests of several programs (the Linux board, its CAN nodes and the host logger): PROGRAMS are
# more executable targets, copied with their libraries to /test/<file name>; SCRIPT is a busybox
# sh script that runs instead of PROGRAM (which may then be left out), with ARGS; NO_GADGET makes
# /init load the modules, bring up vcan0 and mount configfs but build no gadget and start no
# peers, so that the program under test can make its own gadget on dummy_udc.0.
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
  cmake_parse_arguments(G "NO_GADGET" "NAME;PROGRAM;TIMEOUT;SCRIPT" "LABELS;ARGS;FILES;PROGRAMS"
                        ${ARGN})
  if(NOT G_NAME OR (NOT G_PROGRAM AND NOT G_SCRIPT))
    message(FATAL_ERROR "suitkf_add_guest_test: NAME and PROGRAM (or SCRIPT) are required")
  endif()
  if(NOT G_TIMEOUT)
    set(G_TIMEOUT 60)
  endif()
  _suitkf_guest_fixture()
  set(file_args)
  foreach(f IN LISTS G_FILES)
    list(APPEND file_args --file ${f})
  endforeach()
  foreach(t IN LISTS G_PROGRAMS)
    list(APPEND file_args --extra $<TARGET_FILE:${t}>)
  endforeach()
  if(G_NO_GADGET)
    list(APPEND file_args --no-gadget)
  endif()
  if(G_SCRIPT)
    set(run ${G_SCRIPT})
  else()
    set(run $<TARGET_FILE:${G_PROGRAM}>)
  endif()
  add_test(NAME ${G_NAME}
           COMMAND ${SUITKF_GUEST_SOURCE_DIR}/run_guest.sh
                   --kernel-dir ${SUITKF_GUEST_BINARY_DIR}/kernel
                   --work ${SUITKF_GUEST_BINARY_DIR}/runs/${G_NAME}
                   --peers $<TARGET_FILE:guest_peers> --timeout ${G_TIMEOUT} ${file_args}
                   -- ${run} ${G_ARGS})
  # The runner stops QEMU at TIMEOUT and says so; ctest's own limit is only a backstop.
  math(EXPR ctest_timeout "${G_TIMEOUT} + 30")
  set_tests_properties(${G_NAME} PROPERTIES LABELS "guest;${G_LABELS}"
                                            FIXTURES_REQUIRED suitkf_guest_kernel
                                            TIMEOUT ${ctest_timeout})
  # Deferred, so that PROGRAM may be defined after this call in the same directory (EVAL: a
  # deferred call would read its variables only when it runs).
  # (PROGRAMS may be defined in a directory processed later; they and the peers are ALL targets.)
  if(G_PROGRAM)
    cmake_language(EVAL CODE "cmake_language(DEFER CALL add_dependencies [[${G_PROGRAM}]] guest_peers)")
  endif()
endfunction()
