#pragma once
/// How the figures of a simulation look: the scenario file's `outputs` section, which the
/// format layer reads and the report layer draws with. The simulator never sees it.

#include <cmath>
#include <string>
#include <vector>

#include "mrtt/error.hpp"

namespace mrtt {

struct FigureSettings {
  std::vector<double> snapshot_times{0.0, 30.0, 60.0};  ///< seconds; the top views of snapshots.svg
  double trail_seconds = 10.0;                          ///< length of the trails drawn behind robots and targets
};

/// InvalidInput naming `where`.snapshot_times[k] or `where`.trail_seconds: non-finite or negative.
inline void validate(const FigureSettings& figures, const std::string& where) {
  const auto require_finite_non_negative = [](double value, const std::string& at) {
    if (!std::isfinite(value)) throw InvalidInput(at, "not a finite number");
    if (value < 0.0) throw InvalidInput(at, "must be >= 0, got " + std::to_string(value));
  };
  for (std::size_t k = 0; k < figures.snapshot_times.size(); ++k)
    require_finite_non_negative(figures.snapshot_times[k], where + ".snapshot_times[" + std::to_string(k) + "]");
  require_finite_non_negative(figures.trail_seconds, where + ".trail_seconds");
}

}  // namespace mrtt
