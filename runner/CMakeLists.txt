add_executable(cellmap main.cpp)
target_link_libraries(cellmap PRIVATE cellmap_engine CLI11::CLI11)
set_target_properties(cellmap PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS cellmap RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
