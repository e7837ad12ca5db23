# Small helpers the Linux transports share.
add_library(suitkf_linux_common src/monotonic_deadline.cpp)
add_library(suitkf::linux_common ALIAS suitkf_linux_common)
target_include_directories(suitkf_linux_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(suitkf_linux_common PUBLIC cxx_std_17)
