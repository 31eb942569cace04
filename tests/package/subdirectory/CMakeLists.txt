# A parent project that builds Skitter itself: cmake -DSKITTER_SOURCE_DIR=<checkout> -S . -B build
cmake_minimum_required(VERSION 3.25)
project(spider_walk LANGUAGES CXX)

add_subdirectory(${SKITTER_SOURCE_DIR} skitter)

# Not the top project: the tools, tests and benchmarks are off, and so are their targets.
foreach(option SKITTER_BUILD_TOOLS SKITTER_BUILD_TESTS SKITTER_BUILD_BENCHMARKS)
  if(${option})
    message(FATAL_ERROR "${option} is ON, but Skitter is not the top project")
  endif()
endforeach()
foreach(target skitter-sim skitter_sim_lib skitter_core_tests skitter-bench docs)
  if(TARGET ${target})
    message(FATAL_ERROR "the target ${target} exists, but Skitter is not the top project")
  endif()
endforeach()
foreach(target skitter::core skitter::physics skitter::anim skitter::engine)
  if(NOT TARGET ${target})
    message(FATAL_ERROR "add_subdirectory(skitter) defines no ${target}")
  endif()
endforeach()

add_executable(spider_walk ${CMAKE_CURRENT_LIST_DIR}/../consumer/main.cpp)
target_link_libraries(spider_walk PRIVATE skitter::anim skitter::physics)
