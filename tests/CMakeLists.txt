# Framework-level graph fixtures, run through the real runner.
cellmap_add_fixtures(framework.graphs ${CMAKE_CURRENT_SOURCE_DIR}/graphs)
