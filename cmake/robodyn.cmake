# Helpers shared by every module, test and example.
#
# robodyn_module(NAME SOURCES ... DEPS ... [PUBLIC_LIBS ...])
#   Defines library target robodyn_<NAME> (alias robodyn::<NAME>) from the files in
#   src/robodyn/<NAME>/. DEPS are other robodyn modules (lower layers only, docs/design.md#layers).
function(robodyn_module NAME)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  if(NOT NAME IN_LIST ROBODYN_MODULES)
    message(FATAL_ERROR "robodyn_module(${NAME}): not listed in src/robodyn/modules.txt")
  endif()
  foreach(dep IN LISTS ARG_DEPS)
    if(NOT dep IN_LIST ROBODYN_MODULE_USES_${NAME})
      message(FATAL_ERROR "robodyn_module(${NAME}): may not use '${dep}' (src/robodyn/modules.txt)")
    endif()
  endforeach()
  if(ARG_SOURCES)
    add_library(robodyn_${NAME} ${ARG_SOURCES})
    set(_scope PUBLIC)
  else()
    add_library(robodyn_${NAME} INTERFACE)
    set(_scope INTERFACE)
  endif()
  # Built against the source tree; installed against <prefix>/include (docs/install.md).
  target_include_directories(robodyn_${NAME} ${_scope} $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                                                       $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  foreach(dep IN LISTS ARG_DEPS)
    target_link_libraries(robodyn_${NAME} ${_scope} robodyn_${dep})
  endforeach()
  target_link_libraries(robodyn_${NAME} ${_scope} Eigen3::Eigen ${ARG_PUBLIC_LIBS})
  target_compile_features(robodyn_${NAME} ${_scope} cxx_std_20)  # consumers need C++20 too
  if(ARG_PRIVATE_LIBS AND ARG_SOURCES)
    target_link_libraries(robodyn_${NAME} PRIVATE ${ARG_PRIVATE_LIBS})
  endif()
  # Exported as robodyn::<NAME>, the same name as the in-tree alias.
  set_target_properties(robodyn_${NAME} PROPERTIES EXPORT_NAME ${NAME})
  add_library(robodyn::${NAME} ALIAS robodyn_${NAME})
  install(TARGETS robodyn_${NAME} EXPORT robodynTargets COMPONENT dev
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

# robodyn_test(NAME SOURCES ... LIBS ...)
#   One GoogleTest executable; every TEST becomes its own CTest test, labelled `unit`. The
#   target robodyn_unit_tests builds them all: the sanitizer stage (tools/sanitize) runs just
#   these, not the command-line, LCM and browser tests that drive whole programs.
function(robodyn_test NAME)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "robodyn_test(${NAME}): no sources")
  endif()
  add_executable(${NAME} ${ARG_SOURCES})
  target_link_libraries(${NAME} PRIVATE robodyn_test_support ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  gtest_discover_tests(${NAME} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS unit)
  if(NOT TARGET robodyn_unit_tests)
    add_custom_target(robodyn_unit_tests)
  endif()
  add_dependencies(robodyn_unit_tests ${NAME})
endfunction()

# robodyn_missing_oracle(WHAT HOW)
#   Records that an independent oracle or peer (MuJoCo, Ipopt, Chromium, Jupyter) was not found,
#   so the tests that use it are not built. The `oracles.present` test then fails, naming it,
#   unless the build was configured with -DROBODYN_ALLOW_MISSING_ORACLES=ON on purpose: a
#   missing oracle must not shrink the test suite silently.
function(robodyn_missing_oracle WHAT HOW)
  message(STATUS "robodyn: ${WHAT} not found (${HOW}); the tests that use it are not built")
  set_property(GLOBAL APPEND PROPERTY ROBODYN_MISSING_ORACLES "${WHAT} (${HOW})")
endfunction()
