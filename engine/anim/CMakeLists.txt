skitter_add_module(anim
  SOURCES
    src/dynamics_batch.cpp
    src/dynamics_coefficients.cpp
    src/dynamics_params.cpp
    src/rotation_dynamics.cpp
    src/second_order_dynamics.cpp
  DEPENDS skitter::core glm::glm)
