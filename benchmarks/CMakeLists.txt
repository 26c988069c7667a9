# Google Benchmark programs (Release): speeds are measured here, never in unit tests.
add_executable(ics_benchmarks bench_kernel.cpp bench_certify.cpp bench_complete.cpp bench_complete_certify.cpp)
target_link_libraries(ics_benchmarks PRIVATE ics::kernel ics::planner ics::certify ics_test_support benchmark::benchmark_main)
target_compile_definitions(ics_benchmarks PRIVATE ICS_TEST_CASES="${CMAKE_SOURCE_DIR}/tests/certify/cases")
