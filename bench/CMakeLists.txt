find_package(benchmark REQUIRED)
add_executable(mrtt_benchmarks bench_assign.cpp bench_simulation.cpp)
target_link_libraries(mrtt_benchmarks PRIVATE mrtt::mrtt benchmark::benchmark mrtt_warnings)
