# The filters people use today, behind one interface with ours (issue 7): One Euro, SLERP
# smoothing, zero-phase Butterworth, the raw input, and the hierarchical Kalman filter.
add_library(suitkf_baselines STATIC orientation_filter.cpp one_euro.cpp slerp_smoother.cpp
                                    butterworth.cpp kalman_filter.cpp)
add_library(suitkf::baselines ALIAS suitkf_baselines)
target_include_directories(suitkf_baselines PUBLIC ${PROJECT_SOURCE_DIR}/host-tools/include)
target_link_libraries(suitkf_baselines PUBLIC suitkf::estimator suitkf::edit)
