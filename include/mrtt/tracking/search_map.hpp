#pragma once
/// The search map (DESIGN.md §10): a grid over the world holding the expected number of targets
/// not yet detected in each cell, updated by Bayes' rule for "nothing new seen there".

#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

#include "mrtt/estimation/ekf.hpp"
#include "mrtt/model/robot.hpp"
#include "mrtt/model/sensor.hpp"
#include "mrtt/tracking/association_settings.hpp"

namespace mrtt {

/// A scenario's `search: {cell, expected_targets, birth_rate, find_value, horizon, max_cells}`.
struct SearchSettings {
  double cell = 1.0;              ///< m: the side of a square cell
  double expected_targets = 0.0;  ///< the undetected targets expected at t = 0, spread uniformly
  /// Targets per second the map expects to be born, spread uniformly over the world: births the
  /// world's birth process (if any, whose mass the map adds as well) does not describe, such as
  /// a scenario's targets with a birth time. Without it, ground once searched stays empty.
  double birth_rate = 0.0;
  /// What one expected new detection is worth in team quality (the metric's units): an assigned
  /// robot whose share of its team's quality is below find_value × its search value searches
  /// instead (search_switches). 0: only the robots the assignment leaves idle search.
  double find_value = 0.0;
  /// Steps a search action is valued over: the action, then on straight at its speed, the looks
  /// of the path together (SearchMap::path_search_value). 1: the action's own look (DESIGN.md §10).
  int horizon = 1;
  long long max_cells = 1000000;  ///< a map of more cells is refused (LimitExceeded, Limit::search_cells)
};

/// Throws InvalidInput naming `where`.cell (finite, > 0), .expected_targets, .birth_rate,
/// .find_value (finite, >= 0), .horizon (1 to 1000) or .max_cells (>= 1).
void validate(const SearchSettings& settings, const std::string& where = "search");

/// The cells of a map over a world of `width` × `height` m: ceil(width / cell) · ceil(height /
/// cell). Throws LimitExceeded (Limit::search_cells) above settings.max_cells.
long long search_cell_count(double width, double height, const SearchSettings& settings);

class SearchMap {
 public:
  /// A grid over [0, width] × [0, height] whose last column and row are cut at the world's edge;
  /// `settings.expected_targets` spread over the cells in proportion to their areas. Validates
  /// the settings (InvalidInput, LimitExceeded as search_cell_count).
  SearchMap(double width, double height, const SearchSettings& settings, DetectionModel detection);

  const SearchSettings& settings() const { return settings_; }
  int columns() const { return columns_; }
  int rows() const { return rows_; }
  double cell() const { return cell_; }
  /// Per cell, row-major from the cell at the origin (cell c is column c % columns, row c / columns).
  std::span<const double> masses() const { return mass_; }
  /// The centre of cell `c` (of its part inside the world).
  Eigen::Vector2d centre(int c) const;
  /// The expected number of undetected targets in the world.
  double total() const;

  /// p_D of cell `c` for a sensor at `pose` seeing `region`: the world's model at the cell's centre.
  double detection_probability(int c, const Pose& pose, const SensingRegion& region) const;
  /// Σ_cells mass · p_D: the new targets a sensor at `pose` is expected to detect.
  double search_value(const Pose& pose, const SensingRegion& region) const;

  /// Σ_cells mass · (1 − Π_k (1 − p_D,k)): the new targets a sensor seeing `region` is expected to
  /// detect looking from each of `path`'s poses in turn (search_value for a single pose).
  double path_search_value(std::span<const Pose> path, const SensingRegion& region) const;

  /// Adds `mass` spread uniformly over the rectangle [low, high] (a birth process's step): each
  /// cell gets its share of the rectangle's area; a rectangle of no area gives all to the cell
  /// holding its centre. The part outside the world is lost with the targets born there.
  void add(const Eigen::Vector2d& low, const Eigen::Vector2d& high, double mass);
  /// Multiplies each cell by (1 − p_D) of a sensor at `pose` seeing `region` (a look that found
  /// nothing new).
  void observe(const Pose& pose, const SensingRegion& region);
  /// Empties the cells whose centre is inside `estimate`'s 95 % ellipse, and the cell holding its
  /// mean (a track confirmed there: that target is no longer undetected).
  void remove_found(const Estimate& estimate);

 private:
  /// The columns [first_column, end_column) and rows a sensor at `pose` seeing `region` may
  /// cover: its range's bounding box, or the whole grid.
  struct Window {
    int first_column, end_column, first_row, end_row;
  };
  Window window(const Pose& pose, const SensingRegion& region) const;
  int cell_of(const Eigen::Vector2d& point) const;

  double width_, height_, cell_;
  SearchSettings settings_;
  int columns_, rows_;
  DetectionModel detection_;
  std::vector<double> mass_;
};

}  // namespace mrtt
