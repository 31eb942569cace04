add_executable(skitter-sim
  main.cpp
  cli_args.cpp
  response_command.cpp
  svg_plot.cpp
  walk_command.cpp)
target_link_libraries(skitter-sim PRIVATE skitter::anim skitter::core)
skitter_set_warnings(skitter-sim)
