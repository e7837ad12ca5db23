add_executable(suitkf main.cpp args.cpp cmd_edit.cpp cmd_bench.cpp cmd_figures.cpp cmd_export.cpp)
target_compile_definitions(suitkf PRIVATE SUITKF_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
target_link_libraries(suitkf PRIVATE suitkf::edit suitkf::metrics suitkf::bench suitkf::io suitkf::plot suitkf::log)
