# The device-free half of the glTF-to-renderer bridge: Model -> renderer inputs, and the instances
# of a pose. It uses only render's Vulkan-free input types (mesh_data.hpp), so the fuzzer compiles it
# with render/src/mesh_data.cpp alone (tests/assets/CMakeLists.txt) and needs no GPU.
add_library(skitter_model_upload STATIC model_upload.cpp pose_instances.cpp)
add_library(skitter::model_upload ALIAS skitter_model_upload)
target_include_directories(skitter_model_upload PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(skitter_model_upload PUBLIC skitter::assets skitter::render)
skitter_set_warnings(skitter_model_upload)

# The bridge itself (used by skitter-view, the game and the image tests): uploads a ModelUpload.
add_library(skitter_model_view STATIC model_view.cpp)
add_library(skitter::model_view ALIAS skitter_model_view)
target_include_directories(skitter_model_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(skitter_model_view PUBLIC skitter::model_upload skitter::assets skitter::render)
skitter_set_warnings(skitter_model_view)

add_executable(skitter-view main.cpp)
target_link_libraries(skitter-view PRIVATE skitter_model_view skitter_frame_output skitter::cli)
skitter_set_warnings(skitter-view)
install(TARGETS skitter-view RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
