skitter_add_test(skitter_view_tests
  SOURCES
    skitter_view_test.cpp
    skitter_view_outputs_test.cpp
    skitter_view_video_test.cpp
  DEPENDS skitter::model)
target_include_directories(skitter_view_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/render ${PROJECT_SOURCE_DIR}/tests/sim)
target_compile_definitions(skitter_view_tests PRIVATE
  SKITTER_FUZZ_SEEDS_DIR="${PROJECT_SOURCE_DIR}/tests/assets/fuzz/seeds"
  SKITTER_RENDER_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/image_out"
  SKITTER_FFPROBE="${SKITTER_FFPROBE}")
add_dependencies(skitter_view_tests skitter-view)
