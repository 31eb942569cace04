skitter_add_test(skitter_sim_tests
  SOURCES
    climb_walk_test.cpp
    crowd_command_test.cpp
    sim_outputs_test.cpp
    response_command_test.cpp
    walk_command_test.cpp
    walk_model_test.cpp
    walk_path_test.cpp
  DEPENDS skitter_sim_lib)
add_dependencies(skitter_sim_tests skitter-sim)
# skitter-view plays the walk bakes back, where it is built (SKITTER_HAVE_GRAPHICS).
if(TARGET skitter-view)
  add_dependencies(skitter_sim_tests skitter-view)
  set(skitter_view_built 1)
else()
  set(skitter_view_built 0)
endif()
target_compile_definitions(skitter_sim_tests PRIVATE
  SKITTER_VIEW_BUILT=${skitter_view_built}
  SKITTER_CREATURES_DIR="${PROJECT_SOURCE_DIR}/assets/creatures"
  SKITTER_RIGS_DIR="${PROJECT_SOURCE_DIR}/assets/rigs"
  SKITTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
