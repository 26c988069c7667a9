# Google Benchmark programs (Release): speeds are measured here, never in unit tests.
add_executable(ics_benchmarks bench_kernel.cpp)
target_link_libraries(ics_benchmarks PRIVATE ics::kernel ics_test_support benchmark::benchmark_main)
