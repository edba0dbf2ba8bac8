find_package(benchmark REQUIRED)
add_executable(mrtt_benchmarks bench_assign.cpp bench_simulation.cpp)
target_link_libraries(mrtt_benchmarks PRIVATE mrtt::mrtt benchmark::benchmark mrtt_warnings)

# The sparse table at scale (docs/performance.md, "Sparse quality table"), a program of its own so
# its large instances never share a process with the dense benchmarks.
add_executable(mrtt_sparse_benchmarks bench_sparse.cpp)
target_link_libraries(mrtt_sparse_benchmarks PRIVATE mrtt::mrtt benchmark::benchmark mrtt_warnings)
target_include_directories(mrtt_sparse_benchmarks PRIVATE ${PROJECT_SOURCE_DIR}/src)  # conflict_components, private

# One step of the tracker of unlabelled detections at issue 31's scale (docs/tracking.md).
add_executable(mrtt_tracking_benchmarks bench_tracking.cpp)
target_link_libraries(mrtt_tracking_benchmarks PRIVATE mrtt::mrtt benchmark::benchmark mrtt_warnings)
