#pragma once
/// The one check of every count limit (max_combinations, max_evaluations, max_removal_sets): a
/// guard `count > limit` is off for a NaN limit and refuses everything at 0, so each limit must
/// be a number > 0 (inf: no limit).

#include <cstdio>
#include <string>

#include "mrtt/error.hpp"

namespace mrtt::detail {

/// Throws InvalidInput naming `option` unless `limit` > 0.
inline void check_count_limit(double limit, const char* option) {
  if (limit > 0.0) return;  // false for NaN too
  char text[64];
  std::snprintf(text, sizeof text, "%g", limit);
  throw InvalidInput(option, std::string("must be a number > 0, got ") + text);
}

}  // namespace mrtt::detail
