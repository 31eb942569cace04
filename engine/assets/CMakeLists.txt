find_package(TinyGLTF REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

skitter_add_module(assets
  SOURCES
    src/animation_sampling.cpp
    src/bounds.cpp
    src/gltf_loader.cpp
    src/model.cpp
    src/scene_pose.cpp
    src/skinning.cpp
  DEPENDS glm::glm)
# tinygltf (Debian's shared build, which decodes nothing itself here), stb_image for PNG/JPEG and
# nlohmann/json for the pre-checks stay private: the public headers use only GLM and the STL.
target_link_libraries(skitter_assets PRIVATE TinyGLTF::TinyGLTF PkgConfig::STB)
