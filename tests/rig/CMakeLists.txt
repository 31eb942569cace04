find_package(TinyGLTF REQUIRED)

skitter_add_test(skitter_rig_tests
  SOURCES
    glob_test.cpp
    retarget_test.cpp
    rig_binding_test.cpp
    rig_creature_test.cpp
    walk_bake_test.cpp
  DEPENDS skitter::rig)
# The Blender-made rigs and their expected bindings (read with nlohmann/json, which TinyGLTF brings).
target_compile_definitions(skitter_rig_tests PRIVATE
  SKITTER_RIGS_DIR="${PROJECT_SOURCE_DIR}/assets/rigs")
target_link_libraries(skitter_rig_tests PRIVATE TinyGLTF::TinyGLTF)
