cellmap_add_plugin(eval
  SOURCES src/plugin.cpp src/cloud_distance.cpp src/cloud_distance_node.cpp src/objects.cpp
          src/voxel_eval.cpp src/voxels_node.cpp src/robot_inside.cpp src/referencing.cpp src/referencing_node.cpp
          src/report.cpp src/report_node.cpp src/map_agreement.cpp
  LIBRARIES cellmap::kit yaml-cpp octomap octomath OpenMP::OpenMP_CXX spdlog::spdlog nlohmann_json::nlohmann_json)
target_include_directories(cellmap_eval PUBLIC ${OCTOMAP_INCLUDE_DIRS})

cellmap_add_plugin_test(eval
  SOURCES test/test_eval.cpp test/test_robot_inside.cpp test/test_map_agreement.cpp
  LIBRARIES cellmap_eval cellmap::kit octomap octomath)

cellmap_add_fixtures(eval.graphs ${CMAKE_CURRENT_SOURCE_DIR}/test/graphs)

if(CELLMAP_BUILD_BENCHMARKS)
  add_executable(bench_eval bench/bench_eval.cpp)
  target_link_libraries(bench_eval PRIVATE cellmap_eval benchmark::benchmark)
endif()
