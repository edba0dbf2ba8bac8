#include "messages.hpp"

#include <algorithm>
#include <cmath>

#include "online/message_fields.hpp"

namespace mrtt::dds_io {

namespace {

// A sequence of n elements from Cyclone's allocator, released with the sample.
template <class Sequence>
auto* allocate(Sequence& sequence, std::size_t n) {
  using Element = std::remove_pointer_t<decltype(sequence._buffer)>;
  sequence._maximum = sequence._length = static_cast<std::uint32_t>(n);
  sequence._buffer = n == 0 ? nullptr : static_cast<Element*>(dds_alloc(n * sizeof(Element)));
  sequence._release = true;
  for (std::size_t i = 0; i < n; ++i) sequence._buffer[i] = Element{};
  return sequence._buffer;
}

void names(dds_sequence_string& out, const std::vector<int>& robots, const std::vector<std::string>& robot_names) {
  char** names = allocate(out, robots.size());
  for (std::size_t k = 0; k < robots.size(); ++k) names[k] = copy(robot_names[static_cast<std::size_t>(robots[k])]);
}

}  // namespace

std_msgs_msg_dds__Header_ header(double stamp, const std::string& frame_id) {
  return {.stamp = to_stamp(stamp), .frame_id = copy(frame_id)};
}

double to_seconds(const builtin_interfaces_msg_dds__Time_& stamp) { return stamp.sec + 1e-9 * stamp.nanosec; }

builtin_interfaces_msg_dds__Time_ to_stamp(double seconds) {
  double whole = std::floor(seconds);
  double nanoseconds = std::round((seconds - whole) * 1e9);
  if (nanoseconds >= 1e9) {
    whole += 1.0;
    nanoseconds -= 1e9;
  }
  return {.sec = static_cast<std::int32_t>(whole), .nanosec = static_cast<std::uint32_t>(nanoseconds)};
}

Pose to_pose(const Odometry& odometry) {
  const geometry_msgs_msg_dds__Point_& p = odometry.pose.pose.position;
  const geometry_msgs_msg_dds__Quaternion_& q = odometry.pose.pose.orientation;
  return {p.x, p.y, online::yaw_of(q.x, q.y, q.z, q.w)};
}

Sample<Odometry> to_odometry(const Pose& pose, double stamp, const std::string& frame_id, const std::string& child_frame_id) {
  Sample<Odometry> odometry(nav_msgs_msg_dds__Odometry__desc);
  odometry->header = header(stamp, frame_id);
  odometry->child_frame_id = copy(child_frame_id);
  odometry->pose.pose.position.x = pose.x;
  odometry->pose.pose.position.y = pose.y;
  const online::PlanarQuaternion q = online::quaternion_of(pose.theta);
  odometry->pose.pose.orientation.z = q.z;
  odometry->pose.pose.orientation.w = q.w;
  return odometry;
}

Twist to_twist(const Action& action) {
  Twist twist{};
  twist.linear.x = action.v;
  twist.angular.z = action.omega;
  return twist;
}

Action to_action(const Twist& twist) { return {twist.linear.x, twist.angular.z}; }

std::optional<TargetObservation> to_observation(const MeasurementMessage& message, int robot) {
  const geometry_msgs_msg_dds__Pose2D_& pose = message.sensor_pose;
  return online::labelled_observation(to_seconds(message.header.stamp), message.target, robot, message.kind,
                                      message.range, message.bearing, {pose.x, pose.y, pose.theta});
}

Sample<MeasurementMessage> to_message(const TargetObservation& m, const std::string& robot_name,
                                      const std::string& frame_id) {
  const Observation& z = m.observation;
  Sample<MeasurementMessage> message(mrtt_msgs_msg_dds__Measurement__desc);
  message->header = header(m.stamp, frame_id);
  message->robot = copy(robot_name);
  message->target = static_cast<std::uint32_t>(m.target);
  message->kind = online::kind_of(z.sensor);
  if (measures_range(z.sensor)) message->range = z.value(0);
  if (measures_bearing(z.sensor)) message->bearing = z.value(z.value.size() - 1);
  message->sensor_pose = {.x = z.pose.x, .y = z.pose.y, .theta = z.pose.theta};
  return message;
}

Sample<TargetEstimates> to_message(const std::vector<Estimate>& estimates, double stamp, const std::string& frame_id) {
  Sample<TargetEstimates> message(mrtt_msgs_msg_dds__TargetEstimates__desc);
  message->header = header(stamp, frame_id);
  geometry_msgs_msg_dds__PoseWithCovariance_* targets = allocate(message->targets, estimates.size());
  for (std::size_t j = 0; j < estimates.size(); ++j) {
    targets[j].pose.position.x = estimates[j].mean.x();
    targets[j].pose.position.y = estimates[j].mean.y();
    targets[j].pose.orientation.w = 1.0;
    // Row-major 6x6 over (x, y, z, roll, pitch, yaw): the 2x2 position block.
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 2; ++c) targets[j].covariance[6 * r + c] = estimates[j].covariance(r, c);
  }
  return message;
}

std::vector<Estimate> to_estimates(const TargetEstimates& message) {
  std::vector<Estimate> estimates;
  for (std::uint32_t j = 0; j < message.targets._length; ++j) {
    const geometry_msgs_msg_dds__PoseWithCovariance_& target = message.targets._buffer[j];
    Estimate& estimate = estimates.emplace_back();
    estimate.mean = {target.pose.position.x, target.pose.position.y};
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 2; ++c) estimate.covariance(r, c) = target.covariance[6 * r + c];
  }
  return estimates;
}

Sample<AssignmentMessage> to_message(const online::TeamPlan& plan, const std::vector<std::string>& robot_names,
                                     double stamp) {
  Sample<AssignmentMessage> message(mrtt_msgs_msg_dds__Assignment__desc);
  message->header = header(stamp, "");
  message->algorithm = copy(std::string(to_string(plan.assignment.algorithm)));
  message->team_size = static_cast<std::uint32_t>(plan.assignment.team_size);
  message->value = plan.assignment.value;
  mrtt_msgs_msg_dds__Team_* teams = allocate(message->teams, plan.assignment.teams.size());
  for (std::size_t t = 0; t < plan.assignment.teams.size(); ++t) {
    const TeamAssignment& team = plan.assignment.teams[t];
    teams[t].target = static_cast<std::uint32_t>(team.target);
    teams[t].quality = team.quality;
    names(teams[t].robots, team.robots, robot_names);
    geometry_msgs_msg_dds__Twist_* actions = allocate(teams[t].actions, team.robots.size());
    for (std::size_t k = 0; k < team.robots.size(); ++k)
      actions[k] = to_twist(plan.commands[static_cast<std::size_t>(team.robots[k])]);
  }
  names(message->idle_robots, plan.assignment.idle_robots, robot_names);
  names(message->failed_robots, plan.failed_robots, robot_names);
  assign(message->uncovered_targets, plan.assignment.uncovered_targets);
  return message;
}

std::vector<TeamAssignment> to_teams(const AssignmentMessage& message, const std::vector<std::string>& robot_names,
                                     std::size_t targets) {
  std::vector<TeamAssignment> teams;
  for (std::uint32_t t = 0; t < message.teams._length; ++t) {
    const mrtt_msgs_msg_dds__Team_& team = message.teams._buffer[t];
    if (team.target >= targets) continue;
    TeamAssignment& measuring = teams.emplace_back(TeamAssignment{.target = static_cast<int>(team.target)});
    for (std::uint32_t k = 0; k < team.robots._length; ++k) {
      const auto name = std::find(robot_names.begin(), robot_names.end(), team.robots._buffer[k]);
      if (name != robot_names.end()) measuring.robots.push_back(static_cast<int>(name - robot_names.begin()));
    }
  }
  return teams;
}

Sample<PoseArray> to_pose_array(const std::vector<Eigen::Vector2d>& positions, double stamp, const std::string& frame_id) {
  Sample<PoseArray> message(geometry_msgs_msg_dds__PoseArray__desc);
  message->header = header(stamp, frame_id);
  geometry_msgs_msg_dds__Pose_* poses = allocate(message->poses, positions.size());
  for (std::size_t j = 0; j < positions.size(); ++j) {
    poses[j].position.x = positions[j].x();
    poses[j].position.y = positions[j].y();
    poses[j].orientation.w = 1.0;
  }
  return message;
}

}  // namespace mrtt::dds_io
