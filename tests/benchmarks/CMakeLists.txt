# Benchmarks (Google Benchmark); not part of ctest, since a wall time is a measurement, not a
# test. Run: build/release/tests/benchmarks/andi_benchmarks
add_executable(andi_benchmarks bench_nn.cpp bench_lyapunov.cpp bench_aircraft.cpp bench_onboard_model.cpp bench_allocation.cpp
  bench_sim1.cpp)
target_include_directories(andi_benchmarks PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(andi_benchmarks PRIVATE andi::lib benchmark::benchmark andi_warnings)
