find_package(Vulkan REQUIRED)

# Image tests compare with golden/<driver>/<name>.png; failures write <name>.actual.png and
# <name>.diff.png into image_out/ in this build folder. cmake/approve-goldens.sh approves.
set(skitter_render_test_definitions
  SKITTER_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  SKITTER_RENDER_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/image_out")

skitter_add_test(skitter_render_tests
  SOURCES
    camera_test.cpp
    device_test.cpp
    image_compare_test.cpp
    lighting_test.cpp
    mesh_data_test.cpp
    png_encoder_test.cpp
    renderer_test.cpp
    scene_test.cpp
    shading_test.cpp
    shadow_test.cpp
    skinning_test.cpp
    texture_test.cpp
  DEPENDS skitter::render Vulkan::Vulkan)
target_compile_definitions(skitter_render_tests PRIVATE ${skitter_render_test_definitions})
# engine/render/src: the internal headers (test_hooks.hpp, device_impl.hpp) that tests reach past the
# public API with, as tests/physics does for engine/physics/src.
target_include_directories(skitter_render_tests PRIVATE ${PROJECT_SOURCE_DIR}/engine/render/src)
# stb decodes the PNGs the encoder writes: an independent decoder.
target_include_directories(skitter_render_tests PRIVATE ${SKITTER_STB_INCLUDE_DIR})
target_link_libraries(skitter_render_tests PRIVATE ${SKITTER_STB_LIBRARY})

skitter_add_test(skitter_render_no_allocation_tests SOURCES no_allocation_test.cpp DEPENDS skitter::render)
# Defines mallopt to count the Device's calls to it, so it needs a binary of its own.
skitter_add_test(skitter_render_malloc_tests SOURCES device_malloc_test.cpp DEPENDS skitter::render)

# A tiny tool run by the tests in a process of its own (e.g. with VK_DRIVER_FILES=/nonexistent).
add_executable(skitter-render-probe render_probe.cpp)
target_link_libraries(skitter-render-probe PRIVATE skitter::render)
skitter_set_warnings(skitter-render-probe)
add_dependencies(skitter_render_tests skitter-render-probe)

# The window test needs an X display: under xvfb-run when it is installed (CI), with openbox
# managing the window when that is installed too (CI: then minimising must really happen), else it
# runs as is and skips without DISPLAY.
add_executable(skitter_render_window_tests window_test.cpp)
target_link_libraries(skitter_render_window_tests PRIVATE skitter::render GTest::gtest_main)
skitter_set_warnings(skitter_render_window_tests)
find_program(SKITTER_XVFB_RUN xvfb-run)
find_program(SKITTER_OPENBOX openbox)
if(SKITTER_XVFB_RUN AND SKITTER_OPENBOX)
  add_test(NAME WindowTarget.DrawsThroughResizeAndMinimise
           COMMAND ${SKITTER_XVFB_RUN} -a -s "-screen 0 1024x768x24"
                   sh ${PROJECT_SOURCE_DIR}/tests/support/with_window_manager.sh ${SKITTER_OPENBOX}
                   $<TARGET_FILE:skitter_render_window_tests>)
elseif(SKITTER_XVFB_RUN)
  add_test(NAME WindowTarget.DrawsThroughResizeAndMinimise
           COMMAND ${SKITTER_XVFB_RUN} -a -s "-screen 0 1024x768x24"
                   $<TARGET_FILE:skitter_render_window_tests>)
else()
  add_test(NAME WindowTarget.DrawsThroughResizeAndMinimise COMMAND skitter_render_window_tests)
endif()
set_tests_properties(WindowTarget.DrawsThroughResizeAndMinimise PROPERTIES TIMEOUT 120)

skitter_add_test(skitter_render_imgui_tests SOURCES imgui_layer_test.cpp DEPENDS skitter::render)
target_include_directories(skitter_render_imgui_tests PRIVATE ${SKITTER_IMGUI_INCLUDE_DIR})
