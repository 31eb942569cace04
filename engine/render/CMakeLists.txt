find_package(Vulkan REQUIRED COMPONENTS glslangValidator)
find_package(glfw3 REQUIRED)

# GLSL in shaders/ -> SPIR-V words in a C header in the build tree (never committed), embedded in
# the library. The depfile makes edits to #included files rebuild the shaders that use them.
set(SKITTER_SHADER_DIR ${PROJECT_SOURCE_DIR}/shaders)
set(SKITTER_SHADER_OUT ${CMAKE_CURRENT_BINARY_DIR}/generated/shaders)
set(skitter_shader_headers)
foreach(shader
    mesh_static.vert
    mesh_skinned.vert
    mesh.frag
    line.vert
    line.frag
    skin_capture.comp)
  string(REPLACE "." "_" name ${shader})
  set(header ${SKITTER_SHADER_OUT}/${name}.h)
  add_custom_command(
    OUTPUT ${header}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${SKITTER_SHADER_OUT}
    COMMAND Vulkan::glslangValidator -V --target-env vulkan1.2 --vn ${name}
            --depfile ${header}.d -o ${header} ${SKITTER_SHADER_DIR}/${shader}
    MAIN_DEPENDENCY ${SKITTER_SHADER_DIR}/${shader}
    DEPFILE ${header}.d
    COMMENT "glslangValidator ${shader}"
    VERBATIM)
  list(APPEND skitter_shader_headers ${header})
endforeach()

skitter_add_module(render
  SOURCES
    src/camera.cpp
    src/device.cpp
    src/frame_target.cpp
    src/gpu_buffer.cpp
    src/gpu_image.cpp
    src/image.cpp
    src/mesh_data.cpp
    src/pipeline_builder.cpp
    src/renderer.cpp
    src/scene.cpp
    src/shader_library.cpp
    src/vk_check.cpp
    src/window.cpp
    ${skitter_shader_headers}
  HEADERS
    include/skitter/render.hpp
    include/skitter/render/camera.hpp
    include/skitter/render/device.hpp
    include/skitter/render/error.hpp
    include/skitter/render/frame_target.hpp
    include/skitter/render/handle.hpp
    include/skitter/render/image.hpp
    include/skitter/render/lighting.hpp
    include/skitter/render/mesh_data.hpp
    include/skitter/render/renderer.hpp
    include/skitter/render/scene.hpp
    include/skitter/render/validation_counter.hpp
    include/skitter/render/window.hpp
  PACKAGES glm Vulkan glfw3
  DEPENDS glm::glm)
target_include_directories(skitter_render PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(skitter_render PRIVATE Vulkan::Vulkan glfw ${SKITTER_STB_LIBRARY})
target_include_directories(skitter_render PRIVATE ${SKITTER_STB_INCLUDE_DIR})
# Vulkan structs are written `VkFooInfo info{VK_STRUCTURE_TYPE_FOO_INFO};`, zeroing the rest.
target_compile_options(skitter_render PRIVATE -Wno-missing-field-initializers)
