#pragma once
/// How a call may run: its threads, its time, its memory, its evaluations and its stop request.
/// Every option struct that runs work (SolveOptions, PlannerSettings, SimulationOptions,
/// CompareOptions, NetworkOptions) holds one and passes it on whole, so a setting added here
/// reaches every layer without being copied field by field, and it is checked in one place.

#include <cstddef>
#include <optional>
#include <stop_token>

namespace mrtt {

/// The most threads an option may ask for: far above any core count, below what a process can start.
inline constexpr int max_threads = 256;

struct ExecutionSettings {
  int threads = 1;  ///< 1..max_threads worker threads; no result depends on the count
  /// Optimal with n >= 2: a wall-clock limit, > 0 seconds; the best found by then is kept. None:
  /// until proven optimal.
  std::optional<double> time_limit_seconds{};
  /// Requests estimated to need more memory are refused (LimitExceeded, Limit::memory_bytes)
  /// before they allocate; 0: half the physical memory.
  std::size_t max_memory_bytes = 0;
  /// A resilient algorithm refuses (LimitExceeded, Limit::evaluations) a request needing more
  /// evaluations (> 0; inf: no limit); 10^7 is about a second.
  double max_evaluations = 1e7;
  /// Once requested, the long parts (exhaustive, the resilient algorithms, the exact attack, a
  /// network's rounds, a simulation's steps, a comparison's trials) throw Stopped, or end early
  /// where their caller says so.
  std::stop_token stop{};
};

/// Throws InvalidInput naming the field: `threads` outside [1, max_threads], `time_limit_seconds`
/// not > 0, `max_evaluations` not > 0 (NaN included).
void validate(const ExecutionSettings& execution);

}  // namespace mrtt
