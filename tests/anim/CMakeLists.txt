skitter_add_test(skitter_anim_tests
  SOURCES
    dynamics_batch_test.cpp
    dynamics_coefficients_test.cpp
    dynamics_params_test.cpp
    fabrik_test.cpp
    gait_test.cpp
    plane_fit_test.cpp
    rotation_dynamics_test.cpp
    second_order_dynamics_test.cpp
    two_bone_ik_test.cpp
  DEPENDS skitter::anim)
