# cellmap::testing: TestContext and make_node<T> for plugin tests; parameters go through the engine's validator.
add_library(cellmap_testing SHARED src/testing.cpp)
add_library(cellmap::testing ALIAS cellmap_testing)
target_include_directories(cellmap_testing PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(cellmap_testing PUBLIC cellmap_sdk cellmap_engine PRIVATE fmt::fmt spdlog::spdlog)
set_target_properties(cellmap_testing PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0 EXPORT_NAME testing)
install(TARGETS cellmap_testing EXPORT cellmapTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES include/cellmap/testing.hpp include/cellmap/memory_limit.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/cellmap)
