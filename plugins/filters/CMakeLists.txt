# filters: cloud cleaning with our own hashed-grid implementations. PCL is the reference the tests compare with
# and a peer in the benchmark; the plugin itself links none of it.
cellmap_add_plugin(filters
  SOURCES
    src/plugin.cpp
    src/cloud_checks.cpp
    src/cell_grid.cpp
    src/voxel_grid.cpp
    src/voxel_grid_node.cpp
    src/radius_outlier.cpp
    src/radius_outlier_node.cpp
    src/statistical_outlier.cpp
    src/statistical_outlier_node.cpp
    src/mls.cpp
    src/mls_node.cpp
    src/planes.cpp
    src/planes_node.cpp
    src/crop.cpp
    src/crop_node.cpp
    src/transform.cpp
    src/transform_node.cpp
    src/merge.cpp
    src/merge_node.cpp
  LIBRARIES cellmap::kit OpenMP::OpenMP_CXX fmt::fmt)
# MLS weighs neighbours with glibc's vector exp (libmvec, part of libc6) on x86-64.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_link_libraries(cellmap_filters PRIVATE mvec)
endif()

find_package(PCL 1.13 QUIET COMPONENTS common io filters kdtree search surface sample_consensus segmentation)
if(PCL_FOUND)
  set(filters_pcl pcl_common pcl_filters pcl_kdtree pcl_search pcl_surface pcl_sample_consensus pcl_segmentation)
  # pcl_io only to read the test clouds in the tests.
  cellmap_add_plugin_test(filters
    SOURCES
      test/harness.cpp
      test/pcl_reference.cpp
      test/test_voxel_grid.cpp
      test/test_outliers.cpp
      test/test_mls.cpp
      test/test_planes.cpp
      test/test_geometry_nodes.cpp
      test/test_pcl_bridge.cpp
    LIBRARIES cellmap_filters cellmap::testing ${filters_pcl} pcl_io OpenMP::OpenMP_CXX fmt::fmt spdlog::spdlog)
  if(TARGET test_filters)
    target_compile_definitions(test_filters PRIVATE ${PCL_DEFINITIONS})
  endif()

  if(CELLMAP_BUILD_BENCHMARKS)
    find_package(Open3D QUIET)
    add_executable(bench_filters bench/bench_filters.cpp bench/room_cloud.cpp)
    target_link_libraries(bench_filters PRIVATE cellmap_filters ${filters_pcl} benchmark::benchmark OpenMP::OpenMP_CXX)
    target_compile_definitions(bench_filters PRIVATE ${PCL_DEFINITIONS})
    if(Open3D_FOUND)
      target_link_libraries(bench_filters PRIVATE Open3D::Open3D)
      target_compile_definitions(bench_filters PRIVATE CELLMAP_BENCH_OPEN3D=1)
    endif()
  endif()
endif()

if(TARGET cellmap)
  cellmap_add_fixtures(filters.graphs ${CMAKE_CURRENT_SOURCE_DIR}/test/graphs)
endif()
