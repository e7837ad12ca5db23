add_library(suitkf_calibration STATIC axis_fit.cpp sensor_hinge_fit.cpp recording_calibration.cpp)
add_library(suitkf::calibration ALIAS suitkf_calibration)
target_include_directories(suitkf_calibration PUBLIC ${PROJECT_SOURCE_DIR}/host-tools/include)
target_link_libraries(suitkf_calibration PUBLIC suitkf::estimator suitkf::io)
