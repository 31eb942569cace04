find_package(TinyGLTF REQUIRED)

skitter_add_module(assets
  SOURCES
    src/animation_sampling.cpp
    src/bounds.cpp
    src/gltf_json_checks.cpp
    src/gltf_loader.cpp
    src/model.cpp
    src/scene_pose.cpp
    src/skinning.cpp
    src/uri_resolver.cpp
  HEADERS
    include/skitter/assets.hpp
    include/skitter/assets/animation_sampling.hpp
    include/skitter/assets/bounds.hpp
    include/skitter/assets/error.hpp
    include/skitter/assets/gltf_loader.hpp
    include/skitter/assets/model.hpp
    include/skitter/assets/scene_pose.hpp
    include/skitter/assets/skinning.hpp
  PACKAGES glm TinyGLTF
  DEPENDS skitter::core glm::glm)
# tinygltf (Debian's shared build, which decodes nothing itself here), stb_image for PNG/JPEG and
# nlohmann/json for the pre-checks stay private: the public headers use only GLM and the STL.
target_link_libraries(skitter_assets PRIVATE TinyGLTF::TinyGLTF ${SKITTER_STB_LIBRARY})
target_include_directories(skitter_assets PRIVATE ${SKITTER_STB_INCLUDE_DIR})
