# Benchmarks (Google Benchmark from Debian). Run: build/bench/swarmsim_bench
find_package(benchmark REQUIRED)
add_executable(swarmsim_bench bench_inproc.cpp)
target_link_libraries(swarmsim_bench PRIVATE swarmsim_sim benchmark::benchmark)
target_compile_definitions(swarmsim_bench PRIVATE SWARMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Sweep throughput (forked runs per second). Run: build/bench/swarmsim_bench_sweep
add_executable(swarmsim_bench_sweep bench_sweep.cpp)
target_link_libraries(swarmsim_bench_sweep PRIVATE swarmsim_sweep benchmark::benchmark)
target_compile_definitions(swarmsim_bench_sweep PRIVATE SWARMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
