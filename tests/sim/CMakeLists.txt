file(GLOB ROBODYN_SIM_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
robodyn_test(robodyn_sim_tests SOURCES ${ROBODYN_SIM_TESTS} LIBS robodyn_sim TIMEOUT 120)
add_test(NAME cli.simulate COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/simulate_cli_test.sh $<TARGET_FILE:robodyn>
                                   ${ROBODYN_MODELS_DIR})
set_tests_properties(cli.simulate PROPERTIES TIMEOUT 60)
