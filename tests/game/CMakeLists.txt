skitter_add_test(skitter_game_tests
  SOURCES
    autopilot_test.cpp
    climbing_demo_test.cpp
    follow_camera_test.cpp
    game_options_test.cpp
    input_script_test.cpp
    input_state_test.cpp
    solid_faces_test.cpp
    surface_steering_test.cpp
  DEPENDS skitter_game_lib)

if(NOT SKITTER_HAVE_GRAPHICS)
  return()
endif()
skitter_add_test(skitter_game_render_tests
  SOURCES
    contact_sheet_test.cpp
    creature_session_test.cpp
    game_session_test.cpp
    overlay_test.cpp
    world_scene_test.cpp
  DEPENDS skitter_game_render)
target_include_directories(skitter_game_render_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/render)
target_compile_definitions(skitter_game_render_tests PRIVATE
  SKITTER_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
  SKITTER_CREATURES_DIR="${PROJECT_SOURCE_DIR}/assets/creatures")

# A warmed-up session with a crowd allocates nothing per frame. Replaces the global operator new
# to count allocations, so it needs a binary of its own.
skitter_add_test(skitter_game_no_allocation_tests SOURCES game_no_allocation_test.cpp
  DEPENDS skitter_game_render)
target_include_directories(skitter_game_no_allocation_tests PRIVATE
  ${PROJECT_SOURCE_DIR}/tests/render)
target_compile_definitions(skitter_game_no_allocation_tests PRIVATE
  SKITTER_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")

# The game binary run as a user would.
skitter_add_test(skitter_game_cli_tests
  SOURCES skitter_game_test.cpp skitter_game_outputs_test.cpp skitter_game_video_test.cpp
  DEPENDS skitter::render)
target_include_directories(skitter_game_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/render)
target_compile_definitions(skitter_game_cli_tests PRIVATE
  SKITTER_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  SKITTER_RENDER_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/image_out"
  SKITTER_SCRIPT_DIR="${PROJECT_SOURCE_DIR}/game/skitter/scripts"
  SKITTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SKITTER_FFPROBE="${SKITTER_FFPROBE}")
add_dependencies(skitter_game_cli_tests skitter)
