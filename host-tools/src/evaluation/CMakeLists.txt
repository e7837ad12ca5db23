# suitkf bench accuracy (issue 7): our filter against the baselines on the CMU clips with the
# simulated suit's sensors, and on the real suit recording.
add_library(suitkf_evaluation STATIC accuracy_input.cpp accuracy_metrics.cpp pareto.cpp
                                     filter_grid.cpp accuracy_bench.cpp suit_accuracy.cpp
                                     leave_one_subject_out.cpp held_out_figures.cpp
                                     accuracy_report.cpp)
add_library(suitkf::evaluation ALIAS suitkf_evaluation)
target_include_directories(suitkf_evaluation PUBLIC ${PROJECT_SOURCE_DIR}/host-tools/include)
target_link_libraries(suitkf_evaluation PUBLIC suitkf::baselines suitkf::sim suitkf::metrics
                                               suitkf::edit suitkf::io suitkf::plot)
