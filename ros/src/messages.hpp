#pragma once
/// Conversions between the ROS messages and the planner's plain types.

#include <geometry_msgs/Twist.h>
#include <mrtt_ros/Assignment.h>
#include <mrtt_ros/Detections.h>
#include <mrtt_ros/Measurement.h>
#include <mrtt_ros/TargetEstimates.h>
#include <mrtt_ros/Tracks.h>
#include <nav_msgs/Odometry.h>

#include <optional>
#include <string>
#include <vector>

#include "online/team_planner.hpp"
#include "mrtt/tracking/target_bank.hpp"

namespace mrtt::ros_io {

/// Planar pose of an odometry message: position x, y and the yaw of its orientation.
Pose to_pose(const nav_msgs::Odometry& odometry);
nav_msgs::Odometry to_odometry(const Pose& pose, const ros::Time& stamp, const std::string& frame_id,
                               const std::string& child_frame_id);

geometry_msgs::Twist to_twist(const Action& action);
Action to_action(const geometry_msgs::Twist& twist);

/// None for an unknown kind; the robot name is resolved by the caller.
std::optional<TargetObservation> to_observation(const mrtt_ros::Measurement& message, int robot);
mrtt_ros::Measurement to_message(const TargetObservation& measurement, const std::string& robot_name,
                                 const std::string& frame_id);

/// A scan as robot `robot_name` reports it, stamped `stamp`.
mrtt_ros::Detections to_message(const Scan& scan, const std::string& robot_name, const ros::Time& stamp,
                                const std::string& frame_id);
/// The scan of a Detections message: its pose, sensor kind, detections and region limits, with
/// the detection model (p_D) of `modelled`, the scenario's region of the robot. None for an
/// unknown kind; the values are not checked (validate_scans judges them).
std::optional<Scan> to_scan(const mrtt_ros::Detections& message, const SensingRegion& modelled);
/// The tracks at the tracker's time `stamp`, with the planner's counts.
mrtt_ros::Tracks to_message(const std::vector<Track>& tracks, const online::ScanCounts& counts, int malformed,
                            const ros::Time& stamp, const std::string& frame_id);

mrtt_ros::TargetEstimates to_message(const std::vector<Estimate>& estimates, const ros::Time& stamp,
                                     const std::string& frame_id);
/// The estimates of a TargetEstimates message (the x/y block of each covariance), unchecked.
std::vector<Estimate> to_estimates(const mrtt_ros::TargetEstimates& message);
/// The plan's assignment with robot names; team actions as twists. With detections a team's
/// target (and an uncovered one) is its track's id.
mrtt_ros::Assignment to_message(const online::TeamPlan& plan, const std::vector<std::string>& robot_names,
                                const ros::Time& stamp);

}  // namespace mrtt::ros_io
