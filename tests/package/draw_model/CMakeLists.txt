cmake_minimum_required(VERSION 3.25)
project(draw_model LANGUAGES CXX)

# skitter::model draws glTF models; it brings skitter::assets (loading) and skitter::render.
find_package(skitter 0.1 REQUIRED COMPONENTS model)

add_executable(draw_model main.cpp)
target_link_libraries(draw_model PRIVATE skitter::model)
