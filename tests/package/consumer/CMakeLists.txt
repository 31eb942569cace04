cmake_minimum_required(VERSION 3.25)
project(spider_walk LANGUAGES CXX)

# Only the walking simulation: no renderer, so neither Vulkan nor GLFW is needed.
find_package(skitter 0.1 REQUIRED COMPONENTS anim physics)

add_executable(spider_walk main.cpp)
target_link_libraries(spider_walk PRIVATE skitter::anim skitter::physics)
