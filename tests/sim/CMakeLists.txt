# suitkf sim on the real boards: the Linux board process on this host (label hil), and the MCU
# image in QEMU (label qemu), built by the firmware QEMU tests' fixture
# (tests/firmware/qemu_tests.cmake) in BUILD/mcu/board-mps2-an386.
if(NOT TARGET suitkf::simrun)
  return()
endif()
# The suit recording as the simulator's input, on the host build of the loop (fast).
suitkf_add_test(sim_recording_test SOURCES sim_recording_test.cpp LIBS suitkf::simrun LABELS unit)
# The suit's hinges on the CMU clips' (sim::suit_retarget's frame change).
suitkf_add_test(sim_hinge_alignment_test SOURCES sim_hinge_alignment_test.cpp LIBS suitkf::simrun
                LABELS unit)
# boards/linux is added after the tests: its target is not there yet, only its directory.
if(SUITKF_LINUX_DRIVERS AND EXISTS ${PROJECT_SOURCE_DIR}/boards/linux/CMakeLists.txt)
  # A real-time process fed over TCP: alone (SERIAL), as tests/hil runs the board.
  suitkf_add_test(sim_linux_test SOURCES sim_linux_test.cpp LIBS suitkf::simrun LABELS hil SERIAL)
  target_compile_definitions(sim_linux_test PRIVATE
                             SUITKF_LINUX_BOARD="$<TARGET_FILE:suitkf-linux-board>")
  add_dependencies(sim_linux_test suitkf-linux-board)
endif()
if(NOT SUITKF_ARM_GXX OR NOT SUITKF_QEMU_ARM)
  return()
endif()
add_executable(sim_qemu_test sim_qemu_test.cpp)
target_link_libraries(sim_qemu_test PRIVATE suitkf::simrun GTest::gtest GTest::gtest_main)
target_compile_definitions(sim_qemu_test PRIVATE
  SUITKF_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  SUITKF_SIM_IMAGE="${CMAKE_BINARY_DIR}/mcu/board-mps2-an386/suitkf-mps2-an386.elf")
add_test(NAME sim_qemu_mps2-an386_on_a_short_clip COMMAND sim_qemu_test
         --gtest_filter=SimQemu.TheImageInQemuLogsEveryFrameAndMatchesTheHostBuild)
set_tests_properties(sim_qemu_mps2-an386_on_a_short_clip PROPERTIES LABELS "qemu"
                     FIXTURES_REQUIRED firmware_image_mps2-an386 TIMEOUT 120)
# Two sessions (the functional calibration's 8 s, then the clip) through QEMU's UART: about a
# minute.
add_test(NAME sim_qemu_mps2-an386_calibration COMMAND sim_qemu_test
         --gtest_filter=SimQemu.TheCalibrationInQemuMatchesTheHostBuild)
set_tests_properties(sim_qemu_mps2-an386_calibration PROPERTIES LABELS "qemu"
                     FIXTURES_REQUIRED firmware_image_mps2-an386 TIMEOUT 300)
