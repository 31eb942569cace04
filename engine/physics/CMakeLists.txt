skitter_add_module(physics
  SOURCES
    src/bvh.cpp
    src/bvh_batch.cpp
    src/bvh_closest_point.cpp
    src/bvh_ray.hpp
    src/bvh_traverse.cpp
    src/closest_point.cpp
    src/heightfield_grid.cpp
    src/mesh_collider.cpp
    src/terrain.cpp
    src/triangle_mesh.cpp
  HEADERS
    include/skitter/physics.hpp
    include/skitter/physics/bvh.hpp
    include/skitter/physics/closest_point.hpp
    include/skitter/physics/error.hpp
    include/skitter/physics/heightfield_grid.hpp
    include/skitter/physics/mesh_collider.hpp
    include/skitter/physics/ray.hpp
    include/skitter/physics/terrain.hpp
    include/skitter/physics/triangle_mesh.hpp
  PACKAGES glm
  DEPENDS skitter::core glm::glm)
