find_package(benchmark REQUIRED)
# Embree 3 is only the benchmarks' yardstick: no library links it.
find_package(embree 3 REQUIRED)
add_executable(skitter-bench
  anim_ik_bench.cpp
  dynamics_bench.cpp
  raycast_bench.cpp
  spider_step_bench.cpp)
target_link_libraries(skitter-bench PRIVATE benchmark::benchmark_main skitter::anim skitter::physics embree)
skitter_set_warnings(skitter-bench)

# The renderer's benchmark is its own executable so skitter-bench needs no Vulkan.
if(SKITTER_BUILD_RENDER)
  add_executable(skitter-render-bench render_bench.cpp)
  target_link_libraries(skitter-render-bench PRIVATE benchmark::benchmark_main skitter::render skitter::physics)
  skitter_set_warnings(skitter-render-bench)
endif()
