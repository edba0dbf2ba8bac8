#include "parallel.hpp"

#include <condition_variable>
#include <deque>
#include <thread>
#include <vector>

namespace mrtt::detail {

namespace {

/// One call's work, offered to the pool once per helper it wants.
struct Job {
  void (*work)(void*);
  void* context;
  int running = 0;  ///< helpers inside work(context); guarded by the pool's mutex
};

class ThreadPool {
 public:
  static ThreadPool& instance() {
    static ThreadPool pool;
    return pool;
  }

  void run(int helpers, void (*work)(void*), void* context) {
    Job job{work, context};
    {
      std::lock_guard lock(mutex_);
      while (static_cast<int>(threads_.size()) < helpers) threads_.emplace_back([this] { serve(); });
      job_offers_.insert(job_offers_.end(), static_cast<std::size_t>(helpers), &job);
    }
    offered_.notify_all();
    work(context);
    std::unique_lock lock(mutex_);
    std::erase(job_offers_, &job);  // offers no helper took in time: the caller's run did their share
    finished_.wait(lock, [&] { return job.running == 0; });
  }

  ~ThreadPool() {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    offered_.notify_all();
    for (std::thread& thread : threads_) thread.join();
  }

 private:
  ThreadPool() = default;

  void serve() {
    std::unique_lock lock(mutex_);
    while (true) {
      offered_.wait(lock, [&] { return stopping_ || !job_offers_.empty(); });
      if (stopping_) return;
      Job& job = *job_offers_.front();
      job_offers_.pop_front();
      ++job.running;
      lock.unlock();
      job.work(job.context);
      lock.lock();
      if (--job.running == 0) finished_.notify_all();
    }
  }

  std::mutex mutex_;
  std::condition_variable offered_, finished_;
  std::deque<Job*> job_offers_;
  std::vector<std::thread> threads_;
  bool stopping_ = false;
};

}  // namespace

void run_with_helpers(int helpers, void (*work)(void*), void* context) {
  if (helpers <= 0) return work(context);
  ThreadPool::instance().run(helpers, work, context);
}

}  // namespace mrtt::detail
