#pragma once
/// Random planning steps drawn like the paper's quantitative comparison (Sec. V-C).

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mrtt/problem/instance.hpp"

namespace mrtt {

struct RandomInstanceOptions {
  int robots = 4;
  int targets = 4;
  int team_size = 1;
  std::vector<SensorKind> sensors{};///< drawn uniformly per robot; empty: range_bearing for n = 1, else range
  std::uint64_t seed = 1;
  double world = 10.0;  ///< side of the square [0, world]² robots and targets are placed in
  /// Robots per m² (> 0); when set, the side is √(robots / density) and `world` is not used, so
  /// the density stays as N grows (the scale benchmarks: 1,000 robots in 400 m × 400 m).
  std::optional<double> robot_density{};
  /// The robots' shared sensing range (instance.sensing.max_range, m, > 0; inf: unlimited).
  double max_range = std::numeric_limits<double>::infinity();
};

/// The side of the world `options` places robots and targets in: `world`, or √(robots / density).
double world_side(const RandomInstanceOptions& options);

/// Robots uniform in the world with heading uniform in (−π, π]; targets at uniform true
/// positions, estimated with an error uniform in (−0.3, 0.3) per coordinate and covariance
/// 2.1·I; the 9 actions {0, ±1.5} × {0, ±0.7}, dt 0.5, noise base 1e-4 and per_meter 0.1.
/// The same options give the same instance on every platform.
Instance random_instance(const RandomInstanceOptions& options);

/// RandomInstanceOptions::sensors from its spelling: "default" (empty: by team size), "mixed"
/// (all three kinds) or one sensor kind ("range", "bearing", "range_bearing"). Throws
/// InvalidInput naming `where` for anything else.
std::vector<SensorKind> parse_sensor_choice(std::string_view name, const std::string& where);

}  // namespace mrtt
