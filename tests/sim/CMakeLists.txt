skitter_add_test(skitter_sim_tests
  SOURCES
    response_command_test.cpp
    walk_command_test.cpp
    walk_path_test.cpp
  DEPENDS skitter_sim_lib)
add_dependencies(skitter_sim_tests skitter-sim)
