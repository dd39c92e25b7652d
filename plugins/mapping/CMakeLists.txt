# robin_map: the fuser's voxel reduction (voxel_means.hpp) hashes every point of the walk.
# Ceres: the fuser's joint alignment of a walk's frames (joint_align.cpp).
find_package(Ceres REQUIRED)
find_package(tsl-robin-map REQUIRED GLOBAL)  # GLOBAL: tests/fuzz links the plugin's libraries by name
cellmap_add_plugin(mapping
  SOURCES
    src/plugin.cpp
    src/binomial.cpp
    src/mesh_sampling.cpp
    src/mesh_sampler_node.cpp
    src/text_lines.cpp
    src/pose_files.cpp
    src/ray_tables.cpp
    src/frame_store.cpp
    src/stream_recorder.cpp
    src/read_stream_recorder_node.cpp
    src/hl2ss_reader.cpp
    src/read_hl2ss_node.cpp
    src/tum_reader.cpp
    src/read_tum_node.cpp
    src/depth_readers.cpp
    src/depth_folder_reader.cpp
    src/read_depth_folder_node.cpp
    src/voxel_map.cpp
    src/voxel_means.cpp
    src/scan_views.cpp
    src/icp.cpp
    src/joint_align.cpp
    src/range_bias.cpp
    src/floor_fit.cpp
    src/depth_fusion.cpp
    src/depth_fuser_node.cpp
    src/depth_fuser_live.cpp
    src/take_frames_node.cpp
    src/paced_release.cpp
  LIBRARIES OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json fmt::fmt tsl::robin_map Ceres::ceres)
# Its headers hold the kit's types (the hl2ss calibration).
target_link_libraries(cellmap_mapping PUBLIC cellmap::kit)
# Nothing here reads errno or traps on floating-point exceptions; with both assumed, the compiler vectorises the
# sampler's area pass (square roots and selects). Neither changes a computed value.
target_compile_options(cellmap_mapping PRIVATE -fno-math-errno -fno-trapping-math)

# zlib: the header tests forge a PNG header and make its CRC right.
find_package(ZLIB REQUIRED)
# PCL's k-d tree is the independent judge of "frames agree" in the fusion tests; the plugin itself never uses PCL.
find_package(PCL 1.13 QUIET COMPONENTS common kdtree)
cellmap_add_plugin_test(mapping
  SOURCES
    test/test_util.cpp
    test/test_mesh_sampling.cpp
    test/test_binomial.cpp
    test/test_ray_tables.cpp
    test/test_rgbd_readers.cpp
    test/test_depth_fusion.cpp
    test/test_range_bias.cpp
    test/test_joint_align.cpp
    test/test_bad_input.cpp
    test/test_header_claims.cpp
  LIBRARIES cellmap_mapping cellmap::testing ZLIB::ZLIB OpenMP::OpenMP_CXX pcl_common pcl_kdtree fmt::fmt)
if(TARGET test_mapping)
  target_include_directories(test_mapping PRIVATE ${PCL_INCLUDE_DIRS})
endif()

if(TARGET cellmap)
  cellmap_add_fixtures(mapping.graphs ${CMAKE_CURRENT_SOURCE_DIR}/test/graphs)
endif()

if(CELLMAP_BUILD_BENCHMARKS)
  find_package(Open3D QUIET)
  add_executable(bench_mapping bench/bench_mapping.cpp)
  target_link_libraries(bench_mapping PRIVATE cellmap_mapping benchmark::benchmark OpenMP::OpenMP_CXX fmt::fmt)
  if(Open3D_FOUND)
    target_link_libraries(bench_mapping PRIVATE Open3D::Open3D)
    target_compile_definitions(bench_mapping PRIVATE MAPPING_HAVE_OPEN3D=1)
  endif()
endif()

# cellmap live following a recording (the readers' pace): the last pass equals the batch run; the person's end; refusals.
if(TARGET cellmap AND CELLMAP_BUILD_TESTS)
  add_test(NAME mapping.live_replay COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/live_replay.sh $<TARGET_FILE:cellmap>
    ${PROJECT_SOURCE_DIR})
  set_tests_properties(mapping.live_replay PROPERTIES TIMEOUT 600)
endif()
