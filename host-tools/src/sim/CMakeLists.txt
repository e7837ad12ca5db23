add_library(suitkf_sim sensor_model.cpp sensor_model_file.cpp suit_retarget.cpp)
add_library(suitkf::sim ALIAS suitkf_sim)
target_include_directories(suitkf_sim PUBLIC ${PROJECT_SOURCE_DIR}/host-tools/include)
target_link_libraries(suitkf_sim PUBLIC Eigen3::Eigen suitkf::bvh suitkf::log)
