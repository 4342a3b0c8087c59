# Every *_test.cc in this folder is part of the module's test executable; the cross-checks
# against MuJoCo (*_mujoco_test.cc) get their own executable linking the peer.
file(GLOB ROBODYN_DYNAMICS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
file(GLOB ROBODYN_DYNAMICS_MUJOCO_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_mujoco_test.cc)
list(REMOVE_ITEM ROBODYN_DYNAMICS_TESTS ${ROBODYN_DYNAMICS_MUJOCO_TESTS} "")
robodyn_test(robodyn_dynamics_tests SOURCES ${ROBODYN_DYNAMICS_TESTS} LIBS robodyn_dynamics)
if(TARGET robodyn_mujoco_peer)
  robodyn_test(robodyn_dynamics_mujoco_tests SOURCES ${ROBODYN_DYNAMICS_MUJOCO_TESTS}
               LIBS robodyn_dynamics robodyn_mujoco_peer)
endif()
