find_package(benchmark REQUIRED)
# Embree 3 is only the benchmarks' yardstick: no library links it.
find_package(embree 3 REQUIRED)
add_executable(skitter-bench raycast_bench.cpp)
target_link_libraries(skitter-bench PRIVATE benchmark::benchmark_main skitter::physics embree)
skitter_set_warnings(skitter-bench)
