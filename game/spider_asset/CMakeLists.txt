# skitter-spider-gen: the generator of assets/spider_{4,6,8}legs.glb.
find_package(TinyGLTF REQUIRED)

# The mesh, textures and glTF packing as a library, so tests can inspect the mesh directly.
add_library(skitter_spider_asset STATIC spider_gltf.cpp spider_mesh.cpp spider_texture.cpp)
target_include_directories(skitter_spider_asset PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(skitter_spider_asset PUBLIC skitter::anim PRIVATE TinyGLTF::TinyGLTF ${SKITTER_STB_LIBRARY})
target_include_directories(skitter_spider_asset PRIVATE ${SKITTER_STB_INCLUDE_DIR})
skitter_set_warnings(skitter_spider_asset)

add_executable(skitter-spider-gen main.cpp)
target_link_libraries(skitter-spider-gen PRIVATE skitter_spider_asset skitter::cli skitter::core)
skitter_set_warnings(skitter-spider-gen)
