skitter_add_test(skitter_view_tests
  SOURCES
    model_upload_test.cpp
    model_view_test.cpp
    skitter_view_test.cpp
    skitter_view_outputs_test.cpp
    skitter_view_video_test.cpp
  DEPENDS skitter_model_view skitter::model_upload)
target_include_directories(skitter_view_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/render ${PROJECT_SOURCE_DIR}/tests/sim)
target_compile_definitions(skitter_view_tests PRIVATE
  SKITTER_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  SKITTER_FUZZ_SEEDS_DIR="${PROJECT_SOURCE_DIR}/tests/assets/fuzz/seeds"
  SKITTER_RENDER_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/image_out"
  SKITTER_FFPROBE="${SKITTER_FFPROBE}")
add_dependencies(skitter_view_tests skitter-view)
