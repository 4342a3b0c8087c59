# The command line, run as a user runs it (DESIGN §10): output checked by tests/apps/cli_test.sh.
add_test(NAME cli.info_dynamics_and_errors
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:robodyn> ${ROBODYN_MODELS_DIR})
set_tests_properties(cli.info_dynamics_and_errors PROPERTIES TIMEOUT 120)

# Issue #22's reproducers for the command line: option checks, bounded inputs, recordings, signals.
add_test(NAME cli.hardening
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hardening_test.sh $<TARGET_FILE:robodyn> ${ROBODYN_MODELS_DIR})
set_tests_properties(cli.hardening PROPERTIES TIMEOUT 180)
