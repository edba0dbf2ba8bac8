find_package(benchmark REQUIRED)
add_executable(bench_assign bench_assign.cpp)
target_link_libraries(bench_assign PRIVATE mrtt::mrtt benchmark::benchmark mrtt_warnings)
