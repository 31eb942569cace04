skitter_add_test(skitter_game_tests
  SOURCES
    autopilot_test.cpp
    follow_camera_test.cpp
    input_script_test.cpp
    input_state_test.cpp
  DEPENDS skitter_game_lib)
