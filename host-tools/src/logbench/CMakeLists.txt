# suitkf bench logging's library: real Linux board processes fed simulated sensor buses, logged by
# one `suitkf log`, the log read back and every frame accounted for.
if(NOT TARGET suitkf::simrun)
  return()
endif()
add_library(suitkf_logbench STATIC suit_feed_source.cpp logging_bench.cpp bench_report.cpp)
add_library(suitkf::logbench ALIAS suitkf_logbench)
target_include_directories(suitkf_logbench PUBLIC ${PROJECT_SOURCE_DIR}/host-tools/include)
target_link_libraries(suitkf_logbench PUBLIC suitkf::simrun suitkf::log)
