# The glTF bridge: framing (framing_test.cpp), the device-free conversion and poses
# (model_upload_test.cpp), and drawing real models against goldens (model_view_test.cpp;
# golden/<driver>/, approved by cmake/approve-goldens.sh).
skitter_add_test(skitter_model_tests
  SOURCES
    framing_test.cpp
    model_upload_test.cpp
    model_view_test.cpp
  DEPENDS skitter::model)
# engine/render/src: the renderer's test hooks (capture_skinning), kept out of its public headers.
target_include_directories(skitter_model_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/render
                                                       ${PROJECT_SOURCE_DIR}/engine/render/src)
target_compile_definitions(skitter_model_tests PRIVATE
  SKITTER_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  SKITTER_FUZZ_SEEDS_DIR="${PROJECT_SOURCE_DIR}/tests/assets/fuzz/seeds"
  SKITTER_RENDER_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/image_out")
