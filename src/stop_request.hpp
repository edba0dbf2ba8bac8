#pragma once
/// When a long call stops: at its caller's stop request (a std::stop_token), when it throws
/// Stopped at its next check, so a command can end within a fraction of a second and keep what
/// finished; or at the end of its time limit, when it returns the best it found, unproven.

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <optional>
#include <stop_token>
#include <utility>

#include "mrtt/error.hpp"

namespace mrtt::detail {

inline void throw_if_stopped(const std::stop_token& stop) {
  if (stop.stop_requested()) throw Stopped();
}

/// A call's stop request and time limit, fixed when the call starts: its steps share the limit
/// (each asks for the seconds left) rather than each getting it whole.
class StopCondition {
 public:
  using Clock = std::chrono::steady_clock;

  StopCondition() = default;
  /// `time_limit_seconds` > 0 from now (none: no limit), capped at ~30 years so that the
  /// clock's tick count cannot overflow.
  explicit StopCondition(std::stop_token stop, std::optional<double> time_limit_seconds = std::nullopt)
      : stop_(std::move(stop)) {
    if (time_limit_seconds)
      deadline_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                     std::chrono::duration<double>(std::min(*time_limit_seconds, 1e9)));
  }
  static StopCondition time_limit(std::optional<double> seconds) { return StopCondition({}, seconds); }

  void throw_if_stopped() const { detail::throw_if_stopped(stop_); }
  /// Seconds left of the time limit, ≥ 0 (0 once it is over); none without a limit.
  std::optional<double> seconds_left() const {
    if (!deadline_) return std::nullopt;
    return std::max(0.0, std::chrono::duration<double>(*deadline_ - Clock::now()).count());
  }

 private:
  std::stop_token stop_;
  std::optional<Clock::time_point> deadline_;
};

/// For loops whose steps take nanoseconds: checks at the first call and once every 4096 after.
class StopCheck {
 public:
  explicit StopCheck(std::stop_token stop) : stop_(std::move(stop)) {}
  void operator()() {
    if ((calls_++ & 4095u) == 0) stop_.throw_if_stopped();
  }

 private:
  StopCondition stop_;
  std::uint32_t calls_ = 0;
};

}  // namespace mrtt::detail
