# robot: URDF model, seed pose, registration of the robot into the map (ICP + Ceres), self-filter.
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)
find_package(Ceres REQUIRED)

cellmap_add_plugin(robot
  SOURCES
    src/plugin.cpp
    src/mesh_io.cpp
    src/uri.cpp
    src/urdf_load.cpp
    src/kinematics.cpp
    src/sampling.cpp
    src/icp.cpp
    src/grid_search.cpp
    src/support.cpp
    src/attached_parts.cpp
    src/refine.cpp
    src/registration.cpp
    src/rival.cpp
    src/verdict.cpp
    src/see_through.cpp
    src/joint_fit.cpp
    src/self_filter.cpp
    src/model_node.cpp
    src/seed_node.cpp
    src/register_node.cpp
    src/self_filter_node.cpp
    src/pose_writer.cpp
    src/write_pose_node.cpp
    src/clear_self_node.cpp
  LIBRARIES
    urdfdom::urdfdom_model assimp::assimp Ceres::ceres yaml-cpp
    OpenMP::OpenMP_CXX fmt::fmt)
# The self-volume test (cellmap/kit/robot_volume.hpp) reads OctoMap trees.
target_link_libraries(cellmap_robot PUBLIC octomap octomath)
# Its headers (icp.hpp) hold the kit's k-d tree.
target_link_libraries(cellmap_robot PUBLIC cellmap::kit)
target_include_directories(cellmap_robot PUBLIC ${OCTOMAP_INCLUDE_DIRS})

cellmap_add_plugin_test(robot
  SOURCES
    test/synthetic_cell.cpp
    test/model_test.cpp
    test/seed_test.cpp
    test/register_test.cpp
    test/self_filter_test.cpp
    test/pose_volume_test.cpp
    test/see_through_test.cpp
    test/joint_fit_test.cpp
  LIBRARIES cellmap_robot cellmap::testing)
if(TARGET test_robot)
  target_include_directories(test_robot PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/test)
endif()

if(TARGET cellmap OR CELLMAP_RUNNER)
  cellmap_add_fixtures(robot.graphs ${CMAKE_CURRENT_SOURCE_DIR}/test/graphs)
endif()
# The robot corpus end to end: each fixture simulates its robot's cell, writes it with `cellmap new-cell` and runs
# the shipped pipeline (test/corpus/README.md).
if(CELLMAP_BUILD_TESTS AND TARGET cellmap)
  file(GLOB corpus_fixtures CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/corpus/fixtures/*.fixture.yaml)
  foreach(fixture ${corpus_fixtures})
    get_filename_component(name ${fixture} NAME)
    string(REPLACE ".fixture.yaml" "" name ${name})
    add_test(NAME robot.corpus.${name}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test/corpus/run_fixture.sh $<TARGET_FILE:cellmap> ${fixture})
  endforeach()
endif()

if(CELLMAP_BUILD_BENCHMARKS)
  # PCL's registration headers are heavy (15 s, 900 MB per unit): only the benchmark includes them.
  find_package(PCL 1.13 REQUIRED COMPONENTS common kdtree search registration)
  add_executable(bench_robot bench/bench_register.cpp test/synthetic_cell.cpp)
  target_include_directories(bench_robot PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/test ${PCL_INCLUDE_DIRS})
  target_compile_definitions(bench_robot PRIVATE ${PCL_DEFINITIONS})
  target_link_libraries(bench_robot PRIVATE cellmap_robot pcl_common pcl_kdtree pcl_search pcl_registration
    benchmark::benchmark)
  # The trial matrix: maps from the simulator (sim plugin) and the mesh sampler (mapping plugin), in process.
  add_executable(bench_robot_trials bench/bench_trials.cpp bench/sim_maps.cpp test/synthetic_cell.cpp)
  target_include_directories(bench_robot_trials PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/test ${PCL_INCLUDE_DIRS})
  target_compile_definitions(bench_robot_trials PRIVATE ${PCL_DEFINITIONS})
  target_link_libraries(bench_robot_trials PRIVATE cellmap_robot cellmap_sim cellmap_mapping pcl_common pcl_kdtree
    pcl_search pcl_registration)
  # robot.clear_self's volume test on the UR5's and Panda's meshes, against the loop it replaced.
  add_executable(bench_robot_volume bench/bench_volume.cpp test/synthetic_cell.cpp)
  target_include_directories(bench_robot_volume PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/test)
  target_link_libraries(bench_robot_volume PRIVATE cellmap_robot OpenMP::OpenMP_CXX)
endif()
