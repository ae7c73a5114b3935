# SPDX-License-Identifier: Apache-2.0
# Benchmarks of the level-1 transient solver's memory (convolution) sum (never run by CTest). Run:
#   build/benchmarks/bem/bench_memory --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
# (benchmarks/README.md lists the filters used for each table).
find_package(benchmark REQUIRED)
find_package(OpenMP REQUIRED)
add_executable(bench_memory bench_memory.cpp)
target_link_libraries(bench_memory PRIVATE seakeep::bem benchmark::benchmark OpenMP::OpenMP_CXX)
# The influence-matrix assembly through the block Green-function interface against the per-pair loop.
add_executable(bench_assembly bench_assembly.cpp)
target_link_libraries(bench_assembly PRIVATE seakeep::bem benchmark::benchmark OpenMP::OpenMP_CXX)
# Where the level-3 memory coefficients' time goes (the solver's inner loop and the kernel by region).
add_executable(bench_level3_kernel bench_level3_kernel.cpp)
target_link_libraries(bench_level3_kernel PRIVATE seakeep::bem)
