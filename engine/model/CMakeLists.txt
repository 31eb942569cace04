# The bridge from a loaded glTF model to the renderer. model_upload.cpp and pose_instances.cpp use
# only render's Vulkan-free input types (mesh_data.hpp), so the fuzzer compiles them with
# render/src/mesh_data.cpp alone (tests/assets/CMakeLists.txt) and needs no GPU.
skitter_add_module(model
  SOURCES
    src/framing.cpp
    src/model_upload.cpp
    src/model_view.cpp
    src/pose_instances.cpp
  HEADERS
    include/skitter/model.hpp
    include/skitter/model/error.hpp
    include/skitter/model/framing.hpp
    include/skitter/model/model_upload.hpp
    include/skitter/model/model_view.hpp
    include/skitter/model/pose_instances.hpp
  PACKAGES glm
  DEPENDS skitter::assets skitter::render glm::glm)
