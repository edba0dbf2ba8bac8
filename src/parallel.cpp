#include "parallel.hpp"

#include <pthread.h>

#include <condition_variable>
#include <deque>
#include <new>
#include <system_error>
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
  /// Never destroyed: threads still running during static destruction (and a forked child,
  /// whose copies of the threads do not exist) must not meet a dead pool or a join that hangs.
  static ThreadPool& instance() {
    static ThreadPool& pool = *new ThreadPool;
    return pool;
  }

  void run(int helpers, void (*work)(void*), void* context) {
    Job job{work, context};
    {
      std::lock_guard lock(mutex_);
      try {
        while (static_cast<int>(threads_.size()) < helpers) threads_.emplace_back([this] { serve(); });
      } catch (const std::system_error&) {  // no more threads: the ones there are (maybe none) and the caller cover the work
        helpers = static_cast<int>(threads_.size());
      }
      job_offers_.insert(job_offers_.end(), static_cast<std::size_t>(helpers), &job);
    }
    offered_.notify_all();
    work(context);
    std::unique_lock lock(mutex_);
    std::erase(job_offers_, &job);  // offers no helper took in time: the caller's run did their share
    finished_.wait(lock, [&] { return job.running == 0; });
  }

 private:
  ThreadPool() {
    pthread_atfork(nullptr, nullptr, [] { instance().forget_threads_after_fork(); });
  }

  /// In a forked child only the forking thread exists: the helpers, their offers and whoever
  /// held the mutex are gone. The helpers' objects are moved aside and never destroyed (a
  /// joinable std::thread must not be; the offers may be mid-update), kept where a leak checker
  /// still reaches them, and the next run starts fresh helpers.
  void forget_threads_after_fork() {
    new (&mutex_) std::mutex;
    new (&offered_) std::condition_variable;
    new (&finished_) std::condition_variable;
    abandoned_.push_back(new Abandoned{std::move(job_offers_), std::move(threads_)});
    job_offers_.clear(), threads_.clear();  // moved from: valid and empty
  }

  void serve() {
    std::unique_lock lock(mutex_);
    while (true) {
      offered_.wait(lock, [&] { return !job_offers_.empty(); });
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
  struct Abandoned {
    std::deque<Job*> offers;
    std::vector<std::thread> threads;
  };
  std::vector<Abandoned*> abandoned_;  ///< a forked child's inherited helpers, one entry per fork
};

}  // namespace

void run_with_helpers(int helpers, void (*work)(void*), void* context) {
  if (helpers <= 0) return work(context);
  ThreadPool::instance().run(helpers, work, context);
}

}  // namespace mrtt::detail
