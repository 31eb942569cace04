# The glTF-to-renderer bridge (used by skitter-view, the game and the image tests) and skitter-view.
add_library(skitter_model_view STATIC model_view.cpp)
target_include_directories(skitter_model_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(skitter_model_view PUBLIC skitter::assets skitter::render)
skitter_set_warnings(skitter_model_view)

add_executable(skitter-view main.cpp)
target_link_libraries(skitter-view PRIVATE skitter_model_view skitter::cli)
skitter_set_warnings(skitter-view)
install(TARGETS skitter-view RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
