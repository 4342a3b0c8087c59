# The command line, run as a user runs it (docs/design.md#command-line): output checked by tests/apps/cli_test.sh.
add_test(NAME cli.info_dynamics_and_errors
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:robodyn> ${ROBODYN_MODELS_DIR})
set_tests_properties(cli.info_dynamics_and_errors PROPERTIES TIMEOUT 120)

# Issue #22's reproducers for the command line: option checks, bounded inputs, recordings, signals.
add_test(NAME cli.hardening
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hardening_test.sh $<TARGET_FILE:robodyn> ${ROBODYN_MODELS_DIR})
set_tests_properties(cli.hardening PROPERTIES TIMEOUT 180)

# info --timing-samples 0 skips the timings: a 10⁴-link chain is summarized, not timed (issue 22).
add_test(NAME cli.info_large_chain_skips_timings
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_large_chain_test.sh $<TARGET_FILE:robodyn>)
set_tests_properties(cli.info_large_chain_skips_timings PROPERTIES TIMEOUT 120)

# The CLI does not load liblcm/GLib at start-up; `robodyn dynamics` stays within its memory budget.
add_test(NAME cli.footprint
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/footprint_test.sh $<TARGET_FILE:robodyn> ${ROBODYN_MODELS_DIR})
set_tests_properties(cli.footprint PROPERTIES TIMEOUT 60)
