if(TARGET skitter-sim)
  skitter_add_test(sim_response_command_test SOURCES response_command_test.cpp)
  add_dependencies(sim_response_command_test skitter-sim)
endif()
