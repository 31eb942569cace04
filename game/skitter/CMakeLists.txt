# The game's logic that needs no GPU: input, scripts, camera, autopilot. Tested on its own.
add_library(skitter_game_lib STATIC
  autopilot.cpp
  world_geometry.cpp
  follow_camera.cpp
  input_script.cpp
  input_state.cpp)
target_include_directories(skitter_game_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(skitter_game_lib PUBLIC skitter::anim skitter::physics skitter::core)
skitter_set_warnings(skitter_game_lib)
