#pragma once
/// How one trial of a Monte-Carlo run executes when the trials run in parallel (compare and
/// simulate --trials). Private to src/experiment.

#include "mrtt/execution_settings.hpp"
#include "mrtt/memory_limit.hpp"

namespace mrtt::detail {

/// Each trial runs on one thread, with its share of the memory.
inline ExecutionSettings per_trial_execution(const ExecutionSettings& run) {
  ExecutionSettings trial = run;
  trial.threads = 1;
  trial.max_memory_bytes = memory_limit_or_default(run.max_memory_bytes) / static_cast<std::size_t>(run.threads);
  return trial;
}

}  // namespace mrtt::detail
