file(GLOB ROBODYN_CONTACT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
robodyn_test(robodyn_contact_tests SOURCES ${ROBODYN_CONTACT_TESTS} LIBS robodyn_contact robodyn_scenarios)
