# suitkf_add_guest_test(NAME <name> LABELS <label>... PROGRAM <target> [ARGS <arg>...]
#                       [TIMEOUT <seconds>])
#
# Registers a ctest test that boots the QEMU x86_64 guest (Debian's own kernel, a small busybox
# initramfs; tests/guest/README.md), in which /init loads the CAN and USB gadget modules, brings
# up vcan0, builds the configfs gadget of tests/guest/gadget_env.hpp and starts its echo peers,
# then runs <target>'s binary as root with ARGS. The test passes iff that program exits 0.
# Where the guest cannot start (no qemu-system-x86_64, no kernel package) the test FAILS and says
# why: it never passes silently.
#
# Implementation: tests/guest/ (owned by the guest harness).
function(suitkf_add_guest_test)
  cmake_parse_arguments(G "" "NAME;PROGRAM;TIMEOUT" "LABELS;ARGS" ${ARGN})
  message(WARNING "suitkf_add_guest_test(${G_NAME}): the guest harness is not written yet")
endfunction()
