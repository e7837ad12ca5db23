add_executable(suitkf main.cpp args.cpp cmd_edit.cpp cmd_bench.cpp cmd_bench_accuracy.cpp cmd_figures.cpp cmd_export.cpp
               cmd_view.cpp)
target_compile_definitions(suitkf PRIVATE SUITKF_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
target_link_libraries(suitkf PRIVATE suitkf::edit suitkf::metrics suitkf::bench suitkf::io suitkf::plot suitkf::log
                      suitkf::view suitkf::evaluation)
if(TARGET suitkf::logger)
  target_sources(suitkf PRIVATE cmd_log.cpp)
  target_link_libraries(suitkf PRIVATE suitkf::logger suitkf::view_live)
  target_compile_definitions(suitkf PRIVATE SUITKF_HAVE_LOGGER)
  target_sources(suitkf PRIVATE cmd_sim.cpp)
  target_link_libraries(suitkf PRIVATE suitkf::simrun)
  target_compile_definitions(suitkf PRIVATE SUITKF_BUILD_DIR="${CMAKE_BINARY_DIR}")
endif()
# suitkf bench firmware and suitkf flash, with the QEMU instruction-counting plugin.
include(${PROJECT_SOURCE_DIR}/bench/firmware/host.cmake)
