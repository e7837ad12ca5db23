# TCP byte streams: how a simulated controller (suitkf sim, the Linux board process) talks to the
# host tools when there is no USB between them.
add_library(suitkf_linux_tcp src/tcp_stream.cpp src/tcp_listener.cpp)
add_library(suitkf::linux_tcp ALIAS suitkf_linux_tcp)
target_include_directories(suitkf_linux_tcp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(suitkf_linux_tcp PUBLIC suitkf::hal)
