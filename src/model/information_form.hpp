#pragma once
/// One measurement's Fisher information in closed form, shared by `measurement_information` and
/// the quality table's loops over targets: T is double or a vector of lanes, and the code is
/// branch-free so both do the same arithmetic.

#include "lanes.hpp"
#include "mrtt/model/sensor.hpp"

namespace mrtt::detail {

/// Symmetric 2×2 information matrix [[a, b], [b, c]].
template <class T = double>
struct Information {
  T a{}, b{}, c{};
};

/// Information about a target at offset (dx, dy) from the sensor. With the radial unit vector
/// u = d / r and the tangential t = (-u_y, u_x), a range row adds u uᵀ / σr²(r) and a bearing row
/// t tᵀ / (r² σb²(r)). At zero range the measurement carries nothing: the divisions then run on
/// r = 1 (never 0, since a valid noise model has σ²(1) > 0) and are multiplied away.
template <class T>
Information<T> information_form(SensorKind kind, const SensorNoise& noise, T dx, T dy) {
  const T zero{}, r2 = dx * dx + dy * dy;
  const auto seen = r2 > zero;
  const T safe_r2 = seen ? r2 : zero + 1.0;
  const T inverse_r2 = 1.0 / safe_r2, r = square_root(safe_r2);
  const T xx = dx * dx * inverse_r2, xy = dx * dy * inverse_r2, yy = dy * dy * inverse_r2;  // u uᵀ
  const T radial = (seen ? zero + (measures_range(kind) ? 1.0 : 0.0) : zero) / noise.range.variance(r);
  const T tangential = (seen ? zero + (measures_bearing(kind) ? inverse_r2 : zero) : zero) / noise.bearing.variance(r);
  return {radial * xx + tangential * yy, (radial - tangential) * xy, radial * yy + tangential * xx};
}

}  // namespace mrtt::detail
