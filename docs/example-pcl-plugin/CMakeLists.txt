# An out-of-tree cellmap plugin that wraps a PCL filter, through the SDK's optional PCL bridge (cellmap/pcl.hpp).
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<cellmap install prefix> && cmake --build build
#   cellmap --plugin-path build/plugins run graph.yaml
cmake_minimum_required(VERSION 3.16)
project(cellmap_example_pcl_plugin LANGUAGES C CXX)  # C: PCL's CMake config (through VTK) needs it
set(CMAKE_CXX_STANDARD 17)
find_package(cellmap 0.1.0 REQUIRED)
find_package(PCL 1.13 REQUIRED COMPONENTS common filters)
cellmap_add_plugin(example_pcl SOURCES src/condition.cpp src/condition_node.cpp src/plugin.cpp LIBRARIES ${PCL_LIBRARIES})
target_include_directories(cellmap_example_pcl SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(cellmap_example_pcl PRIVATE ${PCL_DEFINITIONS})
