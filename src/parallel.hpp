#pragma once
/// Deterministic parallel loop: work items write only their own results, so the outcome does
/// not depend on the thread count or on the order items are taken.

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>

namespace mrtt::detail {

/// Runs work(context) on the calling thread and on up to `helpers` threads of a process-wide
/// pool (started on first use and kept, so a call pays no thread start), and returns when every
/// run has returned. A helper that is not free by the time the caller's own run returns (all
/// busy, e.g. in a loop inside another one) is not waited for: `work` must take its items from
/// a shared counter, so that the runs that do take part cover them all.
void run_with_helpers(int helpers, void (*work)(void*), void* context);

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
  run_with_helpers(static_cast<int>(workers - 1), [](void* w) { (*static_cast<decltype(work)*>(w))(); }, &work);
  if (error) std::rethrow_exception(error);
}

}  // namespace mrtt::detail
