#include "mrtt/tracking/search_map.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "mrtt/error.hpp"
#include "mrtt/estimation/confidence_ellipse.hpp"
#include "shortest_number.hpp"

namespace mrtt {

namespace {

std::string number(double value) { return detail::shortest_number(value); }

/// The length of [a0, a1] ∩ [b0, b1], 0 when they do not meet.
double overlap(double a0, double a1, double b0, double b1) { return std::max(0.0, std::min(a1, b1) - std::max(a0, b0)); }

}  // namespace

void validate(const SearchSettings& s, const std::string& where) {
  if (!(s.cell > 0.0 && std::isfinite(s.cell))) throw InvalidInput(where + ".cell", "must be finite and > 0, got " + number(s.cell));
  for (const auto& [field, value] : {std::pair{".expected_targets", s.expected_targets}, std::pair{".birth_rate", s.birth_rate},
                                     std::pair{".find_value", s.find_value}})
    if (!(value >= 0.0 && std::isfinite(value))) throw InvalidInput(where + field, "must be finite and >= 0, got " + number(value));
  if (!(s.horizon >= 1 && s.horizon <= 1000)) throw InvalidInput(where + ".horizon", "must be 1 to 1000 steps, got " + std::to_string(s.horizon));
  if (s.max_cells < 1) throw InvalidInput(where + ".max_cells", "must be >= 1, got " + std::to_string(s.max_cells));
}

long long search_cell_count(double width, double height, const SearchSettings& settings) {
  validate(settings);
  if (!(width > 0.0 && std::isfinite(width) && height > 0.0 && std::isfinite(height)))
    throw InvalidInput("world", "a search map needs a finite world of positive size, got " + number(width) + " × " + number(height) + " m");
  const double cells = std::ceil(width / settings.cell) * std::ceil(height / settings.cell);  // in double: no overflow
  if (cells > static_cast<double>(settings.max_cells))
    throw LimitExceeded(Limit::search_cells, cells, static_cast<double>(settings.max_cells),
                        "the search map of a " + number(width) + " × " + number(height) + " m world in cells of " +
                            number(settings.cell) + " m has " + number(cells) + " cells, above the limit of " +
                            std::to_string(settings.max_cells) + " (search.max_cells)");
  return static_cast<long long>(cells);
}

SearchMap::SearchMap(double width, double height, const SearchSettings& settings, DetectionModel detection)
    : width_(width), height_(height), cell_(settings.cell), settings_(settings), detection_(detection) {
  search_cell_count(width, height, settings);  // validates, and refuses a grid too large
  columns_ = static_cast<int>(std::ceil(width / cell_));
  rows_ = static_cast<int>(std::ceil(height / cell_));
  mass_.resize(static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_));
  const double density = settings.expected_targets / (width * height);
  for (int r = 0; r < rows_; ++r)
    for (int c = 0; c < columns_; ++c)
      mass_[static_cast<std::size_t>(r * columns_ + c)] =
          density * overlap(c * cell_, (c + 1) * cell_, 0.0, width_) * overlap(r * cell_, (r + 1) * cell_, 0.0, height_);
}

Eigen::Vector2d SearchMap::centre(int c) const {
  const int column = c % columns_, row = c / columns_;
  return {0.5 * (column * cell_ + std::min((column + 1) * cell_, width_)), 0.5 * (row * cell_ + std::min((row + 1) * cell_, height_))};
}

double SearchMap::total() const { return std::accumulate(mass_.begin(), mass_.end(), 0.0); }

double SearchMap::detection_probability(int c, const Pose& pose, const SensingRegion& region) const {
  return detection_.at(pose, region, centre(c));
}

SearchMap::Window SearchMap::window(const Pose& pose, const SensingRegion& region) const {
  if (!std::isfinite(region.max_range)) return {0, columns_, 0, rows_};
  // A cell's centre lies within half a cell of its edges, so the cells whose centres the disc
  // may hold are those meeting its bounding box.
  const auto first = [&](double at, int count) { return std::clamp(static_cast<int>(std::floor(at / cell_)), 0, count); };
  const auto end = [&](double at, int count) { return std::clamp(static_cast<int>(std::floor(at / cell_)) + 1, 0, count); };
  const double R = region.max_range;
  return {first(pose.x - R, columns_), end(pose.x + R, columns_), first(pose.y - R, rows_), end(pose.y + R, rows_)};
}

int SearchMap::cell_of(const Eigen::Vector2d& point) const {
  if (!(point.x() >= 0.0 && point.x() <= width_ && point.y() >= 0.0 && point.y() <= height_)) return -1;
  const int column = std::min(static_cast<int>(point.x() / cell_), columns_ - 1), row = std::min(static_cast<int>(point.y() / cell_), rows_ - 1);
  return row * columns_ + column;
}

double SearchMap::search_value(const Pose& pose, const SensingRegion& region) const {
  const Window w = window(pose, region);
  double value = 0.0;
  for (int r = w.first_row; r < w.end_row; ++r)
    for (int c = r * columns_ + w.first_column; c < r * columns_ + w.end_column; ++c)
      value += mass_[static_cast<std::size_t>(c)] * detection_probability(c, pose, region);
  return value;
}

double SearchMap::path_search_value(std::span<const Pose> path, const SensingRegion& region) const {
  if (path.size() == 1) return search_value(path.front(), region);
  if (path.empty()) return 0.0;
  Window all = window(path.front(), region);  // the path's windows' bounding box
  for (const Pose& pose : path.subspan(1)) {
    const Window w = window(pose, region);
    all = {std::min(all.first_column, w.first_column), std::max(all.end_column, w.end_column),
           std::min(all.first_row, w.first_row), std::max(all.end_row, w.end_row)};
  }
  const int width = all.end_column - all.first_column;
  std::vector<double> unseen(static_cast<std::size_t>(width) * static_cast<std::size_t>(std::max(0, all.end_row - all.first_row)), 1.0);
  for (const Pose& pose : path) {
    const Window w = window(pose, region);
    for (int r = w.first_row; r < w.end_row; ++r)
      for (int c = w.first_column; c < w.end_column; ++c)
        unseen[static_cast<std::size_t>((r - all.first_row) * width + c - all.first_column)] *=
            1.0 - detection_probability(r * columns_ + c, pose, region);
  }
  double value = 0.0;
  for (int r = all.first_row; r < all.end_row; ++r)
    for (int c = all.first_column; c < all.end_column; ++c)
      value += mass_[static_cast<std::size_t>(r * columns_ + c)] *
               (1.0 - unseen[static_cast<std::size_t>((r - all.first_row) * width + c - all.first_column)]);
  return value;
}

void SearchMap::add(const Eigen::Vector2d& low, const Eigen::Vector2d& high, double mass) {
  const double area = (high.x() - low.x()) * (high.y() - low.y());
  if (!(area > 0.0)) {
    if (const int c = cell_of(0.5 * (low + high)); c >= 0) mass_[static_cast<std::size_t>(c)] += mass;
    return;
  }
  const auto first = [&](double at, int count) { return std::clamp(static_cast<int>(std::floor(at / cell_)), 0, count); };
  const auto end = [&](double at, int count) { return std::clamp(static_cast<int>(std::floor(at / cell_)) + 1, 0, count); };
  for (int r = first(low.y(), rows_); r < end(high.y(), rows_); ++r) {
    const double dy = overlap(r * cell_, std::min((r + 1) * cell_, height_), low.y(), high.y());
    for (int c = first(low.x(), columns_); c < end(high.x(), columns_); ++c)
      mass_[static_cast<std::size_t>(r * columns_ + c)] +=
          mass * dy * overlap(c * cell_, std::min((c + 1) * cell_, width_), low.x(), high.x()) / area;
  }
}

void SearchMap::observe(const Pose& pose, const SensingRegion& region) {
  const Window w = window(pose, region);
  for (int r = w.first_row; r < w.end_row; ++r)
    for (int c = r * columns_ + w.first_column; c < r * columns_ + w.end_column; ++c)
      mass_[static_cast<std::size_t>(c)] *= 1.0 - detection_probability(c, pose, region);
}

void SearchMap::remove_found(const Estimate& estimate) {
  const Eigen::Matrix2d& P = estimate.covariance;
  const Eigen::Matrix2d information = P.inverse();
  const Eigen::Vector2d& mean = estimate.mean;
  // The ellipse's bounding box: sqrt(χ² P_xx) and sqrt(χ² P_yy) about the mean.
  const double hx = std::sqrt(chi_square_95_2dof * P(0, 0)), hy = std::sqrt(chi_square_95_2dof * P(1, 1));
  const auto clamp_to = [&](double at, int count) { return std::clamp(static_cast<int>(std::floor(at / cell_)), 0, count - 1); };
  if (mean.allFinite() && std::isfinite(hx) && std::isfinite(hy))
    for (int r = clamp_to(mean.y() - hy, rows_); r <= clamp_to(mean.y() + hy, rows_); ++r)
      for (int c = clamp_to(mean.x() - hx, columns_); c <= clamp_to(mean.x() + hx, columns_); ++c) {
        const int k = r * columns_ + c;
        const Eigen::Vector2d d = centre(k) - mean;
        if (d.dot(information * d) <= chi_square_95_2dof) mass_[static_cast<std::size_t>(k)] = 0.0;
      }
  if (const int c = cell_of(mean); c >= 0) mass_[static_cast<std::size_t>(c)] = 0.0;
}

}  // namespace mrtt
