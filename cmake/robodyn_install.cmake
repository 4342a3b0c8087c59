# Installing robodyn (docs/install.md): `cmake --install <build> [--prefix P]` puts
#   lib/librobodyn_<module>.a            the libraries, one per module (src/robodyn/modules.txt)
#   include/robodyn/...                  their headers, the umbrella <robodyn/robodyn.h>
#   bin/robodyn                          the command line
#   share/robodyn/models                 the shipped models (the CLI finds them from bin/)
#   lib/cmake/robodyn                    the CMake package: find_package(robodyn [COMPONENTS ...])
#   lib/pkgconfig/robodyn.pc             the same for pkg-config users
#   lib/python3/dist-packages/robodyn    the Python package, when the bindings are built
# The viewer's web client is compiled into librobodyn_viz (web_assets.cc), so nothing else is
# needed at run time. `cpack -G DEB` in the build folder packs the same tree into a .deb.
include(CMakePackageConfigHelpers)

set(ROBODYN_GENERATED_INCLUDE ${PROJECT_BINARY_DIR}/include)
set(ROBODYN_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/robodyn)

# robodyn::robodyn: every module. The umbrella header includes each module's own header.
add_library(robodyn_robodyn INTERFACE)
set(_umbrella_includes "")
foreach(module IN LISTS ROBODYN_MODULES)
  target_link_libraries(robodyn_robodyn INTERFACE robodyn_${module})
  if(EXISTS ${PROJECT_SOURCE_DIR}/src/robodyn/${module}/${module}.h)
    string(APPEND _umbrella_includes "#include \"robodyn/${module}/${module}.h\"\n")
  endif()
endforeach()
configure_file(${CMAKE_CURRENT_LIST_DIR}/templates/robodyn.h.in ${ROBODYN_GENERATED_INCLUDE}/robodyn/robodyn.h @ONLY)
configure_file(${CMAKE_CURRENT_LIST_DIR}/templates/version.h.in ${ROBODYN_GENERATED_INCLUDE}/robodyn/version.h @ONLY)
target_include_directories(robodyn_robodyn INTERFACE $<BUILD_INTERFACE:${ROBODYN_GENERATED_INCLUDE}>
                                                     $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(robodyn_robodyn PROPERTIES EXPORT_NAME robodyn)
add_library(robodyn::robodyn ALIAS robodyn_robodyn)
install(TARGETS robodyn_robodyn EXPORT robodynTargets COMPONENT dev)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/robodyn/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/robodyn
        COMPONENT dev FILES_MATCHING PATTERN "*.h" PATTERN "web" EXCLUDE)
install(DIRECTORY ${ROBODYN_GENERATED_INCLUDE}/robodyn/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/robodyn
        COMPONENT dev)
install(TARGETS robodyn RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT cli)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/robodyn/models
        COMPONENT models)
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/THIRD_PARTY_NOTICES.md
        DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT dev)

# The CMake package. Dependencies a consumer links through the static libraries are found
# again by find_dependency in robodynConfig.cmake.
install(EXPORT robodynTargets NAMESPACE robodyn:: DESTINATION ${ROBODYN_CMAKE_INSTALL_DIR} COMPONENT dev)
set(ROBODYN_CONFIG_HAVE_GINAC ${GINAC_FOUND})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/templates/robodynConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/robodynConfig.cmake
                              INSTALL_DESTINATION ${ROBODYN_CMAKE_INSTALL_DIR}
                              PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/robodynConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/robodynConfig.cmake ${PROJECT_BINARY_DIR}/robodynConfigVersion.cmake
        DESTINATION ${ROBODYN_CMAKE_INSTALL_DIR} COMPONENT dev)

# pkg-config: the libraries highest layer first, so a single-pass linker resolves them.
set(ROBODYN_PC_LIBS "")
set(_reversed ${ROBODYN_MODULES})
list(REVERSE _reversed)
foreach(module IN LISTS _reversed)
  string(APPEND ROBODYN_PC_LIBS " -lrobodyn_${module}")
endforeach()
set(ROBODYN_PC_REQUIRES "eigen3 tinyxml2")
if(GINAC_FOUND)
  string(APPEND ROBODYN_PC_REQUIRES " ginac")
endif()
configure_file(${CMAKE_CURRENT_LIST_DIR}/templates/robodyn.pc.in ${PROJECT_BINARY_DIR}/robodyn.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/robodyn.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT dev)

# The Debian package: one .deb with everything above, installed under /usr.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME robodyn)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "robodyn developers <robodyn@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Rigid-body dynamics, simulation, viewer and QP control for robots")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # the CLI's and the Python module's shared libraries
# What a consumer of the headers and static libraries needs besides (their -dev packages).
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "liblcm1, libeigen3-dev, libtinyxml2-dev, nlohmann-json3-dev, libboost-dev, liblcm-dev, python3-numpy")
# (liblcm1 by name: it is loaded with dlopen, so dpkg-shlibdeps cannot see it.)
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
include(CPack)
