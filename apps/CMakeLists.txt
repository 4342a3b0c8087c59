# The `robodyn` command line: a thin main over the library (docs/design.md#command-line). Each subcommand
# lives in apps/robodyn/commands/<name>.cc and registers itself, so adding one touches no
# shared file.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

file(GLOB ROBODYN_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/robodyn/commands/*.cc)
add_executable(robodyn robodyn/main.cc robodyn/command_registry.cc robodyn/option_validators.cc ${ROBODYN_COMMAND_SOURCES})
target_include_directories(robodyn PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/include)  # robodyn/version.h
target_link_libraries(robodyn PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json robodyn_common)
target_link_libraries(robodyn PRIVATE robodyn_spatial robodyn_model robodyn_mjcf robodyn_dynamics robodyn_contact
                                      robodyn_sim robodyn_qp robodyn_viz robodyn_control robodyn_lcm
                                      robodyn_scenarios)
set_target_properties(robodyn PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
