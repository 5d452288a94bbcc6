# Per-stage benchmarks (issue 7) with Google Benchmark: a change that slows a stage shows here. Speed is asserted
# only by reading these numbers, never in tests; the CTest entry is a smoke run (label bench) so they cannot rot.
find_package(benchmark REQUIRED)
add_executable(stage_bench stage_bench.cpp)
target_link_libraries(stage_bench PRIVATE smc_pipeline smc_preview benchmark::benchmark smc_warnings)
target_compile_definitions(stage_bench PRIVATE SMC_BENCH_RECORDING="${PROJECT_SOURCE_DIR}/recordings/sample")
add_test(NAME stage_bench_smoke COMMAND stage_bench --benchmark_min_time=0.001)
set_tests_properties(stage_bench_smoke PROPERTIES LABELS bench TIMEOUT 300)

add_executable(net_bench net_bench.cpp)
target_link_libraries(net_bench PRIVATE smc_net benchmark::benchmark smc_warnings)
add_test(NAME net_bench_smoke COMMAND net_bench --benchmark_min_time=0.001)
set_tests_properties(net_bench_smoke PROPERTIES LABELS bench TIMEOUT 60)
