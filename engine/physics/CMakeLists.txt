skitter_add_module(physics
  SOURCES
    src/bvh.cpp
    src/mesh_collider.cpp
    src/terrain.cpp
    src/triangle_mesh.cpp
  DEPENDS skitter::core glm::glm)
