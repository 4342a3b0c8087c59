# Every *_test.cc in this folder is part of the module's test executable. The Ipopt oracle is
# a test-only dependency, found through pkg-config (coinor-libipopt-dev).
file(GLOB ROBODYN_QP_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
set(_qp_test_libs robodyn_qp)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(IPOPT QUIET IMPORTED_TARGET ipopt)
endif()
if(NOT IPOPT_FOUND)
  list(REMOVE_ITEM ROBODYN_QP_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/ipopt_oracle_test.cc)
  message(STATUS "qp tests: Ipopt not found (coinor-libipopt-dev); the Ipopt oracle test is skipped")
else()
  list(APPEND _qp_test_libs PkgConfig::IPOPT)
endif()
robodyn_test(robodyn_qp_tests SOURCES ${ROBODYN_QP_TESTS}
             ${PROJECT_SOURCE_DIR}/benchmarks/qp/atlas_like_qp.cc LIBS ${_qp_test_libs})
if(TARGET robodyn_qp_tests)
  target_include_directories(robodyn_qp_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                      ${PROJECT_SOURCE_DIR}/benchmarks/qp)
  target_compile_definitions(robodyn_qp_tests PRIVATE
                             ROBODYN_QP_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data/qp")
endif()

# The command line: `robodyn qp-solve` on the hand-written QPS files.
if(TARGET robodyn)
  set(_qp_data ${PROJECT_SOURCE_DIR}/tests/data/qp)
  add_test(NAME qp.cli.solve_json COMMAND robodyn qp-solve ${_qp_data}/hs35.qps --json)
  set_tests_properties(qp.cli.solve_json PROPERTIES PASS_REGULAR_EXPRESSION
    "\"iterations\": [0-9]+,.*\"m\": 1,.*\"n\": 3,.*\"objective\": 0\\.1111111111.*\"status\": \"optimal\"")
  add_test(NAME qp.cli.solve_text COMMAND robodyn qp-solve ${_qp_data}/hs76.qps)
  set_tests_properties(qp.cli.solve_text PROPERTIES PASS_REGULAR_EXPRESSION
    "status: +optimal.*objective: +-4\\.68181818")
  # A malformed file: one line on stderr with file:line, non-zero exit.
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/malformed.qps "NAME BAD\nROWS\n N obj\nCOLUMNS\n    x c9 1\nENDATA\n")
  add_test(NAME qp.cli.malformed COMMAND robodyn qp-solve ${CMAKE_CURRENT_BINARY_DIR}/malformed.qps)
  set_tests_properties(qp.cli.malformed PROPERTIES WILL_FAIL TRUE)
  add_test(NAME qp.cli.malformed_message COMMAND sh -c "$<TARGET_FILE:robodyn> qp-solve ${CMAKE_CURRENT_BINARY_DIR}/malformed.qps 2>&1; true")
  set_tests_properties(qp.cli.malformed_message PROPERTIES PASS_REGULAR_EXPRESSION "malformed.qps:5: unknown row 'c9'")
endif()
