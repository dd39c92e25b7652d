cellmap_add_plugin(occupancy
  SOURCES
    src/plugin.cpp
    src/key_table.cpp
    src/tree_ops.cpp
    src/build.cpp
    src/pad.cpp
    src/edits_io.cpp
    src/edits_apply.cpp
    src/zone_clear.cpp
    src/build_node.cpp
    src/pad_node.cpp
    src/read_edits_node.cpp
    src/write_edits_node.cpp
    src/edit_node.cpp
    src/publish_map.cpp
    src/apply_zones_node.cpp
    src/coverage_grid.cpp
    src/coverage_cast.cpp
    src/coverage_measure.cpp
    src/coverage_standpoints.cpp
    src/coverage_level.cpp
    src/coverage_node.cpp
  LIBRARIES octomap octomath yaml-cpp fmt::fmt OpenMP::OpenMP_CXX cellmap::kit)
# The tests include OctoMap's headers and link it to compare with the real library.
target_link_libraries(cellmap_occupancy PUBLIC octomap octomath)

cellmap_add_plugin_test(occupancy
  SOURCES
    test/test_build.cpp
    test/test_pad.cpp
    test/test_edits.cpp
    test/test_zones_clear.cpp
    test/test_tools.cpp
    test/test_coverage.cpp
  LIBRARIES cellmap_occupancy octomap octomath cellmap::kit)

cellmap_add_fixtures(occupancy.graphs ${CMAKE_CURRENT_SOURCE_DIR}/test/graphs)

if(CELLMAP_BUILD_BENCHMARKS)
  add_executable(bench_occupancy bench/bench_occupancy.cpp)
  target_link_libraries(bench_occupancy PRIVATE cellmap_occupancy octomap octomath benchmark::benchmark)
endif()
