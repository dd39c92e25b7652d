# libFuzzer targets for every reader (bash .ci/fuzz builds and runs them; docs/robustness.md). Configured only
# with clang and -DCELLMAP_BUILD_FUZZERS=ON. Each target compiles the plugin's own sources (object libraries made
# from the plugin targets' source lists), so the fuzzed code is the code the nodes run, instrumented for
# coverage; the plugins' shared libraries are not needed, and neither is PCL.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "CELLMAP_BUILD_FUZZERS needs clang (libFuzzer): configure with CXX=clang++-14")
endif()
# The plugins' own imported targets are scoped to their folders.
find_package(EXPAT REQUIRED)
find_package(PNG REQUIRED)
find_package(Ceres REQUIRED)  # the mapping plugin's joint alignment
add_custom_target(fuzz_all)
set(CELLMAP_FUZZ_INSTRUMENT -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)

# fuzz_objects(NAME DIR SOURCES...): the sources of a plugin, instrumented, as one object library.
function(cellmap_fuzz_objects name)
  cmake_parse_arguments(F "" "DIR" "SOURCES;LIBRARIES" ${ARGN})
  set(srcs)
  foreach(s ${F_SOURCES})
    if(NOT s MATCHES "plugin\\.cpp$")
      list(APPEND srcs ${F_DIR}/${s})
    endif()
  endforeach()
  add_library(fuzz_objects_${name} OBJECT ${srcs})
  target_include_directories(fuzz_objects_${name} PUBLIC ${F_DIR}/src)
  target_compile_options(fuzz_objects_${name} PRIVATE ${CELLMAP_FUZZ_INSTRUMENT})
  target_link_libraries(fuzz_objects_${name} PUBLIC cellmap_sdk ${F_LIBRARIES})
endfunction()

# The kit (k-d tree, ICP core, pose and calibration readers), instrumented like the plugins that link it.
get_target_property(kit_src cellmap_kit SOURCES)
cellmap_fuzz_objects(kit DIR ${PROJECT_SOURCE_DIR}/framework/kit SOURCES ${kit_src} LIBRARIES yaml-cpp fmt::fmt PNG::PNG)
target_include_directories(fuzz_objects_kit PUBLIC ${PROJECT_SOURCE_DIR}/framework/kit/include)

foreach(p io mapping occupancy zones hl2ss)
  if(NOT TARGET cellmap_${p})
    message(FATAL_ERROR "the fuzzers need plugin ${p}: leave CELLMAP_PLUGINS empty or include it")
  endif()
  get_target_property(psrc cellmap_${p} SOURCES)
  get_target_property(pdir cellmap_${p} SOURCE_DIR)
  get_target_property(plibs cellmap_${p} LINK_LIBRARIES)
  list(REMOVE_ITEM plibs cellmap_sdk cellmap::kit)
  cellmap_fuzz_objects(${p} DIR ${pdir} SOURCES ${psrc} LIBRARIES ${plibs} fuzz_objects_kit)
endforeach()

function(cellmap_fuzzer name)
  cmake_parse_arguments(F "" "" "OBJECTS;LIBRARIES" ${ARGN})
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_compile_options(fuzz_${name} PRIVATE ${CELLMAP_FUZZ_INSTRUMENT})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  foreach(o ${F_OBJECTS})
    target_link_libraries(fuzz_${name} PRIVATE fuzz_objects_${o})
  endforeach()
  target_link_libraries(fuzz_${name} PRIVATE ${F_LIBRARIES})
  target_compile_definitions(fuzz_${name} PRIVATE CELLMAP_FUZZ_DATA="${PROJECT_SOURCE_DIR}/tests/data")
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  add_dependencies(fuzz_all fuzz_${name})
endfunction()

foreach(t pcd ply obj stl e57 octomap)
  cellmap_fuzzer(${t} OBJECTS io kit)
endforeach()
# An object library's objects do not pass on through another's link: the plugins' kit objects are named here.
foreach(t pgm lut hl2ss_calibration pose_files tum_list pinhole_json)
  cellmap_fuzzer(${t} OBJECTS mapping kit)
endforeach()
# zlib's crc32: the png target makes every chunk's CRC right.
find_package(ZLIB REQUIRED)
cellmap_fuzzer(png OBJECTS mapping kit LIBRARIES ZLIB::ZLIB)
cellmap_fuzzer(edits OBJECTS occupancy kit)
cellmap_fuzzer(zones OBJECTS zones kit)
cellmap_fuzzer(seed OBJECTS kit)
cellmap_fuzzer(hl2ss_stream OBJECTS hl2ss kit)
cellmap_fuzzer(graph OBJECTS io mapping kit LIBRARIES cellmap_engine)
