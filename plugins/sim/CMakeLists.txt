cellmap_add_plugin(sim
  SOURCES src/plugin.cpp src/cell_node.cpp src/cell_description.cpp src/geometry.cpp src/bvh.cpp src/ray_table.cpp
          src/scene.cpp src/trajectory.cpp src/render.cpp src/stream_recorder.cpp src/spatial_mesh.cpp
          src/ground_truth.cpp src/simulate.cpp src/sensor_bias.cpp
  LIBRARIES cellmap::kit yaml-cpp OpenMP::OpenMP_CXX)

cellmap_add_plugin_test(sim
  SOURCES test/test_sim.cpp
  LIBRARIES cellmap_sim OpenMP::OpenMP_CXX)

# The tests and the benchmark simulate the demo's own cell, read from its one file.
set(sim_demo_cell CELLMAP_DEMO_CELL="${PROJECT_SOURCE_DIR}/graphs/cells/demo_cell.yaml")
if(TARGET test_sim)
  target_compile_definitions(test_sim PRIVATE ${sim_demo_cell})
endif()

cellmap_add_fixtures(sim.graphs ${CMAKE_CURRENT_SOURCE_DIR}/test/graphs)

if(CELLMAP_BUILD_BENCHMARKS)
  add_executable(bench_sim bench/bench_sim.cpp)
  target_link_libraries(bench_sim PRIVATE cellmap_sim benchmark::benchmark)
  target_compile_definitions(bench_sim PRIVATE ${sim_demo_cell})
endif()
