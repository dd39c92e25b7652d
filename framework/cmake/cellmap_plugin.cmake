# cellmap_add_plugin(NAME SOURCES src... [LIBRARIES lib...])
#   Builds the plugin library libcellmap_NAME.so into the plugin folder the runner searches. It is an ordinary
#   shared library, so the plugin's own tests can link it and call its functions directly. Its target is listed
#   in the global property CELLMAP_PLUGIN_TARGETS (the in-tree `runtime` target builds them all).
# cellmap_add_plugin_test(NAME SOURCES src... [LIBRARIES lib...])
#   A GoogleTest executable registered with CTest (run from the source tree's root, so tests/data resolves).
# cellmap_add_fixtures(NAME DIR)
#   Registers `cellmap check DIR` as a CTest test: every *.fixture.yaml in DIR runs through the real runner.
# Used in-tree and, installed, by third-party plugins (find_package(cellmap)).
function(cellmap_add_plugin name)
  cmake_parse_arguments(P "" "" "SOURCES;LIBRARIES" ${ARGN})
  set(target cellmap_${name})
  add_library(${target} SHARED ${P_SOURCES})
  set_property(GLOBAL APPEND PROPERTY CELLMAP_PLUGIN_TARGETS ${target})
  if(TARGET cellmap_sdk)
    target_link_libraries(${target} PUBLIC cellmap_sdk)
  else()
    target_link_libraries(${target} PUBLIC cellmap::sdk)
  endif()
  target_link_libraries(${target} PRIVATE ${P_LIBRARIES})
  target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
  # A symbol left undefined would only fail at dlopen, in front of a user: make it fail the link instead.
  target_link_options(${target} PRIVATE -Wl,--no-undefined)
  if(NOT CELLMAP_PLUGIN_OUTPUT_DIR)
    set(CELLMAP_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/plugins)
  endif()
  set_target_properties(${target} PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${CELLMAP_PLUGIN_OUTPUT_DIR}
    CXX_VISIBILITY_PRESET default
    INSTALL_RPATH "$ORIGIN/../..")
  if(CELLMAP_PLUGIN_SUBDIR)
    install(TARGETS ${target} LIBRARY DESTINATION ${CELLMAP_PLUGIN_SUBDIR})
  endif()
endfunction()

function(cellmap_add_plugin_test name)
  cmake_parse_arguments(P "" "" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT CELLMAP_BUILD_TESTS)
    return()
  endif()
  add_executable(test_${name} ${P_SOURCES})
  target_link_libraries(test_${name} PRIVATE ${P_LIBRARIES} GTest::gtest_main)
  add_test(NAME ${name} COMMAND test_${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "CELLMAP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

function(cellmap_add_fixtures name dir)
  if(NOT CELLMAP_BUILD_TESTS)
    return()
  endif()
  if(TARGET cellmap)
    set(runner $<TARGET_FILE:cellmap>)
  else()
    set(runner ${CELLMAP_RUNNER})
  endif()
  add_test(NAME ${name} COMMAND ${runner} check ${dir} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()
