# suitkf bench soak's library (host-tools/src/cli adds it): the boards' device loop in simulated
# time on a faulty sensor stream, logged through LinkSession (docs/reliability.md).
add_library(suitkf_soak STATIC soak_motion.cpp soak_faults.cpp soak_bus.cpp soak_run.cpp
            soak_report.cpp)
add_library(suitkf::soak ALIAS suitkf_soak)
target_include_directories(suitkf_soak PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                              ${PROJECT_SOURCE_DIR}/boards/common/include)
target_link_libraries(suitkf_soak PUBLIC suitkf::firmware suitkf::logger suitkf::log)
