# The walk course, metrics and CLI plumbing as a library, so tests can exercise them directly.
add_library(skitter_sim_lib STATIC
  climb_room.cpp
  creature_args.cpp
  crowd_command.cpp
  response_command.cpp
  skinned_feet.cpp
  svg_plot.cpp
  walk_command.cpp
  walk_metrics.cpp
  walk_path.cpp)
target_include_directories(skitter_sim_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(skitter_sim_lib PUBLIC skitter::cli skitter_game_lib skitter::rig skitter::anim skitter::physics skitter::core)
skitter_set_warnings(skitter_sim_lib)

add_executable(skitter-sim main.cpp)
target_link_libraries(skitter-sim PRIVATE skitter_sim_lib)
skitter_set_warnings(skitter-sim)
install(TARGETS skitter-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
