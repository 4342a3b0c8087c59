# Tests of the peer wrappers (peers/): they check the peers against closed forms and the
# URDFs themselves, so robodyn's own dynamics can later be checked against the peers.
if(NOT TARGET robodyn_mujoco_peer)
  return()
endif()
robodyn_test(robodyn_peers_tests
  SOURCES mujoco_peer_acrobot_test.cc mujoco_peer_atlas_test.cc
  LIBS robodyn_mujoco_peer mujoco::mujoco tinyxml2::tinyxml2)
