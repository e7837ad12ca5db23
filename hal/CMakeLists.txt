# The hardware abstraction layer: the interfaces the device loop sees and the plain data types
# that cross them. Header-only and freestanding: no OS calls, no heap, no exceptions, no RTTI.
add_library(suitkf_hal INTERFACE)
add_library(suitkf::hal ALIAS suitkf_hal)
target_include_directories(suitkf_hal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(suitkf_hal INTERFACE cxx_std_17)
