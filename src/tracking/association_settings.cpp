#include "mrtt/tracking/association_settings.hpp"

#include <string>

#include "mrtt/error.hpp"
#include "mrtt/problem/instance.hpp"

namespace mrtt {

namespace {

std::string number(double value) { return std::to_string(value); }

void require_probability(double p, const char* field) {  // in (0, 1]; NaN fails
  if (!(p > 0.0 && p <= 1.0)) throw InvalidInput(field, "must be in (0, 1], got " + number(p));
}

}  // namespace

std::string_view to_string(Association association) { return association == Association::gnn ? "gnn" : "jpda"; }

std::optional<Association> parse_association(std::string_view name) {
  if (name == "gnn") return Association::gnn;
  if (name == "jpda") return Association::jpda;
  return std::nullopt;
}

void validate(const AssociationSettings& s) {
  require_probability(s.detection.probability, "detection_probability");
  if (!std::isnan(s.detection.edge_probability)) require_probability(s.detection.edge_probability, "p_edge");
  if (!(s.clutter_rate >= 0.0 && std::isfinite(s.clutter_rate)))
    throw InvalidInput("clutter_rate", "must be finite and >= 0, got " + number(s.clutter_rate));
  if (!(s.clutter_range > 0.0 && std::isfinite(s.clutter_range)))
    throw InvalidInput("clutter_range", "must be finite and > 0, got " + number(s.clutter_range));
  if (!(s.gate_probability > 0.0 && s.gate_probability < 1.0))
    throw InvalidInput("gate_probability", "must be in (0, 1), got " + number(s.gate_probability));
  if (!(s.dt > 0.0 && std::isfinite(s.dt))) throw InvalidInput("dt", "must be finite and > 0, got " + number(s.dt));
  if (!s.birth_model.process_noise.allFinite())
    throw InvalidInput("birth_model.process_noise", "is not finite");
  validate_covariance(s.birth_covariance, "birth_covariance");
  if (!(s.min_crossing_angle > 0.0 && s.min_crossing_angle < std::numbers::pi / 2))
    throw InvalidInput("min_crossing_angle", "must be in (0, pi/2) rad, got " + number(s.min_crossing_angle));
  if (s.confirm_hits < 1 || s.confirm_steps < s.confirm_hits)
    throw InvalidInput("confirm", "must be [M, N] with 1 <= M <= N, got [" + std::to_string(s.confirm_hits) + ", " +
                                      std::to_string(s.confirm_steps) + "]");
  if (s.miss_limit < 1) throw InvalidInput("miss_limit", "must be >= 1, got " + std::to_string(s.miss_limit));
  if (!(s.max_trace > 0.0)) throw InvalidInput("max_trace", "must be > 0 (inf: no limit), got " + number(s.max_trace));
  if (s.max_joint_events < 1)
    throw InvalidInput("max_joint_events", "must be >= 1, got " + std::to_string(s.max_joint_events));
  if (s.max_tracks < 1) throw InvalidInput("max_tracks", "must be >= 1, got " + std::to_string(s.max_tracks));
}

double clutter_intensity(const AssociationSettings& settings, SensorKind sensor, const SensingRegion& region) {
  const double range_extent = std::isfinite(region.max_range) ? region.max_range : settings.clutter_range;
  double volume = 1.0;
  if (measures_range(sensor)) volume *= range_extent;
  if (measures_bearing(sensor)) volume *= region.fov;
  return settings.clutter_rate / volume;
}

}  // namespace mrtt
