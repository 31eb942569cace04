cmake_minimum_required(VERSION 3.25)
project(skitter VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Procedural creature animation: second-order dynamics, legs, IK, ray casts")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

string(COMPARE EQUAL "${CMAKE_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}" SKITTER_IS_TOP_LEVEL)
option(SKITTER_BUILD_TOOLS "Build skitter-sim and the game" ${SKITTER_IS_TOP_LEVEL})
option(SKITTER_BUILD_TESTS "Build the tests" ${SKITTER_IS_TOP_LEVEL})
option(SKITTER_BUILD_BENCHMARKS "Build skitter-bench (needs Google Benchmark and Embree)" ${SKITTER_IS_TOP_LEVEL})
# The modules with third-party dependencies can be left out, e.g. a walking-simulation-only
# project that adds Skitter with add_subdirectory on a machine without Vulkan.
option(SKITTER_BUILD_ASSETS "Build skitter::assets (needs tinygltf and stb)" ON)
option(SKITTER_BUILD_RENDER "Build skitter::render (needs Vulkan, glslang, GLFW, Dear ImGui, stb, libdeflate)" ON)
option(SKITTER_BUILD_VIDEO "Build skitter::video (needs FFmpeg's libavformat, libavcodec, libswscale)" ON)
# The game, skitter-view and their tests need all three; skitter::model only assets and render.
if(SKITTER_BUILD_ASSETS AND SKITTER_BUILD_RENDER AND SKITTER_BUILD_VIDEO)
  set(SKITTER_HAVE_GRAPHICS ON)
else()
  set(SKITTER_HAVE_GRAPHICS OFF)
endif()
if(SKITTER_BUILD_ASSETS AND SKITTER_BUILD_RENDER)
  set(SKITTER_HAVE_MODEL ON)
else()
  set(SKITTER_HAVE_MODEL OFF)
endif()

if(SKITTER_IS_TOP_LEVEL)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(SkitterTargets)
include(SkitterPackage)
include(SkitterDocs)

find_package(glm REQUIRED)
# stb, Debian's shared build (libstb.so, headers in /usr/include/stb): PNG/JPEG decoding and PNG
# writing for the assets, the spider generator, the renderer's image output and tests. Linked by
# path, so the installed package of a static module that uses it needs nothing to find it.
if(SKITTER_BUILD_ASSETS OR SKITTER_BUILD_RENDER)
  find_path(SKITTER_STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb REQUIRED)
  find_library(SKITTER_STB_LIBRARY stb REQUIRED)
endif()

add_subdirectory(engine)
# After every module: skitter::engine, <skitter/version.hpp>, install rules and export().
skitter_export_package()
skitter_add_docs()
if(SKITTER_BUILD_TOOLS)
  add_subdirectory(game)
endif()
if(SKITTER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
