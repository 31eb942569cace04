# nlohmann/json reads creature files (src/creature_file.cpp only). It is header-only, so it is used
# through its include folder, not linked: a PRIVATE link of a static library, even wrapped in
# $<BUILD_INTERFACE:...>, lands in the build tree's export (export() keeps BUILD_INTERFACE) as
# $<LINK_ONLY:nlohmann_json::nlohmann_json>, which consumers of the build tree could not resolve.
# This way neither the build tree's nor the installed package needs anything extra.
find_package(nlohmann_json 3 REQUIRED)

skitter_add_module(anim
  SOURCES
    src/creature.cpp
    src/creature_file.cpp
    src/dynamics_batch.cpp
    src/dynamics_coefficients.cpp
    src/dynamics_params.cpp
    src/fabrik.cpp
    src/gait.cpp
    src/landing_prediction.cpp
    src/leg_chain.cpp
    src/locomotion_systems.cpp
    src/plane_fit.cpp
    src/rotation_dynamics.cpp
    src/second_order_dynamics.cpp
    src/spider.cpp
    src/spider_body.cpp
    src/spider_config.cpp
    src/spider_controller.cpp
    src/spider_pose_blend.cpp
    src/spider_rig.cpp
    src/step_arc.cpp
    src/surface_locomotion.cpp
    src/two_bone_ik.cpp
  HEADERS
    include/skitter/anim.hpp
    include/skitter/anim/creature.hpp
    include/skitter/anim/creature_components.hpp
    include/skitter/anim/creature_file.hpp
    include/skitter/anim/dynamics_batch.hpp
    include/skitter/anim/dynamics_coefficients.hpp
    include/skitter/anim/dynamics_params.hpp
    include/skitter/anim/error.hpp
    include/skitter/anim/fabrik.hpp
    include/skitter/anim/gait.hpp
    include/skitter/anim/landing_prediction.hpp
    include/skitter/anim/leg_chain.hpp
    include/skitter/anim/leg_fix.hpp
    include/skitter/anim/locomotion_systems.hpp
    include/skitter/anim/plane_fit.hpp
    include/skitter/anim/rotation_dynamics.hpp
    include/skitter/anim/second_order_dynamics.hpp
    include/skitter/anim/spider.hpp
    include/skitter/anim/spider_body.hpp
    include/skitter/anim/spider_config.hpp
    include/skitter/anim/spider_controller.hpp
    include/skitter/anim/spider_pose_blend.hpp
    include/skitter/anim/spider_rig.hpp
    include/skitter/anim/step_arc.hpp
    include/skitter/anim/surface_locomotion.hpp
    include/skitter/anim/two_bone_ik.hpp
  PACKAGES glm
  DEPENDS skitter::core skitter::physics glm::glm)
target_include_directories(skitter_anim SYSTEM PRIVATE
  $<TARGET_PROPERTY:nlohmann_json::nlohmann_json,INTERFACE_INCLUDE_DIRECTORIES>)
