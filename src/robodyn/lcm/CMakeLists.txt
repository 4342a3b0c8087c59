# Module lcm: bot_core messages (generated at build time by lcm-gen from types/*.lcm into the
# build tree), conversions to and from MechanismState, a transport that needs an explicit
# URL, and the simulator-side link and the controller node of the lock-step protocol.
# liblcm is not linked: lcm_library.cc loads it on first use, so the many programs that link
# this module without talking LCM do not load it and GLib at start-up.
find_program(ROBODYN_LCM_GEN lcm-gen REQUIRED)
find_path(ROBODYN_LCM_INCLUDE lcm/lcm.h REQUIRED)
find_library(ROBODYN_LCM_LIBRARY lcm REQUIRED)  # present at build time; loaded at run time

file(GLOB LCM_TYPE_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/types/*.lcm)
set(LCM_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(LCM_GEN_HEADERS)
foreach(type_file IN LISTS LCM_TYPE_FILES)
  get_filename_component(type_name ${type_file} NAME_WE)
  list(APPEND LCM_GEN_HEADERS ${LCM_GEN_DIR}/bot_core/${type_name}.hpp)
endforeach()
add_custom_command(
  OUTPUT ${LCM_GEN_HEADERS}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${LCM_GEN_DIR}
  COMMAND ${ROBODYN_LCM_GEN} -x --cpp-std c++11 --cpp-hpath ${LCM_GEN_DIR} ${LCM_TYPE_FILES}
  DEPENDS ${LCM_TYPE_FILES}
  COMMENT "lcm: generating the bot_core C++ message types"
  VERBATIM)
add_custom_target(robodyn_lcm_types DEPENDS ${LCM_GEN_HEADERS})

file(GLOB ROBODYN_LCM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
# liblcm itself is loaded on first use (lcm_library.h), so nothing links it at start-up.
robodyn_module(lcm SOURCES ${ROBODYN_LCM_SOURCES} DEPS common spatial model dynamics)
add_dependencies(robodyn_lcm robodyn_lcm_types)
target_include_directories(robodyn_lcm PUBLIC $<BUILD_INTERFACE:${LCM_GEN_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/robodyn/lcm/generated> ${ROBODYN_LCM_INCLUDE})
install(DIRECTORY ${LCM_GEN_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/robodyn/lcm/generated COMPONENT dev)
