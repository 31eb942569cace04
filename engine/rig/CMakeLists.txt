# nlohmann/json (header-only, through its include folder as in skitter::anim) merges creature files
# over the derived creature.
find_package(nlohmann_json 3 REQUIRED)

skitter_add_module(rig
  SOURCES
    src/glob.cpp
    src/rig_bind_error.cpp
    src/rig_binding.cpp
    src/retarget.cpp
    src/rig_creature.cpp
  HEADERS
    include/skitter/rig.hpp
    include/skitter/rig/glob.hpp
    include/skitter/rig/rig_bind_error.hpp
    include/skitter/rig/rig_binding.hpp
    include/skitter/rig/retarget.hpp
    include/skitter/rig/rig_creature.hpp
  PACKAGES glm
  DEPENDS skitter::anim skitter::assets glm::glm)
target_include_directories(skitter_rig SYSTEM PRIVATE
  $<TARGET_PROPERTY:nlohmann_json::nlohmann_json,INTERFACE_INCLUDE_DIRECTORIES>)
