# Every .cc in this folder belongs to the module (docs/design.md#layers: qp depends only on common and Eigen).
file(GLOB ROBODYN_QP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
robodyn_module(qp SOURCES ${ROBODYN_QP_SOURCES} DEPS common)
