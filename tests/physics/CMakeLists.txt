skitter_add_test(skitter_physics_tests
  SOURCES
    bvh_batch_test.cpp
    bvh_test.cpp
    heightfield_grid_test.cpp
    mesh_collider_test.cpp
    ray_test.cpp
    terrain_test.cpp
    triangle_mesh_test.cpp
  DEPENDS skitter::physics)
