file(GLOB ROBODYN_CONTACT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
robodyn_test(robodyn_contact_tests SOURCES ${ROBODYN_CONTACT_TESTS} LIBS robodyn_contact)

# FCL (Debian libfcl-dev) is the independent oracle of the pair narrow phase.
find_package(fcl QUIET)
if(TARGET fcl)
  robodyn_test(robodyn_contact_fcl_tests SOURCES fcl_oracle.cc LIBS robodyn_contact fcl)
else()
  robodyn_missing_oracle("FCL" "apt-get install libfcl-dev")
endif()
