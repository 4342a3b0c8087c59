# The Python package `robodyn` (issue 9): pybind11 bindings of the C++ core, built into
# ${PROJECT_BINARY_DIR}/python/robodyn/ so that PYTHONPATH=<build>/python imports it.
# Optional: without Debian's pybind11-dev, python3-dev and python3-numpy nothing here is built.

# Debian's interpreter (the one python3-numpy and python3-pytest install into), even when a
# different python3 (pyenv, a virtualenv) comes first on PATH.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 QUIET COMPONENTS Interpreter Development.Module)
if(NOT Python3_FOUND)
  robodyn_missing_oracle("the Python bindings' build" "Python 3 development files not found")
  return()
endif()
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  robodyn_missing_oracle("the Python bindings' build" "pybind11 not found (pybind11-dev)")
  return()
endif()
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE _numpy_missing
                OUTPUT_QUIET ERROR_QUIET)
if(_numpy_missing)
  robodyn_missing_oracle("the Python bindings' build" "numpy not found (python3-numpy)")
  return()
endif()
message(STATUS "robodyn python: bindings for ${Python3_EXECUTABLE} (pybind11 ${pybind11_VERSION})")

set(ROBODYN_PYTHON_DIR ${PROJECT_BINARY_DIR}/python)
set(ROBODYN_PYTHON_PACKAGE ${ROBODYN_PYTHON_DIR}/robodyn)

# Few translation units, by area: pybind11 code is slow to compile.
pybind11_add_module(robodyn_python MODULE NO_EXTRAS
  src/module.cc src/editing.cc src/dynamics.cc src/dual.cc src/sim.cc src/viz.cc src/qp_control.cc src/batch.cc)
set_target_properties(robodyn_python PROPERTIES
  OUTPUT_NAME _robodyn
  LIBRARY_OUTPUT_DIRECTORY ${ROBODYN_PYTHON_PACKAGE}
  CXX_VISIBILITY_PRESET hidden)
target_link_libraries(robodyn_python PRIVATE robodyn_batch robodyn_control robodyn_viz robodyn_sim robodyn_contact
  robodyn_qp robodyn_dynamics robodyn_mjcf robodyn_model)
# Uncertainty propagation with the Measurement scalar, when the scalars module is built.
if(TARGET robodyn_scalars)
  target_sources(robodyn_python PRIVATE src/scalars.cc)
  target_link_libraries(robodyn_python PRIVATE robodyn_scalars)
  target_compile_definitions(robodyn_python PRIVATE ROBODYN_PYTHON_SCALARS=1)
endif()

# The pure-Python part and the stubs, copied next to the extension.
file(GLOB ROBODYN_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/robodyn/*)
set(_copied)
foreach(f IN LISTS ROBODYN_PYTHON_FILES)
  get_filename_component(_name ${f} NAME)
  add_custom_command(OUTPUT ${ROBODYN_PYTHON_PACKAGE}/${_name}
    COMMAND ${CMAKE_COMMAND} -E copy ${f} ${ROBODYN_PYTHON_PACKAGE}/${_name}
    DEPENDS ${f} VERBATIM)
  list(APPEND _copied ${ROBODYN_PYTHON_PACKAGE}/${_name})
endforeach()
add_custom_target(robodyn_python_files ALL DEPENDS ${_copied})
add_dependencies(robodyn_python robodyn_python_files)

# Installed where Debian's python3 looks (the .deb); other prefixes add it to PYTHONPATH.
set(ROBODYN_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where cmake --install puts the robodyn Python package, relative to the prefix")
install(TARGETS robodyn_python LIBRARY DESTINATION ${ROBODYN_PYTHON_INSTALL_DIR}/robodyn COMPONENT python)
install(FILES ${ROBODYN_PYTHON_FILES} DESTINATION ${ROBODYN_PYTHON_INSTALL_DIR}/robodyn COMPONENT python)

if(ROBODYN_BUILD_TESTS)
  set(_env PYTHONPATH=${ROBODYN_PYTHON_DIR} ROBODYN_MODELS_DIR=${ROBODYN_MODELS_DIR}
      ROBODYN_CLI=$<TARGET_FILE:robodyn> ROBODYN_EXAMPLE_SHORT=1)
  add_test(NAME python.pytest
    COMMAND ${CMAKE_COMMAND} -E env ${_env} MPLBACKEND=Agg
            ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.pytest PROPERTIES TIMEOUT 300)
  # pip install into a fresh virtual environment (tests/install/pip_test.sh, docs/install.md).
  add_test(NAME install.pip COMMAND bash ${PROJECT_SOURCE_DIR}/tests/install/pip_test.sh ${PROJECT_SOURCE_DIR})
  set_tests_properties(install.pip PROPERTIES TIMEOUT 1200 RUN_SERIAL TRUE)
  # The notebooks, executed by Debian's nbconvert into the build tree (sources stay clean).
  find_program(ROBODYN_JUPYTER jupyter)
  if(NOT ROBODYN_JUPYTER)
    robodyn_missing_oracle("Jupyter" "jupyter-nbconvert and python3-ipykernel, to run the notebooks")
  else()
    file(GLOB ROBODYN_NOTEBOOKS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/notebooks/*.ipynb)
    foreach(nb IN LISTS ROBODYN_NOTEBOOKS)
      get_filename_component(_name ${nb} NAME_WE)
      add_test(NAME python.notebook.${_name}
        COMMAND ${CMAKE_COMMAND} -E env ${_env}
                ${ROBODYN_JUPYTER} nbconvert --to notebook --execute --ExecutePreprocessor.timeout=240
                --output-dir ${ROBODYN_PYTHON_DIR}/notebooks ${nb}
        WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
      set_tests_properties(python.notebook.${_name} PROPERTIES TIMEOUT 300)
    endforeach()
  endif()
endif()
