skitter_add_test(skitter_anim_two_bone_ik_test SOURCES two_bone_ik_test.cpp DEPENDS skitter::anim)
skitter_add_test(skitter_anim_fabrik_test SOURCES fabrik_test.cpp DEPENDS skitter::anim)
skitter_add_test(skitter_anim_gait_test SOURCES gait_test.cpp DEPENDS skitter::anim)
skitter_add_test(skitter_anim_plane_fit_test SOURCES plane_fit_test.cpp DEPENDS skitter::anim)
