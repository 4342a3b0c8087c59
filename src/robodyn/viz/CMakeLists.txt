# Module viz: MeshCat-protocol scene server (Boost.Beast + msgpack-c) with the browser
# client from web/ built into the library.
#
# The client is bundled at build time: package.json and package-lock.json are copied into
# the build tree, `npm ci` installs three, @msgpack/msgpack, esbuild and playwright-core
# there (nothing is written into the source tree), and esbuild bundles web/src/index.js into
# main.min.js, which web_assets.cc embeds with .incbin. Without npm the library still builds,
# with a placeholder bundle that says so.
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)

option(ROBODYN_VIZ_WEB "Build the viz browser client with npm and esbuild" ON)
find_program(ROBODYN_NPM npm)
find_program(ROBODYN_NODE node)

set(VIZ_WEB_SRC ${CMAKE_CURRENT_SOURCE_DIR}/web)
set(VIZ_WEB_BIN ${CMAKE_CURRENT_BINARY_DIR}/web)
set(VIZ_BUNDLE ${VIZ_WEB_BIN}/main.min.js)
file(GLOB VIZ_WEB_SOURCES CONFIGURE_DEPENDS ${VIZ_WEB_SRC}/src/*.js)

if(ROBODYN_VIZ_WEB AND ROBODYN_NPM AND ROBODYN_NODE)
  # The folder must exist before the first command runs in it (Ninja makes it, Make does not).
  file(MAKE_DIRECTORY ${VIZ_WEB_BIN})
  add_custom_command(
    OUTPUT ${VIZ_WEB_BIN}/npm-ci.stamp
    COMMAND ${CMAKE_COMMAND} -E make_directory ${VIZ_WEB_BIN}
    COMMAND ${CMAKE_COMMAND} -E copy ${VIZ_WEB_SRC}/package.json ${VIZ_WEB_SRC}/package-lock.json ${VIZ_WEB_BIN}/
    COMMAND ${ROBODYN_NPM} ci --ignore-scripts --no-audit --no-fund --loglevel=error
    COMMAND ${CMAKE_COMMAND} -E touch ${VIZ_WEB_BIN}/npm-ci.stamp
    DEPENDS ${VIZ_WEB_SRC}/package.json ${VIZ_WEB_SRC}/package-lock.json
    WORKING_DIRECTORY ${VIZ_WEB_BIN}
    COMMENT "viz: npm ci (three, @msgpack/msgpack, esbuild, playwright-core)"
    VERBATIM)
  add_custom_command(
    OUTPUT ${VIZ_BUNDLE}
    COMMAND ${CMAKE_COMMAND} -E env NODE_PATH=${VIZ_WEB_BIN}/node_modules
            ${VIZ_WEB_BIN}/node_modules/.bin/esbuild ${VIZ_WEB_SRC}/src/index.js
            --bundle --minify --format=iife --global-name=RobodynViewer --target=es2020
            --legal-comments=eof --log-level=warning --outfile=${VIZ_BUNDLE}
    DEPENDS ${VIZ_WEB_BIN}/npm-ci.stamp ${VIZ_WEB_SOURCES}
    WORKING_DIRECTORY ${VIZ_WEB_SRC}
    COMMENT "viz: bundling the browser client with esbuild"
    VERBATIM)
  set(ROBODYN_VIZ_HAVE_WEB ON CACHE INTERNAL "")
else()
  message(WARNING "viz: npm/node not found or ROBODYN_VIZ_WEB=OFF: the viewer page will say the client is missing")
  file(WRITE ${VIZ_BUNDLE} "/* ROBODYN_PLACEHOLDER_BUNDLE */ var RobodynViewer={start:function(){document.body.textContent='robodyn was built without npm: no browser client';},start_static:function(){document.body.textContent='no browser client';}};\n")
  set(ROBODYN_VIZ_HAVE_WEB OFF CACHE INTERNAL "")
endif()
add_custom_target(robodyn_viz_web DEPENDS ${VIZ_BUNDLE})
set(ROBODYN_VIZ_WEB_DIR ${VIZ_WEB_BIN} CACHE INTERNAL "Build folder of the viz web client (node_modules, bundle)")

file(GLOB ROBODYN_VIZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
# The scene server needs only common; the robot-facing part (MechanismVisualizer) needs model
# and dynamics.
robodyn_module(viz SOURCES ${ROBODYN_VIZ_SOURCES} DEPS common spatial model dynamics
               PUBLIC_LIBS Boost::headers Threads::Threads)
target_compile_definitions(robodyn_viz PRIVATE MSGPACK_NO_BOOST
                           "ROBODYN_VIZ_BUNDLE_FILE=\"${VIZ_BUNDLE}\"" "ROBODYN_VIZ_PAGE_FILE=\"${VIZ_WEB_SRC}/index.html\"")
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/web_assets.cc PROPERTIES
                            OBJECT_DEPENDS "${VIZ_BUNDLE};${VIZ_WEB_SRC}/index.html")
add_dependencies(robodyn_viz robodyn_viz_web)
# GCC 12 reports false "maybe uninitialized" positives inside std::variant moves.
target_compile_options(robodyn_viz PRIVATE -Wno-maybe-uninitialized)
