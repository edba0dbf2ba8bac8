#pragma once
/// How a long call honours its caller's stop request (a std::stop_token): it throws Stopped at
/// its next check, so a command can end within a fraction of a second and keep what finished.

#include <cstdint>
#include <stop_token>
#include <utility>

#include "mrtt/error.hpp"

namespace mrtt::detail {

inline void throw_if_stopped(const std::stop_token& stop) {
  if (stop.stop_requested()) throw Stopped();
}

/// For loops whose steps take nanoseconds: checks at the first call and once every 4096 after.
class StopCheck {
 public:
  explicit StopCheck(std::stop_token stop) : stop_(std::move(stop)) {}
  void operator()() {
    if ((calls_++ & 4095u) == 0) throw_if_stopped(stop_);
  }

 private:
  std::stop_token stop_;
  std::uint32_t calls_ = 0;
};

}  // namespace mrtt::detail
