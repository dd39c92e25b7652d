# Framework-level graph fixtures, run through the real runner.
cellmap_add_fixtures(framework.graphs ${CMAKE_CURRENT_SOURCE_DIR}/graphs)

# The fixture checker refuses unknown keys, loose or unmeasured bounds, drifted figures (docs/fixtures.md).
add_test(NAME framework.fixture_checker
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fixture_checker/check_refusals.sh $<TARGET_FILE:cellmap>)

# A third-party plugin built against the installed SDK, run by the installed runner; with PCL (which the tests
# need anyway) also the example plugin that wraps a PCL filter through the optional cellmap/pcl.hpp.
find_package(PCL 1.13 QUIET COMPONENTS common filters)
set(cellmap_sdk_test_pcl "")
if(PCL_FOUND)
  set(cellmap_sdk_test_pcl pcl)
else()
  message(STATUS "PCL not found: sdk.out_of_tree_plugin leaves out the PCL example plugin")
endif()
add_test(NAME sdk.out_of_tree_plugin
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sdk/out_of_tree_plugin.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${cellmap_sdk_test_pcl})
set_tests_properties(sdk.out_of_tree_plugin PROPERTIES TIMEOUT 600)
# A node missing spec(), its constructor or run() is one readable compile error from Registry::add<T>.
get_target_property(cellmap_eigen_include Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
add_test(NAME sdk.registry_asserts
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sdk/registry_asserts.sh ${CMAKE_CXX_COMPILER}
    ${PROJECT_SOURCE_DIR}/framework/sdk/include -I${cellmap_eigen_include} -DSPDLOG_FMT_EXTERNAL)
# Ports named once: a mistyped port constant, a port of the wrong kind or a value of the wrong type is one
# readable compile error (cellmap/ports.hpp).
add_test(NAME sdk.port_asserts
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sdk/port_asserts.sh ${CMAKE_CXX_COMPILER} ${PROJECT_SOURCE_DIR}/framework/sdk/include)

# The command line: an unknown command is named, with or without --help after it.
add_test(NAME cli.unknown_command COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/unknown_command.sh $<TARGET_FILE:cellmap>)

# The demo's graphs end to end, and their files opened by OctoMap's and PCL's own tools.
add_test(NAME demo.outputs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/demo/demo_outputs.sh $<TARGET_FILE:cellmap> ${PROJECT_SOURCE_DIR})
set_tests_properties(demo.outputs PROPERTIES TIMEOUT 600)

# A shipped pipeline end to end on the Panda of tests/data, through new-cell's cell and cellmap run.
add_test(NAME robots.cells COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/robots/robot_cells.sh $<TARGET_FILE:cellmap> ${PROJECT_SOURCE_DIR})
set_tests_properties(robots.cells PROPERTIES TIMEOUT 600)

# Parameters declared once: no plugin source names a parameter outside its declaration.
add_test(NAME repo.param_names_once COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/param_names_once.sh ${PROJECT_SOURCE_DIR})

# The runner names no plugin's node type: it finds the editor's files and the scene's pieces by role.
add_test(NAME repo.runner_names_no_plugin
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runner_names_no_plugin.sh $<TARGET_FILE:cellmap> ${PROJECT_SOURCE_DIR})

# README parameter tables are `cellmap describe --markdown TYPE` output, checked against the code.
add_test(NAME docs.parameter_tables
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/parameter_tables.sh $<TARGET_FILE:cellmap> ${PROJECT_SOURCE_DIR})

# Nothing in the tree names a folder outside the repository: a plain clone must pass alone.
add_test(NAME repo.stands_alone COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/no_outside_paths.sh ${PROJECT_SOURCE_DIR})

# Robustness: bad input refused with located lines (fixtures), and SIGKILL at 20 moments of a run over an
# earlier run's outputs (docs/robustness.md).
cellmap_add_fixtures(robustness.graphs ${CMAKE_CURRENT_SOURCE_DIR}/robustness/graphs)
add_test(NAME robustness.sigkill
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/robustness/sigkill.sh $<TARGET_FILE:cellmap> ${PROJECT_SOURCE_DIR})
set_tests_properties(robustness.sigkill PROPERTIES TIMEOUT 900)
# SIGKILL of `cellmap serve` during saves: the cell files are as before the save or as after it, never mixed.
add_test(NAME robustness.serve_sigkill
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/robustness/serve_sigkill.sh $<TARGET_FILE:cellmap> ${PROJECT_SOURCE_DIR})
set_tests_properties(robustness.serve_sigkill PROPERTIES TIMEOUT 900)
add_test(NAME robustness.include_chain
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/robustness/include_chain.sh $<TARGET_FILE:cellmap> ${PROJECT_SOURCE_DIR})
add_test(NAME robustness.big_graph
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/robustness/big_graph.sh $<TARGET_FILE:cellmap> ${PROJECT_SOURCE_DIR} 10000)

# The node cache on disk (`cellmap run --cache DIR`): a second run hits and writes the same bytes; damaged entries
# are misses with a warning (docs/graphs.md).
add_test(NAME cache.disk COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cache/disk_cache.sh $<TARGET_FILE:cellmap> ${PROJECT_SOURCE_DIR})
set_tests_properties(cache.disk PROPERTIES TIMEOUT 600)
