# Performance benchmarks (not part of ctest): Google Benchmark micro-benchmarks of the
# neighbour search and of one IsphStep::advance on a still tank, and a whole-step timing
# mode (`isphbs_bench --steps N --particles P [--threads T] [--json FILE]`).
# Run with OMP_WAIT_POLICY=passive on shared machines (see bench_main.cpp).
find_package(benchmark REQUIRED)

add_executable(isphbs_bench bench_main.cpp still_tank.cpp step_timing.cpp)
target_link_libraries(isphbs_bench PRIVATE isphbs_coupling benchmark::benchmark)
target_compile_definitions(isphbs_bench PRIVATE ISPHBS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
