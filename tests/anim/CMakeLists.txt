skitter_add_test(skitter_anim_tests
  SOURCES
    creature_file_test.cpp
    creature_walk_test.cpp
    dynamics_batch_test.cpp
    dynamics_coefficients_test.cpp
    dynamics_params_test.cpp
    fabrik_test.cpp
    gait_test.cpp
    landing_prediction_test.cpp
    leg_chain_test.cpp
    locomotion_systems_test.cpp
    plane_fit_test.cpp
    rotation_dynamics_test.cpp
    second_order_dynamics_test.cpp
    spider_body_test.cpp
    spider_config_test.cpp
    spider_controller_test.cpp
    spider_pose_blend_test.cpp
    spider_rig_test.cpp
    spider_test.cpp
    surface_locomotion_clutter_test.cpp
    surface_locomotion_test.cpp
    step_arc_test.cpp
    two_bone_ik_test.cpp
  DEPENDS skitter::anim)
target_compile_definitions(skitter_anim_tests PRIVATE
  SKITTER_CREATURES_DIR="${PROJECT_SOURCE_DIR}/assets/creatures")

# Replaces the global operator new to count allocations, so it needs a binary of its own.
skitter_add_test(skitter_anim_no_allocation_tests SOURCES spider_no_allocation_test.cpp DEPENDS skitter::anim)
