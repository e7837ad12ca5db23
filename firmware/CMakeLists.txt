# The board-independent device loop (header-only: templated on the filter's scalar, instantiated
# by each board image and by the host tests). Freestanding C++17: no heap, exceptions or RTTI.
add_library(suitkf_firmware INTERFACE)
add_library(suitkf::firmware ALIAS suitkf_firmware)
target_include_directories(suitkf_firmware INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(suitkf_firmware INTERFACE suitkf::estimator suitkf::hal suitkf::protocol
                                                suitkf::sensors)
