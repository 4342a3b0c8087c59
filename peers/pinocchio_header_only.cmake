# ROBODYN_PINOCCHIO_HEADER_ONLY: from the Pinocchio source kit, only what the algorithms do not
# provide as headers, i.e. the URDF parser and the model/data/kinematics files it needs at link
# time, as robodyn_pinocchio_parser. robodyn's peer TU then compiles without
# PINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION, so the algorithms it calls (crba, rnea, aba, their
# derivatives, ...) are instantiated there, once, instead of the kit's 16 TUs of explicit
# instantiations for every argument type. Same sources, same compiler flags (robodyn's).
find_package(Boost 1.65 REQUIRED)
find_package(urdfdom_headers REQUIRED)
find_package(urdfdom REQUIRED)
set(_kit ${ROBODYN_PINOCCHIO_DIR})
add_library(robodyn_pinocchio_parser STATIC
            ${_kit}/src/parsers/urdf/model.cpp ${_kit}/src/parsers/urdf/utils.cpp
            ${_kit}/src/multibody/model.cpp ${_kit}/src/multibody/data.cpp
            ${_kit}/src/algorithm/model.cpp ${_kit}/src/algorithm/joint-configuration.cpp
            ${_kit}/src/algorithm/kinematics.cpp)
target_include_directories(robodyn_pinocchio_parser SYSTEM PUBLIC ${_kit}/generated/include ${_kit}/include)
# The kit's own definitions for these files (its CMakeLists.txt), so they compile exactly as
# in the kit; consumers get only what changes the types' layout.
target_compile_definitions(
  robodyn_pinocchio_parser
  PUBLIC BOOST_MPL_LIMIT_LIST_SIZE=30 BOOST_MPL_LIMIT_VECTOR_SIZE=30 PINOCCHIO_WITH_URDFDOM
  PRIVATE PINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION PINOCCHIO_CONTEXT_FILE="pinocchio/context/default.hpp"
          pinocchio_EXPORTS pinocchio_parsers_EXPORTS)
if(urdfdom_headers_VERSION VERSION_GREATER "0.4.2")
  target_compile_definitions(robodyn_pinocchio_parser PRIVATE PINOCCHIO_URDFDOM_TYPEDEF_SHARED_PTR
                                                              PINOCCHIO_URDFDOM_USE_STD_SHARED_PTR)
endif()
if(TARGET urdfdom::urdfdom_model)
  target_link_libraries(robodyn_pinocchio_parser PUBLIC urdfdom::urdfdom_model)
else()
  target_include_directories(robodyn_pinocchio_parser SYSTEM PUBLIC ${urdfdom_INCLUDE_DIRS})
  target_link_libraries(robodyn_pinocchio_parser PUBLIC ${urdfdom_LIBRARIES})
endif()
target_link_libraries(robodyn_pinocchio_parser PUBLIC Eigen3::Eigen Boost::boost)
