find_package(PNG REQUIRED)

cellmap_add_plugin(hl2ss
  SOURCES
    src/plugin.cpp
    src/socket.cpp
    src/longthrow.cpp
    src/spatial.cpp
    src/client.cpp
    src/replay_server.cpp
    src/replay_node.cpp
    src/recording_writer.cpp
    src/capture.cpp
    src/capture_params.cpp
    src/capture_node.cpp
    src/stream_node.cpp
    src/surfaces_node.cpp
  LIBRARIES PNG::PNG Threads::Threads fmt::fmt)
# Its headers hold the kit's types (the calibration).
target_link_libraries(cellmap_hl2ss PUBLIC cellmap::kit)

cellmap_add_plugin_test(hl2ss
  SOURCES test/test_protocol.cpp test/test_loopback.cpp
  LIBRARIES cellmap_hl2ss fmt::fmt)

if(TARGET cellmap)
  cellmap_add_fixtures(hl2ss.graphs ${CMAKE_CURRENT_SOURCE_DIR}/test/graphs)
endif()

# The whole path through the runner: replay a simulated cell, capture it, map both (same map expected).
if(TARGET cellmap AND CELLMAP_BUILD_TESTS)
  add_test(NAME hl2ss.replay_capture COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/replay_capture.sh $<TARGET_FILE:cellmap>
    ${PROJECT_SOURCE_DIR})
  set_tests_properties(hl2ss.replay_capture PROPERTIES TIMEOUT 600)
endif()

# cellmap live on a replayed cell: the last pass equals the batch run of the captured recording; faults; refusals.
if(TARGET cellmap AND CELLMAP_BUILD_TESTS)
  add_test(NAME hl2ss.live COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/live.sh $<TARGET_FILE:cellmap> ${PROJECT_SOURCE_DIR})
  set_tests_properties(hl2ss.live PROPERTIES TIMEOUT 900)
endif()
