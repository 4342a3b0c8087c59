# The `oracles.present` test: cmake -DMISSING=<list> -DALLOWED=<bool> -P check_oracles.cmake.
# Fails when the configure step did not find an oracle or peer the tests compare against.
if(NOT MISSING)
  message(STATUS "oracles.present: MuJoCo, Ipopt, Chromium, Jupyter and the Python build all found")
elseif(ALLOWED)
  message(STATUS "oracles.present: built without ${MISSING} (ROBODYN_ALLOW_MISSING_ORACLES=ON)")
else()
  string(REPLACE ";" ", " _list "${MISSING}")
  message(FATAL_ERROR "oracles.present: missing ${_list}: their tests were not built. Run "
                      "tools/install-deps and reconfigure, or configure with "
                      "-DROBODYN_ALLOW_MISSING_ORACLES=ON to do without them on purpose.")
endif()
