add_library(suitkf_log log_format.cpp log_writer.cpp log_reader.cpp pose_stream.cpp
            known_topologies.cpp log_export.cpp)
add_library(suitkf::log ALIAS suitkf_log)
target_include_directories(suitkf_log PUBLIC ${PROJECT_SOURCE_DIR}/host-tools/include)
target_link_libraries(suitkf_log PUBLIC suitkf::protocol suitkf::estimator suitkf::bvh)
