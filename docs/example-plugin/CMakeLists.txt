# An out-of-tree cellmap plugin: builds against the installed SDK only.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<cellmap install prefix> && cmake --build build
#   cellmap --plugin-path build/plugins run graph.yaml
cmake_minimum_required(VERSION 3.16)
project(cellmap_example_plugin LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(cellmap 0.1.0 REQUIRED)
cellmap_add_plugin(example SOURCES src/translate.cpp src/translate_node.cpp src/zone_boxes.cpp src/zone_boxes_node.cpp
  src/plugin.cpp)
