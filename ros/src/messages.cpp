#include "messages.hpp"

#include "online/message_fields.hpp"

namespace mrtt::ros_io {

Pose to_pose(const nav_msgs::Odometry& odometry) {
  const geometry_msgs::Point& p = odometry.pose.pose.position;
  const geometry_msgs::Quaternion& q = odometry.pose.pose.orientation;
  return {p.x, p.y, online::yaw_of(q.x, q.y, q.z, q.w)};
}

nav_msgs::Odometry to_odometry(const Pose& pose, const ros::Time& stamp, const std::string& frame_id,
                               const std::string& child_frame_id) {
  nav_msgs::Odometry odometry;
  odometry.header.stamp = stamp;
  odometry.header.frame_id = frame_id;
  odometry.child_frame_id = child_frame_id;
  odometry.pose.pose.position.x = pose.x;
  odometry.pose.pose.position.y = pose.y;
  const online::PlanarQuaternion q = online::quaternion_of(pose.theta);
  odometry.pose.pose.orientation.z = q.z;
  odometry.pose.pose.orientation.w = q.w;
  return odometry;
}

geometry_msgs::Twist to_twist(const Action& action) {
  geometry_msgs::Twist twist;
  twist.linear.x = action.v;
  twist.angular.z = action.omega;
  return twist;
}

Action to_action(const geometry_msgs::Twist& twist) { return {twist.linear.x, twist.angular.z}; }

std::optional<TargetObservation> to_observation(const mrtt_ros::Measurement& message, int robot) {
  const geometry_msgs::Pose2D& pose = message.sensor_pose;
  return online::labelled_observation(message.header.stamp.toSec(), message.target, robot, message.kind, message.range,
                                      message.bearing, {pose.x, pose.y, pose.theta});
}

mrtt_ros::Measurement to_message(const TargetObservation& m, const std::string& robot_name, const std::string& frame_id) {
  const Observation& z = m.observation;
  mrtt_ros::Measurement message;
  message.header.stamp.fromSec(m.stamp);
  message.header.frame_id = frame_id;
  message.robot = robot_name;
  message.target = static_cast<std::uint32_t>(m.target);
  message.kind = online::kind_of(z.sensor);
  if (measures_range(z.sensor)) message.range = z.value(0);
  if (measures_bearing(z.sensor)) message.bearing = z.value(z.value.size() - 1);
  message.sensor_pose.x = z.pose.x;
  message.sensor_pose.y = z.pose.y;
  message.sensor_pose.theta = z.pose.theta;
  return message;
}

mrtt_ros::Detections to_message(const Scan& scan, const std::string& robot_name, const ros::Time& stamp,
                                const std::string& frame_id) {
  mrtt_ros::Detections message;
  message.header.stamp = stamp;
  message.header.frame_id = frame_id;
  message.robot = robot_name;
  message.robot_index = static_cast<std::uint32_t>(scan.robot);
  message.kind = online::kind_of(scan.sensor);
  message.sensor_pose.x = scan.pose.x;
  message.sensor_pose.y = scan.pose.y;
  message.sensor_pose.theta = scan.pose.theta;
  message.max_range = scan.region.max_range;
  message.fov = scan.region.fov;
  for (const Detection& z : scan.detections) {
    mrtt_ros::Detection& out = message.detections.emplace_back();
    if (measures_range(scan.sensor)) out.range = z(0);
    if (measures_bearing(scan.sensor)) out.bearing = z(z.size() - 1);
  }
  return message;
}

std::optional<Scan> to_scan(const mrtt_ros::Detections& message, const SensingRegion& modelled) {
  const std::optional<SensorKind> sensor = online::sensor_of_kind(message.kind);
  if (!sensor) return std::nullopt;
  Scan scan{.robot = static_cast<int>(message.robot_index),
            .pose = {message.sensor_pose.x, message.sensor_pose.y, message.sensor_pose.theta},
            .sensor = *sensor,
            .region = {.max_range = message.max_range, .fov = message.fov, .detection = modelled.detection},
            .detections = {}};
  for (const mrtt_ros::Detection& in : message.detections) {
    Detection& z = scan.detections.emplace_back(measurement_size(*sensor));
    if (measures_range(*sensor)) z(0) = in.range;
    if (measures_bearing(*sensor)) z(z.size() - 1) = in.bearing;
  }
  return scan;
}

namespace {

geometry_msgs::PoseWithCovariance to_pose_with_covariance(const Estimate& estimate) {
  geometry_msgs::PoseWithCovariance out;
  out.pose.position.x = estimate.mean.x();
  out.pose.position.y = estimate.mean.y();
  out.pose.orientation.w = 1.0;
  // Row-major 6x6 over (x, y, z, roll, pitch, yaw): the 2x2 position block.
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 2; ++c) out.covariance[static_cast<std::size_t>(6 * r + c)] = estimate.covariance(r, c);
  return out;
}

}  // namespace

mrtt_ros::Tracks to_message(const std::vector<Track>& tracks, const online::ScanCounts& counts, int malformed,
                            const ros::Time& stamp, const std::string& frame_id) {
  mrtt_ros::Tracks message;
  message.header.stamp = stamp;
  message.header.frame_id = frame_id;
  for (const Track& track : tracks) {
    mrtt_ros::Track& out = message.tracks.emplace_back();
    out.id = static_cast<std::uint32_t>(track.id);
    out.status = track.status == TrackStatus::confirmed ? mrtt_ros::Track::CONFIRMED : mrtt_ros::Track::TENTATIVE;
    out.estimate = to_pose_with_covariance(track.estimate);
    out.birth.fromSec(track.birth_time);
  }
  message.steps = static_cast<std::uint32_t>(counts.steps);
  message.scans = static_cast<std::uint32_t>(counts.scans);
  message.late_scans = static_cast<std::uint32_t>(counts.late);
  message.malformed_scans = static_cast<std::uint32_t>(malformed);
  return message;
}

mrtt_ros::TargetEstimates to_message(const std::vector<Estimate>& estimates, const ros::Time& stamp,
                                     const std::string& frame_id) {
  mrtt_ros::TargetEstimates message;
  message.header.stamp = stamp;
  message.header.frame_id = frame_id;
  for (const Estimate& estimate : estimates) message.targets.push_back(to_pose_with_covariance(estimate));
  return message;
}

std::vector<Estimate> to_estimates(const mrtt_ros::TargetEstimates& message) {
  std::vector<Estimate> estimates;
  for (const geometry_msgs::PoseWithCovariance& target : message.targets) {
    Estimate& estimate = estimates.emplace_back();
    estimate.mean = {target.pose.position.x, target.pose.position.y};
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 2; ++c) estimate.covariance(r, c) = target.covariance[static_cast<std::size_t>(6 * r + c)];
  }
  return estimates;
}

mrtt_ros::Assignment to_message(const online::TeamPlan& plan, const std::vector<std::string>& robot_names,
                                const ros::Time& stamp) {
  mrtt_ros::Assignment message;
  message.header.stamp = stamp;
  message.algorithm = std::string(to_string(plan.assignment.algorithm));
  message.team_size = static_cast<std::uint32_t>(plan.assignment.team_size);
  message.value = plan.assignment.value;
  const auto target_name = [&](int target) {  // with detections, the track's id
    return static_cast<std::uint32_t>(plan.tracks.empty() ? target : plan.tracks[static_cast<std::size_t>(target)].id);
  };
  for (const TeamAssignment& team : plan.assignment.teams) {
    mrtt_ros::Team out;
    out.target = target_name(team.target);
    out.quality = team.quality;
    for (int robot : team.robots) {
      out.robots.push_back(robot_names[static_cast<std::size_t>(robot)]);
      out.actions.push_back(to_twist(plan.commands[static_cast<std::size_t>(robot)]));
    }
    message.teams.push_back(out);
  }
  for (int robot : plan.assignment.idle_robots) message.idle_robots.push_back(robot_names[static_cast<std::size_t>(robot)]);
  for (int robot : plan.failed_robots) message.failed_robots.push_back(robot_names[static_cast<std::size_t>(robot)]);
  for (int target : plan.assignment.uncovered_targets) message.uncovered_targets.push_back(target_name(target));
  return message;
}

}  // namespace mrtt::ros_io
