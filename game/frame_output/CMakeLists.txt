# The headless tools' frame sink (PNG folder, video, or --discard) with its writer thread, shared by
# the game and skitter-view. Tool code, not an engine module: the reusable pieces it strings
# together are render::PngEncoder and video::VideoWriter.
find_package(Threads REQUIRED)
add_library(skitter_frame_output STATIC frame_output.cpp)
target_include_directories(skitter_frame_output PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(skitter_frame_output PUBLIC skitter::render skitter::video skitter::core
                      PRIVATE Threads::Threads)
skitter_set_warnings(skitter_frame_output)
