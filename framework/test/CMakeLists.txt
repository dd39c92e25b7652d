add_executable(test_engine test_graph_loader.cpp test_validator.cpp test_executor.cpp test_params.cpp test_bind.cpp test_nodes.cpp
  test_node_cache.cpp test_roles.cpp)
target_link_libraries(test_engine PRIVATE cellmap_engine yaml-cpp nlohmann_json::nlohmann_json GTest::gmock GTest::gtest_main)
target_include_directories(test_engine PRIVATE ${PROJECT_SOURCE_DIR}/framework/engine/src)
add_test(NAME framework.engine COMMAND test_engine WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

if(CELLMAP_BUILD_BENCHMARKS)
  add_executable(bench_overhead ../bench/bench_overhead.cpp test_nodes.cpp)
  target_link_libraries(bench_overhead PRIVATE cellmap_engine yaml-cpp benchmark::benchmark)
  target_include_directories(bench_overhead PRIVATE ${PROJECT_SOURCE_DIR}/framework/engine/src ${CMAKE_CURRENT_SOURCE_DIR})
endif()
