find_package(Vulkan REQUIRED COMPONENTS glslangValidator)
find_package(glfw3 REQUIRED)

# Dear ImGui for the overlay layer (imgui_layer.hpp). Debian's libimgui-dev 1.86 ships the core
# library, and its GLFW and Vulkan backends only as example sources in its documentation folder:
# they are compiled from there (never copied into this repository).
set(SKITTER_IMGUI_BACKEND_DIR /usr/share/doc/libimgui-dev/examples/backends CACHE PATH
    "Folder with Dear ImGui's imgui_impl_glfw.cpp and imgui_impl_vulkan.cpp")
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(SKITTER_IMGUI_PC QUIET imgui)
  pkg_check_modules(SKITTER_LIBDEFLATE_PC QUIET libdeflate)
endif()

# libdeflate (Debian's libdeflate-dev) compresses the PNGs the renderer writes (png_encoder.cpp).
# Linked by path like stb, so the installed package of the static module needs nothing to find it.
find_path(SKITTER_LIBDEFLATE_INCLUDE_DIR libdeflate.h HINTS ${SKITTER_LIBDEFLATE_PC_INCLUDE_DIRS})
find_library(SKITTER_LIBDEFLATE_LIBRARY deflate HINTS ${SKITTER_LIBDEFLATE_PC_LIBRARY_DIRS})
if(NOT SKITTER_LIBDEFLATE_INCLUDE_DIR OR NOT SKITTER_LIBDEFLATE_LIBRARY)
  message(FATAL_ERROR "libdeflate is required for the renderer's PNG output but was not found "
    "(libdeflate.h: ${SKITTER_LIBDEFLATE_INCLUDE_DIR}, library: ${SKITTER_LIBDEFLATE_LIBRARY}). "
    "Install the Debian package libdeflate-dev.")
endif()
find_path(SKITTER_IMGUI_INCLUDE_DIR imgui.h HINTS ${SKITTER_IMGUI_PC_INCLUDE_DIRS}
          PATH_SUFFIXES imgui)
find_path(SKITTER_IMGUI_BACKEND_INCLUDE_DIR imgui_impl_vulkan.h
          HINTS ${SKITTER_IMGUI_INCLUDE_DIR}/backends PATH_SUFFIXES imgui/backends)
find_library(SKITTER_IMGUI_LIBRARY imgui HINTS ${SKITTER_IMGUI_PC_LIBRARY_DIRS})
find_file(SKITTER_IMGUI_IMPL_GLFW imgui_impl_glfw.cpp PATHS ${SKITTER_IMGUI_BACKEND_DIR}
          NO_DEFAULT_PATH)
find_file(SKITTER_IMGUI_IMPL_VULKAN imgui_impl_vulkan.cpp PATHS ${SKITTER_IMGUI_BACKEND_DIR}
          NO_DEFAULT_PATH)
set(skitter_imgui_missing "")
if(NOT SKITTER_IMGUI_PC_FOUND)
  list(APPEND skitter_imgui_missing "pkg-config module 'imgui'")
endif()
foreach(pair "SKITTER_IMGUI_INCLUDE_DIR=imgui.h" "SKITTER_IMGUI_BACKEND_INCLUDE_DIR=imgui_impl_vulkan.h"
             "SKITTER_IMGUI_LIBRARY=libimgui" "SKITTER_IMGUI_IMPL_GLFW=imgui_impl_glfw.cpp"
             "SKITTER_IMGUI_IMPL_VULKAN=imgui_impl_vulkan.cpp")
  string(REPLACE "=" ";" pair "${pair}")
  list(GET pair 0 var)
  list(GET pair 1 what)
  if(NOT ${var})
    list(APPEND skitter_imgui_missing "${what} (${var})")
  endif()
endforeach()
if(skitter_imgui_missing)
  list(JOIN skitter_imgui_missing ", " skitter_imgui_missing)
  message(FATAL_ERROR
    "Dear ImGui is required for the game's F1 overlay but was not found: missing "
    "${skitter_imgui_missing}. Install the Debian package libimgui-dev (it provides libimgui.a, "
    "/usr/include/imgui, the pkg-config file imgui.pc and the GLFW/Vulkan backend sources in "
    "${SKITTER_IMGUI_BACKEND_DIR}), or point SKITTER_IMGUI_BACKEND_DIR at a folder with "
    "imgui_impl_glfw.cpp and imgui_impl_vulkan.cpp.")
endif()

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
    src/descriptor_writer.cpp
    src/device.cpp
    src/frame_target.cpp
    src/gpu_buffer.cpp
    src/gpu_image.cpp
    src/image.cpp
    src/imgui_layer.cpp
    src/mesh_data.cpp
    src/pipeline_builder.cpp
    src/png_encoder.cpp
    src/renderer.cpp
    src/scene.cpp
    src/shadow_fit.cpp
    src/shader_library.cpp
    src/vk_check.cpp
    src/window.cpp
    ${skitter_shader_headers}
    ${SKITTER_IMGUI_IMPL_GLFW}
    ${SKITTER_IMGUI_IMPL_VULKAN}
  HEADERS
    include/skitter/render.hpp
    include/skitter/render/camera.hpp
    include/skitter/render/device.hpp
    include/skitter/render/error.hpp
    include/skitter/render/frame_target.hpp
    include/skitter/render/handle.hpp
    include/skitter/render/image.hpp
    include/skitter/render/imgui_layer.hpp
    include/skitter/render/lighting.hpp
    include/skitter/render/mesh_data.hpp
    include/skitter/render/png_encoder.hpp
    include/skitter/render/renderer.hpp
    include/skitter/render/scene.hpp
    include/skitter/render/validation_counter.hpp
    include/skitter/render/window.hpp
  PACKAGES glm Vulkan glfw3
  DEPENDS skitter::core glm::glm)
target_include_directories(skitter_render PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(skitter_render PRIVATE Vulkan::Vulkan glfw ${SKITTER_STB_LIBRARY})
target_include_directories(skitter_render PRIVATE ${SKITTER_STB_INCLUDE_DIR})
target_link_libraries(skitter_render PRIVATE ${SKITTER_LIBDEFLATE_LIBRARY})
target_include_directories(skitter_render PRIVATE ${SKITTER_LIBDEFLATE_INCLUDE_DIR})
# Vulkan structs are written `VkFooInfo info{VK_STRUCTURE_TYPE_FOO_INFO};`, zeroing the rest.
target_compile_options(skitter_render PRIVATE -Wno-missing-field-initializers)
# Dear ImGui: its backends are third-party code, compiled without our warnings.
set_source_files_properties(${SKITTER_IMGUI_IMPL_GLFW} ${SKITTER_IMGUI_IMPL_VULKAN}
                            PROPERTIES COMPILE_OPTIONS "-w")
target_include_directories(skitter_render PRIVATE ${SKITTER_IMGUI_INCLUDE_DIR}
                                                  ${SKITTER_IMGUI_BACKEND_INCLUDE_DIR})
# libimgui.a uses stb_truetype and stb_rect_pack from libstb: stb comes after it.
target_link_libraries(skitter_render PRIVATE ${SKITTER_IMGUI_LIBRARY} ${SKITTER_STB_LIBRARY})
