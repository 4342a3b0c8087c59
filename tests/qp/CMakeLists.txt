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
  robodyn_missing_oracle("Ipopt" "coinor-libipopt-dev")
else()
  list(APPEND _qp_test_libs PkgConfig::IPOPT)
endif()
robodyn_test(robodyn_qp_tests SOURCES ${ROBODYN_QP_TESTS}
             ${PROJECT_SOURCE_DIR}/benchmarks/qp/atlas_like_qp.cc LIBS ${_qp_test_libs})
target_include_directories(robodyn_qp_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                    ${PROJECT_SOURCE_DIR}/benchmarks/qp)
target_compile_definitions(robodyn_qp_tests PRIVATE
                           ROBODYN_QP_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data/qp")

# The command line: `robodyn qp-solve` on the hand-written QPS files.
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

# Exit codes: 0 optimal, 1 error, 3 solved but not optimal; --json reports errors as JSON.
set(_bin ${CMAKE_CURRENT_BINARY_DIR})
file(WRITE ${_bin}/infeasible.qps "NAME INF\nROWS\n N obj\n G c1\nCOLUMNS\n    x obj 1 c1 1\n    y obj 1 c1 1\n"
     "RHS\n    rhs c1 3\nBOUNDS\n UP bnd x 1\n UP bnd y 1\nENDATA\n")
file(WRITE ${_bin}/unbounded.qps "NAME UNB\nROWS\n N obj\n L c1\nCOLUMNS\n    x obj -1 c1 1\n    y obj -1 c1 -1\n"
     "RHS\n    rhs c1 1\nENDATA\n")
file(WRITE ${_bin}/nan.qps "NAME NAN\nROWS\n N obj\n L c1\nCOLUMNS\n    x obj 1 c1 nan\nENDATA\n")
file(WRITE ${_bin}/nonconvex.qps "NAME NCV\nROWS\n N obj\nCOLUMNS\n    x obj 1\nBOUNDS\n UP bnd x 1\nQUADOBJ\n    x x -2\nENDATA\n")
add_test(NAME qp.cli.infeasible_exit_code COMMAND sh -c "$<TARGET_FILE:robodyn> qp-solve ${_bin}/infeasible.qps; test $? -eq 3")
add_test(NAME qp.cli.infeasible_json COMMAND sh -c "$<TARGET_FILE:robodyn> qp-solve ${_bin}/infeasible.qps --json; true")
set_tests_properties(qp.cli.infeasible_json PROPERTIES PASS_REGULAR_EXPRESSION "\"status\": \"primal_infeasible\"")
add_test(NAME qp.cli.unbounded_json COMMAND sh -c "$<TARGET_FILE:robodyn> qp-solve ${_bin}/unbounded.qps --json; test $? -eq 3 && echo exit-3")
set_tests_properties(qp.cli.unbounded_json PROPERTIES PASS_REGULAR_EXPRESSION "\"status\": \"dual_infeasible\".*exit-3")
add_test(NAME qp.cli.nonconvex COMMAND sh -c "$<TARGET_FILE:robodyn> qp-solve ${_bin}/nonconvex.qps 2>&1; test $? -eq 1 && echo exit-1")
set_tests_properties(qp.cli.nonconvex PROPERTIES PASS_REGULAR_EXPRESSION "not_convex.*negative eigenvalue.*exit-1")
add_test(NAME qp.cli.nan_coefficient COMMAND sh -c "$<TARGET_FILE:robodyn> qp-solve ${_bin}/nan.qps --json 2>/dev/null; test $? -eq 1 && echo exit-1")
set_tests_properties(qp.cli.nan_coefficient PROPERTIES PASS_REGULAR_EXPRESSION "nan.qps:6: 'nan' is not a number.*\"status\": \"error\".*exit-1")
add_test(NAME qp.cli.regularization_nan COMMAND sh -c "$<TARGET_FILE:robodyn> qp-solve ${_qp_data}/hs35.qps --regularization nan 2>&1; test $? -eq 2 && echo exit-2")
# A non-finite option value is a usage error (exit 2) of every command (docs/cli.md).
set_tests_properties(qp.cli.regularization_nan PROPERTIES PASS_REGULAR_EXPRESSION "--regularization: 'nan' is not a finite number.*exit-2")
add_test(NAME qp.cli.max_n COMMAND sh -c "$<TARGET_FILE:robodyn> qp-solve ${_qp_data}/hs35.qps --max-n 2 2>&1; test $? -eq 1 && echo exit-1")
set_tests_properties(qp.cli.max_n PROPERTIES PASS_REGULAR_EXPRESSION "more than 2 variables.*--max-n.*exit-1")
add_test(NAME qp.cli.lp_interior_point COMMAND robodyn qp-solve ${_qp_data}/public/kb2.mps --json)
set_tests_properties(qp.cli.lp_interior_point PROPERTIES PASS_REGULAR_EXPRESSION
  "\"duality_gap\": [0-9.e-]+,.*\"method\": \"interior-point\".*\"objective\": -1749\.9001.*\"primal_residual\".*\"status\": \"optimal\"")
