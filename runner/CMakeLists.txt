add_executable(cellmap main.cpp new_cell.cpp)
# new-cell includes the shipped pipelines: from the install's share/cellmap/graphs, else from this source tree.
# (On this one file only: the path differs between checkouts, and the compile cache keys on it.)
set_source_files_properties(new_cell.cpp PROPERTIES COMPILE_DEFINITIONS CELLMAP_SOURCE_GRAPHS="${PROJECT_SOURCE_DIR}/graphs")
target_link_libraries(cellmap PRIVATE cellmap_engine CLI11::CLI11)
set_target_properties(cellmap PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS cellmap RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/graphs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/cellmap/graphs)
