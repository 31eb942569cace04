# nlohmann/json (header-only, through its include folder as in skitter::anim) merges creature files
# over the derived creature.
find_package(nlohmann_json 3 REQUIRED)
# tinygltf round-trips the source file when baking (private: the headers use GLM and the STL).
find_package(TinyGLTF REQUIRED)

skitter_add_module(rig
  SOURCES
    src/foot_vertex.cpp
    src/glob.cpp
    src/rig_bind_error.cpp
    src/rig_binding.cpp
    src/retarget.cpp
    src/rig_creature.cpp
    src/walk_bake.cpp
  HEADERS
    include/skitter/rig.hpp
    include/skitter/rig/foot_vertex.hpp
    include/skitter/rig/glob.hpp
    include/skitter/rig/rig_bind_error.hpp
    include/skitter/rig/rig_binding.hpp
    include/skitter/rig/retarget.hpp
    include/skitter/rig/rig_creature.hpp
    include/skitter/rig/walk_bake.hpp
  PACKAGES glm TinyGLTF
  DEPENDS skitter::anim skitter::assets glm::glm)
target_include_directories(skitter_rig SYSTEM PRIVATE
  $<TARGET_PROPERTY:nlohmann_json::nlohmann_json,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(skitter_rig PRIVATE TinyGLTF::TinyGLTF)
