#include "mrtt/execution_settings.hpp"

#include <string>

#include "count_limit.hpp"
#include "mrtt/error.hpp"

namespace mrtt {

void validate(const ExecutionSettings& execution) {
  if (execution.threads < 1 || execution.threads > max_threads)
    throw InvalidInput("threads", "must be from 1 to " + std::to_string(max_threads) + ", got " + std::to_string(execution.threads));
  if (execution.time_limit_seconds && !(*execution.time_limit_seconds > 0.0))
    throw InvalidInput("time_limit_seconds",
                       "must be positive seconds (none: no limit), got " + std::to_string(*execution.time_limit_seconds));
  detail::check_count_limit(execution.max_evaluations, "max_evaluations");
}

}  // namespace mrtt
