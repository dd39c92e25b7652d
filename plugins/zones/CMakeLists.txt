cellmap_add_plugin(zones
  SOURCES
    src/plugin.cpp
    src/read_node.cpp
    src/write_node.cpp
    src/export_moveit_node.cpp
    src/stage_text.cpp
    src/zone_read.cpp
    src/zone_write.cpp
    src/moveit_scene.cpp
  LIBRARIES yaml-cpp fmt::fmt cellmap::kit)

cellmap_add_plugin_test(zones
  SOURCES test/test_zones.cpp test/test_scene.cpp
  LIBRARIES cellmap_zones)

cellmap_add_fixtures(zones.graphs ${CMAKE_CURRENT_SOURCE_DIR}/test/graphs)
