add_executable(skitter-view main.cpp)
target_link_libraries(skitter-view PRIVATE skitter::model skitter_frame_output skitter::cli)
skitter_set_warnings(skitter-view)
install(TARGETS skitter-view RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
