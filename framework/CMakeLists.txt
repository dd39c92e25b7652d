# The SDK: what a plugin links. Data types, parameters, errors and the Context/Registry interfaces.
add_library(cellmap_sdk SHARED
  sdk/src/error.cpp
  sdk/src/params.cpp
  sdk/src/types_geometry.cpp
  sdk/src/types_cell.cpp
  sdk/src/yaml_reader.cpp
  sdk/src/yaml_budget.cpp
  sdk/src/bind.cpp
  sdk/src/roles.cpp)
add_library(cellmap::sdk ALIAS cellmap_sdk)
target_include_directories(cellmap_sdk PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/sdk/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(cellmap_sdk PUBLIC Eigen3::Eigen spdlog::spdlog fmt::fmt yaml-cpp PRIVATE octomap)
set_target_properties(cellmap_sdk PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0 EXPORT_NAME sdk)

# The engine: graph loading, validation, plugin loading, execution, reports. Only the runner links it.
file(GLOB cellmap_engine_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/engine/src/*.cpp)
add_library(cellmap_engine SHARED ${cellmap_engine_sources})
add_library(cellmap::engine ALIAS cellmap_engine)
target_include_directories(cellmap_engine PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/engine/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/engine/src)
target_link_libraries(cellmap_engine PUBLIC cellmap_sdk PRIVATE yaml-cpp nlohmann_json::nlohmann_json octomap
  Threads::Threads ${CMAKE_DL_LIBS})
target_compile_definitions(cellmap_engine PRIVATE
  CELLMAP_PLUGIN_RELDIR="${CELLMAP_PLUGIN_SUBDIR}")
set_target_properties(cellmap_engine PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0 EXPORT_NAME engine
  INSTALL_RPATH "$ORIGIN")

install(TARGETS cellmap_sdk cellmap_engine EXPORT cellmapTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY sdk/include/cellmap engine/include/cellmap DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT cellmapTargets NAMESPACE cellmap:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cellmap)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/cellmapConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/cellmapConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cellmap)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/cellmapConfigVersion.cmake
  COMPATIBILITY ExactVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/cellmapConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/cellmapConfigVersion.cmake
  cmake/cellmap_plugin.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cellmap)

add_subdirectory(kit)
add_subdirectory(testing)

if(CELLMAP_BUILD_TESTS)
  add_subdirectory(test)
endif()
