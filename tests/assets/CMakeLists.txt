find_package(TinyGLTF REQUIRED)

skitter_add_test(skitter_assets_tests
  SOURCES
    animation_sampling_test.cpp
    blender_rigs_test.cpp
    bounds_test.cpp
    gltf_loader_bad_input_test.cpp
    gltf_loader_index_test.cpp
    gltf_loader_limits_test.cpp
    gltf_loader_paths_test.cpp
    gltf_loader_test.cpp
    model_test.cpp
    scene_pose_test.cpp
    skinning_test.cpp
  DEPENDS skitter::assets)
# stb_image_write makes the PNG for the external-image test.
target_link_libraries(skitter_assets_tests PRIVATE ${SKITTER_STB_LIBRARY})
target_include_directories(skitter_assets_tests PRIVATE ${SKITTER_STB_INCLUDE_DIR})
# The Blender-made rigs and their expected bindings (read with nlohmann/json, which TinyGLTF brings).
target_compile_definitions(skitter_assets_tests PRIVATE
  SKITTER_RIGS_DIR="${PROJECT_SOURCE_DIR}/assets/rigs")
target_link_libraries(skitter_assets_tests PRIVATE TinyGLTF::TinyGLTF)

# libFuzzer target (clang only): cmake -DCMAKE_CXX_COMPILER=clang++ -DSKITTER_BUILD_FUZZERS=ON.
# The library is rebuilt with the sanitizers from its sources so the loader itself is instrumented.
# It also fuzzes the glTF bridge's device-free conversion (skitter::model's model_upload.cpp and
# pose_instances.cpp), built
# here from its sources with render's Vulkan-free input types (mesh_data.cpp), so no Vulkan, GPU or
# tools build is needed.
option(SKITTER_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
if(SKITTER_BUILD_FUZZERS AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  get_target_property(assets_sources skitter_assets SOURCES)
  get_target_property(assets_source_dir skitter_assets SOURCE_DIR)
  list(TRANSFORM assets_sources PREPEND "${assets_source_dir}/")
  # assets depends on core (its error type, the quoting of echoed input): instrumented too.
  get_target_property(core_sources skitter_core SOURCES)
  get_target_property(core_source_dir skitter_core SOURCE_DIR)
  list(TRANSFORM core_sources PREPEND "${core_source_dir}/")
  set(bridge_dir ${PROJECT_SOURCE_DIR}/engine/model)
  set(render_dir ${PROJECT_SOURCE_DIR}/engine/render)
  set(bridge_sources
    ${bridge_dir}/src/model_upload.cpp
    ${bridge_dir}/src/pose_instances.cpp
    ${render_dir}/src/mesh_data.cpp)
  add_executable(skitter_assets_fuzz fuzz/gltf_loader_fuzz.cpp ${assets_sources} ${core_sources}
                                    ${bridge_sources})
  target_include_directories(skitter_assets_fuzz PRIVATE ${assets_source_dir}/include
                                                         ${core_source_dir}/include
                                                         ${bridge_dir}/include ${render_dir}/include)
  target_link_libraries(skitter_assets_fuzz PRIVATE glm::glm TinyGLTF::TinyGLTF ${SKITTER_STB_LIBRARY})
  target_include_directories(skitter_assets_fuzz PRIVATE ${SKITTER_STB_INCLUDE_DIR})
  target_compile_options(skitter_assets_fuzz PRIVATE -fsanitize=fuzzer,address,undefined -g)
  target_link_options(skitter_assets_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  # The seed corpus: the small hand-written seeds copied into the build tree (libFuzzer adds what it
  # finds there). The real models are left out on purpose: at 0.6 MB each they slow runs ~100x.
  set(fuzz_corpus ${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus)
  file(MAKE_DIRECTORY ${fuzz_corpus})
  # make_seeds.py writes all but the first two: models that use every material, texture and sampler
  # feature, and the bridge's regression files (also the view tests' fixtures).
  set(fuzz_seeds
    fuzz/seeds/skin_anim.gltf
    fuzz/seeds/triangle.gltf
    fuzz/seeds/image_in_buffer.glb
    fuzz/seeds/materials.gltf
    fuzz/seeds/morph_skin_anim.gltf
    fuzz/seeds/texcoord1.gltf
    fuzz/seeds/texture_no_source.gltf
    fuzz/seeds/texture_unresolved_sampler.gltf)
  list(TRANSFORM fuzz_seeds PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/")
  file(COPY ${fuzz_seeds} DESTINATION ${fuzz_corpus})
  set(SKITTER_FUZZ_SECONDS 30 CACHE STRING "Seconds the assets_fuzz_smoke test fuzzes for")
  add_test(NAME assets_fuzz_smoke
    COMMAND skitter_assets_fuzz ${fuzz_corpus}
            -max_total_time=${SKITTER_FUZZ_SECONDS} -rss_limit_mb=2048 -timeout=10 -max_len=65536)
  # The ctest timeout leaves the fuzzer two minutes past its own limit (start-up, the final merge).
  math(EXPR fuzz_timeout "${SKITTER_FUZZ_SECONDS} + 120")
  set_tests_properties(assets_fuzz_smoke PROPERTIES TIMEOUT ${fuzz_timeout} LABELS fuzz)
endif()
