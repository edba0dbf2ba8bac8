#pragma once
/// Deterministic parallel loop: work items write only their own results, so the outcome does
/// not depend on the thread count or on the order items are taken.

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace mrtt::detail {

/// Calls body(begin, end) on disjoint chunks covering [0, count), on up to `threads` threads.
template <class Body>
void parallel_for(std::size_t count, int threads, std::size_t chunk, Body body) {
  const std::size_t workers = std::min<std::size_t>(std::max(threads, 1), (count + chunk - 1) / chunk);
  if (workers <= 1) {
    if (count > 0) body(std::size_t{0}, count);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&] {
    try {
      for (std::size_t begin; (begin = next.fetch_add(chunk)) < count;) body(begin, std::min(begin + chunk, count));
    } catch (...) {
      std::lock_guard lock(error_mutex);
      if (!error) error = std::current_exception();
      next = count;
    }
  };
  std::vector<std::jthread> pool;
  for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  pool.clear();
  if (error) std::rethrow_exception(error);
}

}  // namespace mrtt::detail
