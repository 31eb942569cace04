skitter_add_module(anim
  SOURCES
    src/dynamics_batch.cpp
    src/dynamics_coefficients.cpp
    src/dynamics_params.cpp
    src/fabrik.cpp
    src/gait.cpp
    src/plane_fit.cpp
    src/rotation_dynamics.cpp
    src/second_order_dynamics.cpp
    src/two_bone_ik.cpp
  DEPENDS skitter::core glm::glm)
