#pragma once
/// One measurement's Fisher information in closed form, shared by `measurement_information` and
/// the quality table's loops over targets: T is double or a vector of lanes, and the code is
/// branch-free so both do the same arithmetic.

#include <cmath>
#include <numbers>
#include <type_traits>

#include "lanes.hpp"
#include "mrtt/model/sensor.hpp"

namespace mrtt::detail {

/// Symmetric 2×2 information matrix [[a, b], [b, c]] and its determinant d, carried along rather
/// than computed as a·c − b², which cancels catastrophically when a close sensor's term dominates
/// (a bearing sensor 0.1 mm from the target adds ~10¹² along one direction only).
template <class T = double>
struct Information {
  T a{}, b{}, c{}, d{};
};

/// Y + M with det(Y + M) = det Y + tr(adj(Y) M) + det M for 2×2 matrices: the terms are each
/// accurate (adj(Y) and M are positive semi-definite), so no λ² terms cancel. A rank-one M (a
/// range or a bearing row alone) has det M = 0: `full_rank = false` skips adding it, and m.d is
/// not read.
template <bool full_rank = true, class T>
Information<T> add_information(const Information<T>& y, const Information<T>& m) {
  const T d = y.d + (y.c * m.a + y.a * m.c - (y.b + y.b) * m.b);
  return {y.a + m.a, y.b + m.b, y.c + m.c, full_rank ? d + m.d : d};
}

/// Information about a target at offset (dx, dy) from the sensor, |β| its absolute relative
/// bearing (used only by bearing-dependent noise). With the radial unit vector u = d / r and the
/// tangential t = (-u_y, u_x), a range row adds u uᵀ / σr²(r, β) and a bearing row
/// t tᵀ / (r² σb²(r, β)). At zero range the measurement carries nothing: the divisions then run on
/// r = 1 (never 0, since a valid noise model has σ²(1, β) > 0) and are multiplied away.
template <class T>
Information<T> information_form(SensorKind kind, const SensorNoise& noise, T dx, T dy, T absolute_bearing = T{}) {
  const T zero{}, r2 = dx * dx + dy * dy;
  const auto seen = r2 > zero;
  const T safe_r2 = seen ? r2 : zero + 1.0;
  const T inverse_r2 = 1.0 / safe_r2, r = square_root(safe_r2);
  const T xx = dx * dx * inverse_r2, xy = dx * dy * inverse_r2, yy = dy * dy * inverse_r2;  // u uᵀ
  const T radial =
      (seen ? zero + (measures_range(kind) ? 1.0 : 0.0) : zero) / noise.range.variance(r, absolute_bearing);
  const T tangential = (seen ? zero + (measures_bearing(kind) ? inverse_r2 : zero) : zero) /
                       noise.bearing.variance(r, absolute_bearing);
  // u uᵀ and t tᵀ are orthogonal projections: the determinant of their weighted sum is the product.
  return {radial * xx + tangential * yy, (radial - tangential) * xy, radial * yy + tangential * xx, radial * tangential};
}

/// A sensor's heading and sensing region in the form the branch-free tests below use.
struct SensorFrame {
  explicit SensorFrame(double heading, const SensingRegion& region)
      : cos_heading(std::cos(heading)), sin_heading(std::sin(heading)),
        max_range_squared(region.max_range * region.max_range),
        cos_half_fov(region.fov >= 2.0 * std::numbers::pi ? -2.0 : std::cos(0.5 * region.fov)),
        max_range(region.max_range), detection(region.detection), weighted(!region.detection.certain()) {}
  double cos_heading, sin_heading;
  double max_range_squared;
  double cos_half_fov;  ///< below -1 when the field of view is the full circle
  double max_range;
  DetectionModel detection;
  bool weighted;  ///< whether p_D < 1 somewhere: the terms are then expected information
};

/// Whether offset (dx, dy) is inside the region: r² ≤ max_range² and the angle between the offset
/// and the heading at most fov / 2, i.e. (d · heading) ≥ r cos(fov / 2), which needs no angle
/// wrapping. A bool for double, a lane mask for Lanes.
template <class T>
auto inside_region(const SensorFrame& frame, T dx, T dy) {
  const T r2 = dx * dx + dy * dy, along = dx * frame.cos_heading + dy * frame.sin_heading;
  return (r2 <= frame.max_range_squared) & (along >= frame.cos_half_fov * square_root(r2));
}

/// |β| = atan2(|d × heading|, d · heading), elementwise.
inline double absolute_bearing(const SensorFrame& frame, double dx, double dy) {
  return std::atan2(std::abs(frame.cos_heading * dy - frame.sin_heading * dx),
                    dx * frame.cos_heading + dy * frame.sin_heading);
}
template <class L, class = std::enable_if_t<!std::is_arithmetic_v<L>>>
L absolute_bearing(const SensorFrame& frame, L dx, L dy) {
  for (std::size_t i = 0; i < lane_count<L>; ++i) dx[i] = absolute_bearing(frame, double{dx[i]}, double{dy[i]});
  return dx;
}

/// Whether a sensor's information depends on its frame: a sensing region, bearing-dependent
/// noise, or a detection probability below 1 (which may fall with the range).
inline bool needs_frame(const SensingRegion& region, const SensorNoise& noise) {
  return !region.unlimited() || noise.range.per_radian != 0.0 || noise.bearing.per_radian != 0.0 ||
         !region.detection.certain();
}

/// The expected information p·M of a term M detected with probability p (det(pM) = p² det M).
template <class T>
Information<T> expected_information(const Information<T>& m, T p) {
  return {p * m.a, p * m.b, p * m.c, p * p * m.d};
}

/// `information_form` of a sensor with a sensing region, possibly bearing-dependent noise and
/// p_D < 1: zero outside the region, the expected information p_D(r)·M inside (DESIGN.md §10).
/// With p_D = 1 nothing is multiplied, so those terms keep their bits.
template <class T>
Information<T> information_form(SensorKind kind, const SensorNoise& noise, const SensorFrame& frame, T dx, T dy) {
  const bool by_bearing = noise.range.per_radian != 0.0 || noise.bearing.per_radian != 0.0;
  const Information<T> y =
      information_form(kind, noise, dx, dy, by_bearing ? absolute_bearing(frame, dx, dy) : T{});
  const auto inside = inside_region(frame, dx, dy);
  const T zero{};
  const Information<T> seen{inside ? y.a : zero, inside ? y.b : zero, inside ? y.c : zero, inside ? y.d : zero};
  if (!frame.weighted) return seen;
  return expected_information(seen, frame.detection.at_distance(square_root(dx * dx + dy * dy), frame.max_range));
}

/// The information a measurement from `pose` adds about a target at (x, y), zero outside
/// `region`: what `measurement_information` returns, with its determinant, so that code which
/// needs both does the same arithmetic.
inline Information<> pose_information(SensorKind kind, const SensorNoise& noise, const Pose& pose, double x, double y,
                                      const SensingRegion& region) {
  const double dx = x - pose.x, dy = y - pose.y;
  return needs_frame(region, noise) ? information_form(kind, noise, SensorFrame(pose.theta, region), dx, dy)
                                    : information_form(kind, noise, dx, dy);
}

}  // namespace mrtt::detail
