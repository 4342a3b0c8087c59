# viz tests: protocol (no network), server (a C++ WebSocket test client on loopback) and
# real-browser tests (headless Chromium driven by playwright-core from node's test runner).
robodyn_test(robodyn_viz_protocol_tests SOURCES protocol_test.cc LIBS robodyn_viz)
