# The game's logic that needs no GPU: input, scripts, camera, autopilot, world geometry. Tested on
# its own, and used by skitter-sim for the demo course.
add_library(skitter_game_lib STATIC
  autopilot.cpp
  follow_camera.cpp
  game_options.cpp
  input_script.cpp
  input_state.cpp
  solid_faces.cpp
  surface_steering.cpp
  world_geometry.cpp)
target_include_directories(skitter_game_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(skitter_game_lib PUBLIC skitter::cli skitter::anim skitter::physics skitter::core)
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
# skitter_spider_asset (game/spider_asset) generates meshes for creature files the built-in glbs
# do not fit.
target_link_libraries(skitter_game_render PUBLIC skitter_game_lib skitter::model skitter::rig
                      PRIVATE skitter_spider_asset skitter_frame_output glfw)
# The game finds its assets relative to its own executable, at the install layout's
# <bindir>/../share/skitter/assets; the build tree gets a copy in the same place beside bin/, so one
# rule serves a build and an install.
file(RELATIVE_PATH asset_dir_from_exe ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/skitter/assets)
target_compile_definitions(skitter_game_render PRIVATE
  SKITTER_ASSET_DIR_FROM_EXE="${asset_dir_from_exe}")
target_include_directories(skitter_game_render PRIVATE ${SKITTER_IMGUI_INCLUDE_DIR})
skitter_set_warnings(skitter_game_render)

add_executable(skitter main.cpp)
target_link_libraries(skitter PRIVATE skitter_game_render)
skitter_set_warnings(skitter)

set(game_assets
  ${PROJECT_SOURCE_DIR}/assets/spider_4legs.glb
  ${PROJECT_SOURCE_DIR}/assets/spider_6legs.glb
  ${PROJECT_SOURCE_DIR}/assets/spider_8legs.glb)
if(CMAKE_RUNTIME_OUTPUT_DIRECTORY)
  set(game_bin_dir ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
else()
  set(game_bin_dir ${CMAKE_CURRENT_BINARY_DIR})
endif()
cmake_path(ABSOLUTE_PATH asset_dir_from_exe BASE_DIRECTORY ${game_bin_dir} NORMALIZE
           OUTPUT_VARIABLE build_asset_dir)
set(build_assets "")
foreach(asset IN LISTS game_assets)
  cmake_path(GET asset FILENAME name)
  list(APPEND build_assets ${build_asset_dir}/${name})
endforeach()
add_custom_command(OUTPUT ${build_assets}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${build_asset_dir}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${game_assets} ${build_asset_dir}
  DEPENDS ${game_assets}
  COMMENT "Copying the spider glbs beside bin/")
add_custom_target(skitter_game_assets ALL DEPENDS ${build_assets})
add_dependencies(skitter skitter_game_assets)

install(TARGETS skitter RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${game_assets} DESTINATION ${CMAKE_INSTALL_DATADIR}/skitter/assets)
