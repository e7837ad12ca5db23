add_library(suitkf_edit STATIC clip_filter.cpp clip_axis_fit.cpp clip_noise.cpp rts_smoother.cpp clip_splice.cpp
            recording_clip.cpp)
add_library(suitkf::edit ALIAS suitkf_edit)
target_include_directories(suitkf_edit PUBLIC ${PROJECT_SOURCE_DIR}/host-tools/include)
target_link_libraries(suitkf_edit PUBLIC suitkf::bvh suitkf::estimator suitkf::metrics suitkf::calibration
                      suitkf::log)
