# Taking robodyn in from outside (docs/install.md): cmake --install + find_package and
# pkg-config consumers, pip into a virtual environment, the .deb, the default generator.
# Each builds or packs a lot, so they run one at a time (RUN_SERIAL) after the others.
add_test(NAME install.cmake_package
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
add_test(NAME install.deb COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deb_test.sh ${PROJECT_BINARY_DIR})
add_test(NAME install.makefiles COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/makefiles_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(install.cmake_package install.deb install.makefiles PROPERTIES TIMEOUT 1200 RUN_SERIAL TRUE)
# install.pip is defined in python/CMakeLists.txt, with the Python target it needs.
