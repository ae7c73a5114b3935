# SPDX-License-Identifier: Apache-2.0
# Microbenchmarks of the incident-wave sums (never run by CTest). Run:
#   build/benchmarks/benchmarks/waves/bench_waves --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
add_executable(bench_waves bench_waves.cpp)
target_link_libraries(bench_waves PRIVATE seakeep::waves benchmark::benchmark)
