# viz tests: protocol (no network), server (a C++ WebSocket test client on loopback) and
# real-browser tests (headless Chromium driven by playwright-core from node's test runner).
robodyn_test(robodyn_viz_protocol_tests SOURCES protocol_test.cc LIBS robodyn_viz)
robodyn_test(robodyn_viz_server_tests SOURCES server_test.cc LIBS robodyn_viz)
target_compile_definitions(robodyn_viz_server_tests PRIVATE MSGPACK_NO_BOOST)
