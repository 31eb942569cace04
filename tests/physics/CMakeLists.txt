skitter_add_test(skitter_physics_tests
  SOURCES
    bvh_batch_test.cpp
    bvh_test.cpp
    closest_point_test.cpp
    heightfield_grid_test.cpp
    mesh_collider_test.cpp
    prepared_ray_test.cpp
    ray_test.cpp
    terrain_test.cpp
    triangle_mesh_test.cpp
  DEPENDS skitter::physics)
# prepared_ray_test.cpp checks an internal header of skitter::physics.
target_include_directories(skitter_physics_tests PRIVATE ${PROJECT_SOURCE_DIR}/engine/physics/src)
