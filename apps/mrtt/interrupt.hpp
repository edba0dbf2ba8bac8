#pragma once
/// SIGINT and SIGTERM as a stop request, so a long command can end at a clean point and keep
/// what it has done. A second signal kills the process as usual.

#include <pthread.h>
#include <signal.h>

#include <atomic>
#include <ctime>
#include <stop_token>
#include <thread>

namespace mrtt::cli {

/// While alive, SIGINT and SIGTERM are blocked in every thread created after it and received by
/// one watcher thread (sigtimedwait: no async-signal-safety constraints on what it does next).
/// Construct it before starting any other thread.
class InterruptWatcher {
 public:
  InterruptWatcher() {
    sigemptyset(&signals_);
    sigaddset(&signals_, SIGINT);
    sigaddset(&signals_, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &signals_, &previous_mask_);
    watcher_ = std::jthread([this](std::stop_token done) {
      const timespec poll{0, 100'000'000};  // how soon the watcher notices it is no longer needed
      while (!done.stop_requested()) {
        if (signal_ != 0) {  // unblocked in this thread only: a second signal takes its default action
          nanosleep(&poll, nullptr);
          continue;
        }
        const int received = sigtimedwait(&signals_, nullptr, &poll);
        if (received <= 0) continue;
        signal_ = received;
        source_.request_stop();
        pthread_sigmask(SIG_UNBLOCK, &signals_, nullptr);
      }
    });
  }
  ~InterruptWatcher() {
    watcher_.request_stop();
    watcher_.join();
    pthread_sigmask(SIG_SETMASK, &previous_mask_, nullptr);
  }
  InterruptWatcher(const InterruptWatcher&) = delete;
  InterruptWatcher& operator=(const InterruptWatcher&) = delete;

  std::stop_token token() const { return source_.get_token(); }
  bool interrupted() const { return signal_ != 0; }
  /// The shell's convention for a command ended by a signal: 128 + its number.
  int exit_code() const { return 128 + signal_; }
  const char* signal_name() const { return signal_ == SIGTERM ? "SIGTERM" : "SIGINT"; }

 private:
  sigset_t signals_{}, previous_mask_{};
  std::stop_source source_;
  std::atomic<int> signal_ = 0;
  std::jthread watcher_;  // last: started after, and joined before, everything it uses
};

}  // namespace mrtt::cli
