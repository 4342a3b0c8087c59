# Module batch: many independent balancing scenarios on a thread pool (above scenarios).
file(GLOB ROBODYN_BATCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
find_package(Threads REQUIRED)
robodyn_module(batch SOURCES ${ROBODYN_BATCH_SOURCES}
               DEPS common spatial model dynamics contact sim qp control scenarios
               PUBLIC_LIBS Threads::Threads)
