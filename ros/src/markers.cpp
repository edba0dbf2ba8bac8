#include "markers.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "mrtt/estimation/confidence_ellipse.hpp"

namespace mrtt::ros_io {
namespace {

constexpr int ellipse_points = 48;

std_msgs::ColorRGBA color(float r, float g, float b, float a = 1.0F) {
  std_msgs::ColorRGBA c;
  c.r = r;
  c.g = g;
  c.b = b;
  c.a = a;
  return c;
}

std_msgs::ColorRGBA target_color(int target) {
  static const std::array palette{color(0.12F, 0.47F, 0.71F), color(1.0F, 0.50F, 0.05F), color(0.17F, 0.63F, 0.17F),
                                  color(0.84F, 0.15F, 0.16F), color(0.58F, 0.40F, 0.74F), color(0.55F, 0.34F, 0.29F),
                                  color(0.89F, 0.47F, 0.76F), color(0.09F, 0.75F, 0.81F)};
  return palette[static_cast<std::size_t>(target) % palette.size()];
}

geometry_msgs::Point point(double x, double y) {
  geometry_msgs::Point p;
  p.x = x;
  p.y = y;
  return p;
}

visualization_msgs::Marker marker(const std::string& ns, int id, int type, const ros::Time& stamp,
                                  const std::string& frame_id) {
  visualization_msgs::Marker m;
  m.header.stamp = stamp;
  m.header.frame_id = frame_id;
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  return m;
}

// The 95 % confidence ellipse of a 2-D Gaussian, as a closed line strip.
std::vector<geometry_msgs::Point> ellipse(const Estimate& estimate) {
  const ConfidenceEllipse e = confidence_ellipse(estimate.covariance);
  const Eigen::Matrix2d axes =
      Eigen::Rotation2Dd(e.angle).toRotationMatrix() * Eigen::Vector2d(e.major, e.minor).asDiagonal();
  std::vector<geometry_msgs::Point> points;
  for (int k = 0; k <= ellipse_points; ++k) {
    const double a = 2.0 * std::numbers::pi * k / ellipse_points;
    const Eigen::Vector2d p = estimate.mean + axes * Eigen::Vector2d(std::cos(a), std::sin(a));
    points.push_back(point(p.x(), p.y()));
  }
  return points;
}

// Every other segment of a closed line strip: a dashed outline, as a line list.
std::vector<geometry_msgs::Point> dashed(const std::vector<geometry_msgs::Point>& strip) {
  std::vector<geometry_msgs::Point> dashes;
  for (std::size_t k = 0; k + 1 < strip.size(); k += 2) dashes.insert(dashes.end(), {strip[k], strip[k + 1]});
  return dashes;
}

// What names target j of the plan in colours and marker ids: its index, or with detections the
// id of its track.
int target_key(const online::TeamPlan& plan, int target) {
  return plan.tracks.empty() ? target : plan.tracks[static_cast<std::size_t>(target)].id;
}

/// A sensing region as a fan of triangles about the robot: a disc, or the wedge of its field of
/// view; an unlimited range reaches `unlimited_reach`.
std::vector<geometry_msgs::Point> region_fan(const Pose& pose, const SensingRegion& region, double unlimited_reach) {
  const double reach = std::isfinite(region.max_range) ? region.max_range : unlimited_reach;
  const int pieces = std::max(2, static_cast<int>(std::ceil(ellipse_points * region.fov / (2.0 * std::numbers::pi))));
  const auto rim = [&](int k) {
    const double a = pose.theta - region.fov / 2 + region.fov * k / pieces;
    return point(pose.x + reach * std::cos(a), pose.y + reach * std::sin(a));
  };
  std::vector<geometry_msgs::Point> triangles;
  for (int k = 0; k < pieces; ++k) triangles.insert(triangles.end(), {point(pose.x, pose.y), rim(k), rim(k + 1)});
  return triangles;
}

}  // namespace

visualization_msgs::MarkerArray plan_markers(const Scenario& scenario, const online::TeamPlan& plan,
                                             const online::RobotRoster& roster, const std::vector<Estimate>& estimates,
                                             const ros::Time& stamp, const std::string& frame_id) {
  using visualization_msgs::Marker;
  visualization_msgs::MarkerArray array;

  std::vector<int> target_of(static_cast<std::size_t>(roster.size()), -1);
  for (const TeamAssignment& team : plan.assignment.teams)
    for (int robot : team.robots) target_of[static_cast<std::size_t>(robot)] = team.target;

  for (int i = 0; i < roster.size(); ++i) {
    const std::optional<Pose> pose = roster.pose(i);
    if (!pose) continue;
    Marker m = marker("robots", i, Marker::ARROW, stamp, frame_id);
    m.pose.position = point(pose->x, pose->y);
    m.pose.orientation.z = std::sin(pose->theta / 2.0);
    m.pose.orientation.w = std::cos(pose->theta / 2.0);
    m.scale.x = 0.8;
    m.scale.y = m.scale.z = 0.25;
    const int target = target_of[static_cast<std::size_t>(i)];
    m.color = roster.up(i, plan.time) ? (target >= 0 ? target_color(target_key(plan, target)) : color(0.5F, 0.5F, 0.5F))
                                      : color(0.2F, 0.2F, 0.2F, 0.3F);
    array.markers.push_back(m);

    const SensingRegion region = sensing_region(scenario, i);
    if (region.unlimited() || !roster.up(i, plan.time)) continue;  // a robot down senses nothing
    Marker fan = marker("sensing", i, Marker::TRIANGLE_LIST, stamp, frame_id);
    fan.points = region_fan(*pose, region, std::hypot(scenario.world.width, scenario.world.height));
    fan.scale.x = fan.scale.y = fan.scale.z = 1.0;
    fan.color = m.color;
    fan.color.a = 0.12F;
    array.markers.push_back(fan);
  }

  const bool tracks = !plan.tracks.empty();
  const ros::Duration track_lifetime(2.0 * scenario.dt);
  for (std::size_t j = 0; j < estimates.size(); ++j) {
    const int id = target_key(plan, static_cast<int>(j));
    const bool tentative = tracks && plan.tracks[j].status != TrackStatus::confirmed;
    const Eigen::Vector2d& at = estimates[j].mean;
    Marker outline = marker("ellipses", id, tentative ? Marker::LINE_LIST : Marker::LINE_STRIP, stamp, frame_id);
    outline.points = tentative ? dashed(ellipse(estimates[j])) : ellipse(estimates[j]);
    outline.scale.x = tentative ? 0.05 : 0.1;
    outline.color = target_color(id);
    if (tracks) outline.lifetime = track_lifetime;
    array.markers.push_back(outline);
    if (tentative) continue;

    Marker mean = marker("estimates", id, Marker::SPHERE, stamp, frame_id);
    mean.pose.position = point(at.x(), at.y());
    mean.scale.x = mean.scale.y = mean.scale.z = 0.3;
    mean.color = target_color(id);
    if (tracks) mean.lifetime = track_lifetime;
    array.markers.push_back(mean);
    if (!tracks) continue;

    Marker label = marker("track_ids", id, Marker::TEXT_VIEW_FACING, stamp, frame_id);
    label.pose.position = point(at.x() + 0.4, at.y() + 0.4);
    label.scale.z = 0.6;
    label.color = color(1.0F, 1.0F, 1.0F);
    label.text = std::to_string(id);
    label.lifetime = track_lifetime;
    array.markers.push_back(label);
  }

  Marker lines = marker("teams", 0, Marker::LINE_LIST, stamp, frame_id);
  lines.scale.x = 0.08;
  for (const TeamAssignment& team : plan.assignment.teams)
    for (int robot : team.robots) {
      const Pose pose = *roster.pose(robot);
      const Eigen::Vector2d& target = estimates[static_cast<std::size_t>(team.target)].mean;
      lines.points.push_back(point(pose.x, pose.y));
      lines.points.push_back(point(target.x(), target.y()));
      lines.colors.push_back(target_color(target_key(plan, team.target)));
      lines.colors.push_back(target_color(target_key(plan, team.target)));
    }
  lines.color = color(1.0F, 1.0F, 1.0F);
  array.markers.push_back(lines);
  return array;
}

visualization_msgs::Marker scan_marker(const std::vector<Scan>& scans, const ros::Time& stamp, const std::string& frame_id) {
  visualization_msgs::Marker points = marker("detections", 0, visualization_msgs::Marker::POINTS, stamp, frame_id);
  points.scale.x = points.scale.y = 0.15;
  points.color = color(1.0F, 1.0F, 0.2F, 0.9F);
  for (const Scan& scan : scans) {
    if (scan.sensor != SensorKind::range_bearing) continue;
    for (const Detection& z : scan.detections) {
      const double heading = scan.pose.theta + z(1);
      points.points.push_back(point(scan.pose.x + z(0) * std::cos(heading), scan.pose.y + z(0) * std::sin(heading)));
    }
  }
  return points;
}

namespace {

// A robot's arrow at `pose` (namespace `name`, id 0).
visualization_msgs::Marker robot_arrow(const std::string& name, const Pose& pose, const std_msgs::ColorRGBA& colour,
                                       const ros::Time& stamp, const std::string& frame_id) {
  visualization_msgs::Marker arrow = marker(name, 0, visualization_msgs::Marker::ARROW, stamp, frame_id);
  arrow.pose.position = point(pose.x, pose.y);
  arrow.pose.orientation.z = std::sin(pose.theta / 2.0);
  arrow.pose.orientation.w = std::cos(pose.theta / 2.0);
  arrow.scale.x = 0.8;
  arrow.scale.y = arrow.scale.z = 0.25;
  arrow.color = colour;
  return arrow;
}

// The line from a robot to the estimate it tracks; deleted when it tracks none.
visualization_msgs::Marker target_line(const std::string& name, int id, const Pose& pose, const Estimate* tracked,
                                       const std_msgs::ColorRGBA& colour, const ros::Time& stamp, const std::string& frame_id) {
  visualization_msgs::Marker line = marker(name, id, visualization_msgs::Marker::LINE_LIST, stamp, frame_id);
  line.scale.x = 0.06;
  line.color = colour;
  if (tracked) line.points = {point(pose.x, pose.y), point(tracked->mean.x(), tracked->mean.y())};
  else line.action = visualization_msgs::Marker::DELETE;
  return line;
}

}  // namespace

visualization_msgs::MarkerArray robot_markers(const std::string& name, const Pose& pose, int target,
                                              const std::vector<Estimate>& beliefs, const ros::Time& stamp,
                                              const std::string& frame_id) {
  using visualization_msgs::Marker;
  visualization_msgs::MarkerArray array;
  const std_msgs::ColorRGBA colour = target >= 0 ? target_color(target) : color(0.5F, 0.5F, 0.5F);
  array.markers.push_back(robot_arrow(name, pose, colour, stamp, frame_id));
  for (std::size_t j = 0; j < beliefs.size(); ++j) {
    Marker outline = marker(name, 1 + static_cast<int>(j), Marker::LINE_STRIP, stamp, frame_id);
    outline.points = ellipse(beliefs[j]);
    outline.scale.x = 0.03;
    outline.color = target_color(static_cast<int>(j));
    outline.color.a = 0.7F;
    array.markers.push_back(outline);
  }
  const bool tracks = target >= 0 && target < static_cast<int>(beliefs.size());
  array.markers.push_back(target_line(name, 1 + static_cast<int>(beliefs.size()), pose,
                                      tracks ? &beliefs[static_cast<std::size_t>(target)] : nullptr, colour, stamp, frame_id));
  return array;
}

visualization_msgs::MarkerArray robot_track_markers(const std::string& name, const Pose& pose, int target,
                                                    std::span<const Track> tracks, const std::vector<Estimate>& predicted,
                                                    const ros::Time& stamp, const std::string& frame_id,
                                                    const ros::Duration& lifetime) {
  using visualization_msgs::Marker;
  visualization_msgs::MarkerArray array;
  const bool aims = target >= 0 && target < static_cast<int>(tracks.size()) && tracks.size() == predicted.size();
  const std_msgs::ColorRGBA colour = aims ? target_color(tracks[static_cast<std::size_t>(target)].id) : color(0.5F, 0.5F, 0.5F);
  array.markers.push_back(robot_arrow(name, pose, colour, stamp, frame_id));
  for (std::size_t j = 0; j < tracks.size() && j < predicted.size(); ++j) {
    const int id = tracks[j].id;
    const bool tentative = tracks[j].status != TrackStatus::confirmed;
    Marker outline = marker(name + "/tracks", id, tentative ? Marker::LINE_LIST : Marker::LINE_STRIP, stamp, frame_id);
    outline.points = tentative ? dashed(ellipse(predicted[j])) : ellipse(predicted[j]);
    outline.scale.x = 0.03;
    outline.color = target_color(id);
    outline.color.a = 0.7F;
    outline.lifetime = lifetime;
    array.markers.push_back(outline);
    if (tentative) continue;
    Marker label = marker(name + "/track_ids", id, Marker::TEXT_VIEW_FACING, stamp, frame_id);
    label.pose.position = point(predicted[j].mean.x() + 0.3, predicted[j].mean.y() - 0.3);
    label.scale.z = 0.4;
    label.color = target_color(id);
    label.text = std::to_string(id);
    label.lifetime = lifetime;
    array.markers.push_back(label);
  }
  array.markers.push_back(
      target_line(name, 1, pose, aims ? &predicted[static_cast<std::size_t>(target)] : nullptr, colour, stamp, frame_id));
  return array;
}

visualization_msgs::MarkerArray link_markers(const std::vector<Pose>& poses, const std::vector<std::array<int, 2>>& delivered,
                                             const std::vector<std::array<int, 2>>& lost, const ros::Time& stamp,
                                             const std::string& frame_id) {
  using visualization_msgs::Marker;
  visualization_msgs::MarkerArray array;
  int id = 0;
  for (const auto* links : {&delivered, &lost}) {
    Marker lines = marker("links", id++, Marker::LINE_LIST, stamp, frame_id);
    lines.scale.x = 0.04;
    lines.color = links == &delivered ? color(0.35F, 0.35F, 0.35F, 0.5F) : color(0.9F, 0.1F, 0.1F, 0.8F);
    for (const auto& [a, b] : *links)
      for (const int robot : {a, b}) lines.points.push_back(point(poses[static_cast<std::size_t>(robot)].x, poses[static_cast<std::size_t>(robot)].y));
    if (lines.points.empty()) lines.action = Marker::DELETE;
    array.markers.push_back(lines);
  }
  return array;
}

}  // namespace mrtt::ros_io
