add_executable(cellmap main.cpp new_cell.cpp replay.cpp live.cpp)
# new-cell includes the shipped pipelines: from the install's share/cellmap/graphs, else from this source tree.
# (On this one file only: the path differs between checkouts, and the compile cache keys on it.)
set_source_files_properties(new_cell.cpp PROPERTIES COMPILE_DEFINITIONS CELLMAP_SOURCE_GRAPHS="${PROJECT_SOURCE_DIR}/graphs")
target_link_libraries(cellmap PRIVATE cellmap_engine cellmap_kit CLI11::CLI11)
set_target_properties(cellmap PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS cellmap RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/graphs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/cellmap/graphs)

# `cellmap serve`: the cell editor's server (cpp-httplib: Debian ships it compiled, with a pkg-config file) and its page.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
file(GLOB cellmap_serve_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/serve/*.cpp)
target_sources(cellmap PRIVATE ${cellmap_serve_sources})
target_include_directories(cellmap PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cellmap PRIVATE PkgConfig::HTTPLIB nlohmann_json::nlohmann_json yaml-cpp octomap Threads::Threads)
target_compile_definitions(cellmap PRIVATE CELLMAP_WEB_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/web")
# The page and the one three.js build it imports, served from the install (a cell's network often has no internet).
install(DIRECTORY web/ DESTINATION ${CMAKE_INSTALL_DATADIR}/cellmap/web
  PATTERN node_modules EXCLUDE PATTERN package-lock.json EXCLUDE PATTERN package.json EXCLUDE)
install(DIRECTORY web/node_modules/three/build DESTINATION ${CMAKE_INSTALL_DATADIR}/cellmap/web/node_modules/three OPTIONAL
  FILES_MATCHING PATTERN three.module.js PATTERN three.core.js)
install(DIRECTORY web/node_modules/three/examples/jsm/controls
  DESTINATION ${CMAKE_INSTALL_DATADIR}/cellmap/web/node_modules/three/examples/jsm OPTIONAL)
