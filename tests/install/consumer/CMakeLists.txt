# A project outside robodyn's tree, as a user writes it: find the installed package, link the
# umbrella target, load Atlas from the installed models. tests/install/install_test.sh builds
# it in Debug against robodyn's Release libraries.
cmake_minimum_required(VERSION 3.16)
project(robodyn_consumer LANGUAGES CXX)
find_package(robodyn 0.1 REQUIRED COMPONENTS dynamics model)
add_executable(consumer consumer.cc)
target_link_libraries(consumer PRIVATE robodyn::robodyn)
target_compile_definitions(consumer PRIVATE ROBODYN_INSTALLED_MODELS="${robodyn_MODELS_DIR}")
