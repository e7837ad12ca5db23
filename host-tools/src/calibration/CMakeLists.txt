add_library(suitkf_calibration STATIC axis_fit.cpp sensor_hinge_fit.cpp recording_calibration.cpp
                                      pose_calibration.cpp suit_calibration.cpp wearer_facing.cpp
                                      streamed_functional_fit.cpp)
add_library(suitkf::calibration ALIAS suitkf_calibration)
target_include_directories(suitkf_calibration PUBLIC ${PROJECT_SOURCE_DIR}/host-tools/include)
target_link_libraries(suitkf_calibration PUBLIC suitkf::estimator suitkf::io)
# The device's calibration record (firmware/calibration_record.hpp) is the calibration file.
target_link_libraries(suitkf_calibration PUBLIC suitkf::firmware)
target_include_directories(suitkf_calibration PUBLIC ${PROJECT_SOURCE_DIR}/boards/common/include)
