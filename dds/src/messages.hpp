#pragma once
/// Conversions between the DDS samples (the C structs idlc generates from the ROS 2 types) and
/// the library's plain types. An outgoing sample with strings or sequences owns them (Sample).

#include <geometry_msgs/msg/PoseArray.h>
#include <geometry_msgs/msg/Twist.h>
#include <mrtt_msgs/msg/Assignment.h>
#include <mrtt_msgs/msg/Measurement.h>
#include <mrtt_msgs/msg/TargetEstimates.h>
#include <nav_msgs/msg/Odometry.h>

#include <algorithm>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mrtt/tracking/target_bank.hpp"
#include "online/team_planner.hpp"

namespace mrtt::dds_io {

using Odometry = nav_msgs_msg_dds__Odometry_;
using Twist = geometry_msgs_msg_dds__Twist_;
using MeasurementMessage = mrtt_msgs_msg_dds__Measurement_;
using TargetEstimates = mrtt_msgs_msg_dds__TargetEstimates_;
using AssignmentMessage = mrtt_msgs_msg_dds__Assignment_;
using PoseArray = geometry_msgs_msg_dds__PoseArray_;

/// A sample whose strings and sequences were allocated with Cyclone's allocator, freed with it.
template <class T>
class Sample {
 public:
  explicit Sample(const dds_topic_descriptor_t& type) : type_(&type) {}
  ~Sample() { dds_sample_free(&value_, type_, DDS_FREE_CONTENTS); }
  Sample(Sample&& other) noexcept : type_(other.type_), value_(std::exchange(other.value_, T{})) {}
  Sample(const Sample&) = delete;
  Sample& operator=(const Sample&) = delete;
  T& operator*() { return value_; }
  const T& operator*() const { return value_; }
  T* operator->() { return &value_; }

 private:
  const dds_topic_descriptor_t* type_;
  T value_{};
};

/// Fills a sequence of a sample with `values`, in Cyclone's allocator (released with the sample).
template <class Sequence, class Range>
void assign(Sequence& sequence, const Range& values) {
  using Element = std::remove_pointer_t<decltype(sequence._buffer)>;
  sequence._maximum = sequence._length = static_cast<std::uint32_t>(values.size());
  sequence._buffer = values.empty() ? nullptr : static_cast<Element*>(dds_alloc(values.size() * sizeof(Element)));
  sequence._release = true;
  std::copy(values.begin(), values.end(), sequence._buffer);
}
/// A string of a sample, in Cyclone's allocator.
inline char* copy(const std::string& text) { return dds_string_dup(text.c_str()); }
std_msgs_msg_dds__Header_ header(double stamp, const std::string& frame_id);

/// builtin_interfaces/Time in seconds, and back (nanoseconds rounded, as ROS's fromSec does).
double to_seconds(const builtin_interfaces_msg_dds__Time_& stamp);
builtin_interfaces_msg_dds__Time_ to_stamp(double seconds);

/// Planar pose of an odometry message: position x, y and the yaw of its orientation.
Pose to_pose(const Odometry& odometry);
Sample<Odometry> to_odometry(const Pose& pose, double stamp, const std::string& frame_id, const std::string& child_frame_id);

Twist to_twist(const Action& action);
Action to_action(const Twist& twist);

/// None for an unknown kind; the robot name is resolved by the caller.
std::optional<TargetObservation> to_observation(const MeasurementMessage& message, int robot);
Sample<MeasurementMessage> to_message(const TargetObservation& measurement, const std::string& robot_name,
                                      const std::string& frame_id);

Sample<TargetEstimates> to_message(const std::vector<Estimate>& estimates, double stamp, const std::string& frame_id);
/// The estimates of a TargetEstimates message (the x/y block of each covariance), unchecked.
std::vector<Estimate> to_estimates(const TargetEstimates& message);
/// The plan's assignment with robot names; team actions as twists.
Sample<AssignmentMessage> to_message(const online::TeamPlan& plan, const std::vector<std::string>& robot_names,
                                     double stamp);

/// The teams of an Assignment message, in its order, with the robots named in `robot_names`
/// (others left out) and the targets below `targets` (others left out): what the world measures.
std::vector<TeamAssignment> to_teams(const AssignmentMessage& message, const std::vector<std::string>& robot_names,
                                     std::size_t targets);

/// The targets' true positions (identity orientations).
Sample<PoseArray> to_pose_array(const std::vector<Eigen::Vector2d>& positions, double stamp, const std::string& frame_id);

}  // namespace mrtt::dds_io
