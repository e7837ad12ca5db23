suitkf_add_test(tcp_stream_test SOURCES tcp_stream_test.cpp LIBS suitkf::linux_tcp LABELS unit)
