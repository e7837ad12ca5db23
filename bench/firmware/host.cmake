# The host side of the firmware benchmark, included by host-tools/src/cli/CMakeLists.txt for the
# suitkf CLI: the instruction-counting TCG plugin for qemu-system-arm (a module QEMU dlopens),
# and what `bench firmware` and `flash` need to find (the sources, the mcu/ build folder of this
# tree, the plugin, the blob layout of the images).
add_library(suitkf_qemu_insn_count MODULE ${CMAKE_CURRENT_LIST_DIR}/plugin/insn_count.c)
set_target_properties(suitkf_qemu_insn_count PROPERTIES C_VISIBILITY_PRESET hidden
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
target_compile_options(suitkf_qemu_insn_count PRIVATE -Wall -Wextra)

target_sources(suitkf PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cmd_bench_firmware.cpp
                              ${CMAKE_CURRENT_SOURCE_DIR}/cmd_flash.cpp)
add_dependencies(suitkf suitkf_qemu_insn_count)
target_include_directories(suitkf PRIVATE ${CMAKE_CURRENT_LIST_DIR}/include
                                          ${PROJECT_SOURCE_DIR}/boards/common/include)
target_link_libraries(suitkf PRIVATE suitkf::firmware)
target_compile_definitions(suitkf PRIVATE
  SUITKF_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SUITKF_MCU_BUILD_DIR="${CMAKE_BINARY_DIR}/mcu"
  SUITKF_INSN_PLUGIN="$<TARGET_FILE:suitkf_qemu_insn_count>")
