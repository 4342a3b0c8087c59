# The command line, run as a user runs it (docs/design.md#command-line): output checked by tests/apps/cli_test.sh.
add_test(NAME cli.info_dynamics_and_errors
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:robodyn> ${ROBODYN_MODELS_DIR})
set_tests_properties(cli.info_dynamics_and_errors PROPERTIES TIMEOUT 120)
