# suitkf_mcu_image(target LINKER_SCRIPT file [SEARCH_DIRS dir...]): links `target` as a bare-metal
# image with that linker script and the heap trap (cmake/no_heap.cmake), writes <target>.bin and
# <target>.hex beside the .elf, and prints flash use (text + data) and RAM use (data + bss, the
# stack reserve included) after every link.
include(${CMAKE_CURRENT_LIST_DIR}/no_heap.cmake)

function(suitkf_mcu_image target)
  cmake_parse_arguments(I "" "LINKER_SCRIPT" "SEARCH_DIRS" ${ARGN})
  set_target_properties(${target} PROPERTIES SUFFIX ".elf" LINK_DEPENDS "${I_LINKER_SCRIPT}")
  foreach(d IN LISTS I_SEARCH_DIRS)  # before -T: the script INCLUDEs from them
    target_link_options(${target} PRIVATE "LINKER:-L,${d}")
  endforeach()
  target_link_options(${target} PRIVATE -nostartfiles --specs=nano.specs --specs=nosys.specs
                      "LINKER:-T,${I_LINKER_SCRIPT}"
                      "LINKER:-Map=$<TARGET_FILE_DIR:${target}>/${target}.map")
  suitkf_forbid_heap(${target})
  add_custom_command(TARGET ${target} POST_BUILD
    COMMAND ${CMAKE_OBJCOPY} -O binary $<TARGET_FILE:${target}> $<TARGET_FILE_DIR:${target}>/${target}.bin
    COMMAND ${CMAKE_OBJCOPY} -O ihex $<TARGET_FILE:${target}> $<TARGET_FILE_DIR:${target}>/${target}.hex
    COMMAND ${CMAKE_COMMAND} -DSIZE=${CMAKE_SIZE} -DELF=$<TARGET_FILE:${target}>
            -P ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/mcu_size_report.cmake
    VERBATIM)
endfunction()
