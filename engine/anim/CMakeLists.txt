# TODO(integrator): add skitter::physics to DEPENDS once that module is in this tree.
skitter_add_module(anim
  SOURCES
    src/fabrik.cpp
    src/gait.cpp
    src/plane_fit.cpp
    src/two_bone_ik.cpp
  DEPENDS skitter::core)
