# io: file readers and writers written here, so the plugin loads without PCL's VTK-heavy pcl_io.
find_package(PCL 1.13 QUIET COMPONENTS common io)
find_package(EXPAT REQUIRED)  # the XML section of E57 files

# Every source in src/ (a new cloud format is a file there and its entry in src/cloud_formats.cpp).
file(GLOB io_sources CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} src/*.cpp)
cellmap_add_plugin(io
  SOURCES ${io_sources}
  LIBRARIES octomap octomath EXPAT::EXPAT OpenMP::OpenMP_CXX fmt::fmt cellmap::kit)

# PCL is linked by the tests only, as the reference the readers are checked against.
cellmap_add_plugin_test(io
  SOURCES
    test/helpers.cpp
    test/test_lzf.cpp
    test/test_pcd.cpp
    test/test_ply.cpp
    test/test_xyz.cpp
    test/test_e57.cpp
    test/test_mesh.cpp
    test/test_octomap.cpp
    test/test_tools.cpp
    test/test_corrupt.cpp
    test/test_nodes.cpp
    test/test_cloud_formats.cpp
    test/test_header_claims.cpp
  LIBRARIES cellmap_io cellmap::testing pcl_common pcl_io octomap octomath spdlog::spdlog fmt::fmt)
if(TARGET test_io)
  target_include_directories(test_io PRIVATE ${PCL_INCLUDE_DIRS})
  target_compile_definitions(test_io PRIVATE ${PCL_DEFINITIONS})
endif()

cellmap_add_fixtures(io.graphs ${CMAKE_CURRENT_SOURCE_DIR}/test/graphs)
if(CELLMAP_BUILD_TESTS)
  # E57 files of other writers, checked against what their writers declared and where they put the points.
  add_test(NAME io.e57_outside_writers
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/e57_outside_writers.sh $<TARGET_FILE:cellmap> ${PROJECT_SOURCE_DIR})
endif()

if(CELLMAP_BUILD_BENCHMARKS)
  add_executable(bench_io bench/bench_io.cpp)
  target_link_libraries(bench_io PRIVATE cellmap_io pcl_common pcl_io benchmark::benchmark)
  target_include_directories(bench_io PRIVATE ${PCL_INCLUDE_DIRS})
  target_compile_definitions(bench_io PRIVATE ${PCL_DEFINITIONS})
endif()
