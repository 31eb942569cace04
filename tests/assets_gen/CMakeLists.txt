find_package(TinyGLTF REQUIRED)

skitter_add_test(skitter_spider_asset_tests SOURCES spider_asset_test.cpp
  DEPENDS skitter_spider_asset TinyGLTF::TinyGLTF)
target_compile_definitions(skitter_spider_asset_tests PRIVATE
  SKITTER_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
add_dependencies(skitter_spider_asset_tests skitter-spider-gen)

# The committed .glb files are exactly what the generator writes today.
add_test(NAME spider_assets_byte_identical
  COMMAND ${CMAKE_COMMAND} -DGENERATOR=$<TARGET_FILE:skitter-spider-gen>
          -DSOURCE_ASSETS=${PROJECT_SOURCE_DIR}/assets -DOUT_DIR=${CMAKE_BINARY_DIR}/assets_gen
          -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_assets.cmake)

# The Khronos glTF-Validator finds no errors in them (needs node and the npm package in
# ${CMAKE_BINARY_DIR}/npm, see cmake/dev.sh; skipped otherwise).
find_program(SKITTER_NODE node)
if(SKITTER_NODE)
  add_test(NAME spider_assets_gltf_validator
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_validator.sh ${SKITTER_NODE}
            ${CMAKE_BINARY_DIR}/npm/node_modules ${CMAKE_CURRENT_SOURCE_DIR}/validate_gltf.mjs
            ${PROJECT_SOURCE_DIR}/assets/spider_4legs.glb
            ${PROJECT_SOURCE_DIR}/assets/spider_6legs.glb
            ${PROJECT_SOURCE_DIR}/assets/spider_8legs.glb)
  set_tests_properties(spider_assets_gltf_validator PROPERTIES SKIP_RETURN_CODE 77)
  # The Blender-made test rigs (assets/rigs/make_rigs.py): Blender's exporter output, committed.
  add_test(NAME blender_rigs_gltf_validator
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_validator.sh ${SKITTER_NODE}
            ${CMAKE_BINARY_DIR}/npm/node_modules ${CMAKE_CURRENT_SOURCE_DIR}/validate_gltf.mjs
            ${PROJECT_SOURCE_DIR}/assets/rigs/hexapod_cm.glb
            ${PROJECT_SOURCE_DIR}/assets/rigs/quadruped_tail.glb
            ${PROJECT_SOURCE_DIR}/assets/rigs/octopod_ik.glb)
  set_tests_properties(blender_rigs_gltf_validator PROPERTIES SKIP_RETURN_CODE 77)
  # Walk bakes (skitter-sim walk --model ... --export-gltf) of each rig and Fox: 4 s over the hills.
  set(bakes "")
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/rig_bakes)
  foreach(model IN ITEMS assets/rigs/hexapod_cm.glb assets/rigs/quadruped_tail.glb
                         assets/rigs/octopod_ik.glb ${SKITTER_SHARED_DIR}/testdata/models/Fox.glb)
    get_filename_component(stem ${model} NAME_WE)
    set(bake ${CMAKE_BINARY_DIR}/rig_bakes/${stem}_walk.glb)
    if(NOT IS_ABSOLUTE ${model})
      set(model ${PROJECT_SOURCE_DIR}/${model})
    endif()
    add_test(NAME rig_bake_${stem}
      COMMAND $<TARGET_FILE:skitter-sim> walk --model ${model} --terrain hills --path circle
              --seconds 4 --hz 60 --seed 3 --json --export-gltf ${bake})
    set_tests_properties(rig_bake_${stem} PROPERTIES FIXTURES_SETUP rig_bakes)
    list(APPEND bakes ${bake})
  endforeach()
  add_test(NAME rig_bakes_gltf_validator
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_validator.sh ${SKITTER_NODE}
            ${CMAKE_BINARY_DIR}/npm/node_modules ${CMAKE_CURRENT_SOURCE_DIR}/validate_gltf.mjs
            ${bakes})
  set_tests_properties(rig_bakes_gltf_validator PROPERTIES SKIP_RETURN_CODE 77
    FIXTURES_REQUIRED rig_bakes)
else()
  message(STATUS "node not found: the glTF-Validator tests of the spider assets and rigs are not registered")
endif()

# A CPU preview of the spider mesh (a developer tool: look at the asset without a GPU).
add_executable(skitter-spider-preview spider_preview.cpp)
target_link_libraries(skitter-spider-preview PRIVATE skitter_spider_asset ${SKITTER_STB_LIBRARY})
target_include_directories(skitter-spider-preview PRIVATE ${SKITTER_STB_INCLUDE_DIR})
skitter_set_warnings(skitter-spider-preview)
