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
