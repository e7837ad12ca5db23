# Readers for recorded sensor data (host only).
add_library(suitkf_io STATIC suit_recording.cpp sensor_map.cpp gyro_alignment.cpp joint_file.cpp)
add_library(suitkf::io ALIAS suitkf_io)
target_include_directories(suitkf_io PUBLIC ${PROJECT_SOURCE_DIR}/host-tools/include)
target_link_libraries(suitkf_io PUBLIC suitkf::estimator)
