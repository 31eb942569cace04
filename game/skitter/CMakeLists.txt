# The game's logic that needs no GPU: input, scripts, camera, autopilot, world geometry. Tested on
# its own, and used by skitter-sim for the demo course.
add_library(skitter_game_lib STATIC
  autopilot.cpp
  follow_camera.cpp
  game_options.cpp
  input_script.cpp
  input_state.cpp
  world_geometry.cpp)
target_include_directories(skitter_game_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(skitter_game_lib PUBLIC skitter::anim skitter::physics skitter::core)
skitter_set_warnings(skitter_game_lib)

# The rendering side of the game, and the game itself.
if(NOT SKITTER_HAVE_GRAPHICS)
  return()
endif()
find_package(glfw3 REQUIRED)
add_library(skitter_game_render STATIC
  contact_sheet.cpp
  game_app.cpp
  game_session.cpp
  overlay.cpp
  world_scene.cpp)
target_link_libraries(skitter_game_render PUBLIC skitter_game_lib skitter_model_view PRIVATE glfw)
target_compile_definitions(skitter_game_render PRIVATE SKITTER_SOURCE_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
target_include_directories(skitter_game_render PRIVATE ${SKITTER_IMGUI_INCLUDE_DIR})
skitter_set_warnings(skitter_game_render)

add_executable(skitter main.cpp)
target_link_libraries(skitter PRIVATE skitter_game_render)
skitter_set_warnings(skitter)
