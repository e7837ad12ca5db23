# suitkf sim on the real MCU image in QEMU (label qemu): the image is built by the firmware QEMU
# tests' fixture (tests/firmware/qemu_tests.cmake) in BUILD/mcu/board-mps2-an386.
if(NOT TARGET suitkf::simrun OR NOT SUITKF_ARM_GXX OR NOT SUITKF_QEMU_ARM)
  return()
endif()
add_executable(sim_qemu_test sim_qemu_test.cpp)
target_link_libraries(sim_qemu_test PRIVATE suitkf::simrun GTest::gtest GTest::gtest_main)
target_compile_definitions(sim_qemu_test PRIVATE
  SUITKF_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  SUITKF_SIM_IMAGE="${CMAKE_BINARY_DIR}/mcu/board-mps2-an386/suitkf-mps2-an386.elf")
add_test(NAME sim_qemu_mps2-an386_on_a_short_clip COMMAND sim_qemu_test)
set_tests_properties(sim_qemu_mps2-an386_on_a_short_clip PROPERTIES LABELS "qemu"
                     FIXTURES_REQUIRED firmware_image_mps2-an386 TIMEOUT 120)
