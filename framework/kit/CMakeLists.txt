# The kit: geometry and readers plugins share (a plugin cannot link another plugin). Plugins link cellmap::kit;
# it is installed with the SDK, so out-of-tree plugins get it from find_package(cellmap) too.
find_package(PNG REQUIRED)
add_library(cellmap_kit SHARED
  src/kdtree.cpp
  src/image_io.cpp
  src/icp.cpp
  src/pose_yaml.cpp
  src/base_frame.cpp
  src/hl2ss_calibration.cpp
  src/robot_shapes.cpp
  src/triangle_bvh.cpp
  src/stream_recorder.cpp
  src/tar.cpp)
add_library(cellmap::kit ALIAS cellmap_kit)
target_include_directories(cellmap_kit PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(cellmap_kit PUBLIC cellmap_sdk PRIVATE fmt::fmt yaml-cpp PNG::PNG)
set_target_properties(cellmap_kit PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0 EXPORT_NAME kit)
install(TARGETS cellmap_kit EXPORT cellmapTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/cellmap DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

if(CELLMAP_BUILD_TESTS)
  add_executable(test_kit test/test_kdtree.cpp test/test_icp.cpp test/test_triangle_bvh.cpp
    test/test_stream_recorder.cpp)
  target_link_libraries(test_kit PRIVATE cellmap_kit OpenMP::OpenMP_CXX GTest::gtest_main)
  add_test(NAME kit COMMAND test_kit WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()

if(CELLMAP_BUILD_BENCHMARKS)
  find_package(PCL 1.13 QUIET COMPONENTS common io)
  find_path(CELLMAP_NANOFLANN_INCLUDE nanoflann.hpp)
  if(PCL_FOUND AND CELLMAP_NANOFLANN_INCLUDE)
    # Ours against Debian's nanoflann (libnanoflann-dev), on the same clouds in the same run.
    add_executable(bench_kdtree bench/bench_kdtree.cpp)
    target_include_directories(bench_kdtree PRIVATE ${CELLMAP_NANOFLANN_INCLUDE} ${PCL_INCLUDE_DIRS})
    target_link_libraries(bench_kdtree PRIVATE cellmap_kit pcl_common pcl_io)
  endif()
endif()
