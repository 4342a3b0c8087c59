# MJCF read through MuJoCo and checked against MuJoCo's own answers on the same mjModel.
if(TARGET mujoco::mujoco)
  file(GLOB ROBODYN_MJCF_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
  robodyn_test(robodyn_mjcf_tests SOURCES ${ROBODYN_MJCF_TESTS} LIBS robodyn_mjcf robodyn_dynamics mujoco::mujoco)
endif()
