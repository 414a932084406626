# `tether monitor`: the store, the decimator, replay, the live DDS source and the HTTP server,
# with the dashboard (uPlot, bundled by esbuild from npm at build time) embedded.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_program(NPM npm)
if(NOT NPM)
  message(FATAL_ERROR "npm not found: run tools/setup.sh (it installs nodejs and npm)")
endif()

# The front end: npm ci into the build tree (never into the sources), then one bundle.
# No WORKING_DIRECTORY: Makefiles `cd` into it before the first command could create it (Ninja
# happens to create it, as the parent of an output), so the folder is made by the first
# command and npm runs in it through `-E chdir`.
set(web_src ${CMAKE_CURRENT_SOURCE_DIR}/web)
set(web_bin ${CMAKE_BINARY_DIR}/web)
add_custom_command(
  OUTPUT ${web_bin}/node_modules/.package-lock.json
  COMMAND ${CMAKE_COMMAND} -E make_directory ${web_bin}
  COMMAND ${CMAKE_COMMAND} -E copy ${web_src}/package.json ${web_src}/package-lock.json ${web_bin}/
  COMMAND ${CMAKE_COMMAND} -E chdir ${web_bin} ${NPM} ci --no-audit --no-fund --loglevel=error
  DEPENDS ${web_src}/package.json ${web_src}/package-lock.json
  COMMENT "npm ci: the dashboard's packages (uPlot, esbuild, playwright-core)")
add_custom_command(
  OUTPUT ${web_bin}/dist/app.js ${web_bin}/dist/app.css
  COMMAND ${CMAKE_COMMAND} -E env NODE_PATH=${web_bin}/node_modules
          ${web_bin}/node_modules/.bin/esbuild ${web_src}/src/app.js --bundle --minify
          --format=iife --log-level=warning --outdir=${web_bin}/dist
  DEPENDS ${web_bin}/node_modules/.package-lock.json ${web_src}/src/app.js ${web_src}/src/style.css
  COMMENT "esbuild: the dashboard bundle")
add_custom_command(
  OUTPUT ${web_bin}/assets.cpp
  COMMAND ${CMAKE_COMMAND} -DOUT=${web_bin}/assets.cpp
          "-DFILES=/index.html=text/html=${web_src}/src/index.html|/app.js=application/javascript=${web_bin}/dist/app.js|/app.css=text/css=${web_bin}/dist/app.css"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS ${web_bin}/dist/app.js ${web_bin}/dist/app.css ${web_src}/src/index.html
          ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  COMMENT "Embedding the dashboard"
  VERBATIM)

add_library(tether_monitor
  stream_ring.cpp
  stream_plan.cpp
  decimator.cpp
  monitor_store.cpp
  replay_loader.cpp
  live_source.cpp
  monitor_server.cpp
  ${web_bin}/assets.cpp
)
target_link_libraries(tether_monitor PUBLIC tether_dds PRIVATE PkgConfig::HTTPLIB)
