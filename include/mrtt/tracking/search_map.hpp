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

/// A scenario's `search: {cell, expected_targets, max_cells}`.
struct SearchSettings {
  double cell = 1.0;              ///< m: the side of a square cell
  double expected_targets = 0.0;  ///< the undetected targets expected at t = 0, spread uniformly
  long long max_cells = 1000000;  ///< a map of more cells is refused (LimitExceeded, Limit::search_cells)
};

/// Throws InvalidInput naming `where`.cell (finite, > 0), .expected_targets (finite, >= 0) or
/// .max_cells (>= 1).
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
  int columns_, rows_;
  DetectionModel detection_;
  std::vector<double> mass_;
};

}  // namespace mrtt
