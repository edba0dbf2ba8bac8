#include "mrtt/tracking/gospa.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "mrtt/assign/lsap.hpp"
#include "mrtt/error.hpp"

namespace mrtt {

namespace {

void require_finite(std::span<const Eigen::Vector2d> points, const char* name) {
  for (std::size_t k = 0; k < points.size(); ++k)
    if (!points[k].allFinite()) throw InvalidInput(std::string(name) + "[" + std::to_string(k) + "]", "is not finite");
}

}  // namespace

Gospa gospa(std::span<const Eigen::Vector2d> truths, std::span<const Eigen::Vector2d> estimates, double cutoff) {
  if (!(cutoff > 0.0 && std::isfinite(cutoff)))
    throw InvalidInput("gospa_cutoff", "must be finite and > 0, got " + std::to_string(cutoff));
  require_finite(truths, "truths");
  require_finite(estimates, "estimates");
  const double c2 = cutoff * cutoff;
  const auto rows = static_cast<int>(truths.size()), cols = static_cast<int>(estimates.size());
  // Pairing a truth with an estimate saves c² (half of it per side) and costs their squared
  // distance: entries min(d², c²) − c², so pairs at c or farther save nothing and stay apart.
  std::vector<double> cost(truths.size() * estimates.size());
  for (int r = 0; r < rows; ++r)
    for (int k = 0; k < cols; ++k)
      cost[static_cast<std::size_t>(r) * estimates.size() + static_cast<std::size_t>(k)] =
          std::min((truths[static_cast<std::size_t>(r)] - estimates[static_cast<std::size_t>(k)]).squaredNorm(), c2) -
          c2;
  const LinearAssignment best = solve_linear_assignment(cost, rows, cols);

  Gospa g;
  g.track_of_truth.assign(truths.size(), -1);
  int assigned = 0;
  for (int r = 0; r < rows; ++r) {
    const int k = best.column_of_row[static_cast<std::size_t>(r)];
    if (k < 0) continue;
    const double d2 = (truths[static_cast<std::size_t>(r)] - estimates[static_cast<std::size_t>(k)]).squaredNorm();
    if (!(d2 < c2)) continue;
    g.track_of_truth[static_cast<std::size_t>(r)] = k;
    g.localisation += d2;
    ++assigned;
  }
  g.missed = 0.5 * c2 * (rows - assigned);
  g.false_tracks = 0.5 * c2 * (cols - assigned);
  g.distance = std::sqrt(g.localisation + g.missed + g.false_tracks);
  return g;
}

int count_track_switches(const std::vector<std::vector<int>>& partner_ids) {
  int switches = 0;
  std::vector<int> last;  // each target's latest partner, -1 before its first
  for (const std::vector<int>& step : partner_ids) {
    if (last.size() < step.size()) last.resize(step.size(), -1);
    for (std::size_t t = 0; t < step.size(); ++t) {
      if (step[t] < 0) continue;
      if (last[t] >= 0 && last[t] != step[t]) ++switches;
      last[t] = step[t];
    }
  }
  return switches;
}

}  // namespace mrtt
