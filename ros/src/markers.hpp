#pragma once
/// The planner's picture for RViz: robots (coloured by the target they track, grey when idle,
/// faded when down), each target's estimate with its 95 % ellipse, team lines from every
/// team member to its target's estimate, and the sensing region of every robot up that has
/// limits (a faint disc, or a wedge for a field of view). With detections the targets are the
/// plan's tracks, coloured by id: a confirmed one solid with its id, a tentative one dashed; a
/// track's markers fade out (lifetime 2 dt) when it is gone.

#include <visualization_msgs/MarkerArray.h>

#include <array>
#include <span>
#include <string>
#include <vector>

#include "online/team_planner.hpp"

namespace mrtt::ros_io {

visualization_msgs::MarkerArray plan_markers(const Scenario& scenario, const online::TeamPlan& plan,
                                             const online::RobotRoster& roster, const std::vector<Estimate>& estimates,
                                             const ros::Time& stamp, const std::string& frame_id);

/// The detections of one step's scans as points (namespace `detections`): range-and-bearing ones
/// where they place the target; a range or a bearing alone places none.
visualization_msgs::Marker scan_marker(const std::vector<Scan>& scans, const ros::Time& stamp, const std::string& frame_id);

/// One robot's own picture (namespace = its name): its arrow coloured by its target (grey when
/// idle), a thin 95 % ellipse of its belief of every target in that target's colour, and a line to
/// the estimate of the target it tracks. Beliefs that diverge show as ellipses drawn apart.
visualization_msgs::MarkerArray robot_markers(const std::string& name, const Pose& pose, int target,
                                              const std::vector<Estimate>& beliefs, const ros::Time& stamp,
                                              const std::string& frame_id);

/// One robot's own picture of its tracks (detections): its arrow and the line to the track it
/// aims at as robot_markers draws them, and each track's 95 % ellipse at `predicted` in its id's
/// colour (namespace `<name>/tracks`, id the track's): tentative ones dashed, confirmed ones with
/// their id (`<name>/track_ids`); a gone track's markers fade out after `lifetime`.
visualization_msgs::MarkerArray robot_track_markers(const std::string& name, const Pose& pose, int target,
                                                    std::span<const Track> tracks, const std::vector<Estimate>& predicted,
                                                    const ros::Time& stamp, const std::string& frame_id,
                                                    const ros::Duration& lifetime);

/// The radio's links of one step between the robots' poses: delivered (faint grey) and mostly lost (red).
visualization_msgs::MarkerArray link_markers(const std::vector<Pose>& poses, const std::vector<std::array<int, 2>>& delivered,
                                             const std::vector<std::array<int, 2>>& lost, const ros::Time& stamp,
                                             const std::string& frame_id);

}  // namespace mrtt::ros_io
