# Non-standard scalar types (issue 8): intervals (Boost.Interval), symbolic expressions
# (GiNaC, optional) and linear error propagation. Their own target, so the ordinary
# library build compiles none of these instantiations.
set(ROBODYN_SCALARS_SOURCES interval.cc interval_tangent.cc measurement.cc measurement_simulation.cc band_plot.cc)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(GINAC QUIET IMPORTED_TARGET ginac)
endif()
set(_ginac_libs)
if(GINAC_FOUND)
  list(APPEND ROBODYN_SCALARS_SOURCES symbolic.cc)
  set(_ginac_libs PkgConfig::GINAC)
  message(STATUS "robodyn scalars: GiNaC ${GINAC_VERSION} found, symbolic dynamics enabled")
else()
  message(STATUS "robodyn scalars: GiNaC not found (libginac-dev), symbolic dynamics disabled")
endif()
robodyn_module(scalars SOURCES ${ROBODYN_SCALARS_SOURCES} DEPS common spatial model dynamics contact sim
               PUBLIC_LIBS ${_ginac_libs})
if(GINAC_FOUND)
  target_compile_definitions(robodyn_scalars PUBLIC ROBODYN_HAVE_GINAC=1)
endif()
