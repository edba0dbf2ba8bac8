#pragma once
/// The planner's picture for RViz: robots (coloured by the target they track, grey when idle,
/// faded when down), each target's estimate with its 95 % ellipse, team lines from every
/// team member to its target's estimate, and the sensing region of every robot up that has
/// limits (a faint disc, or a wedge for a field of view).

#include <visualization_msgs/MarkerArray.h>

#include <string>
#include <vector>

#include "online/planner.hpp"

namespace mrtt::ros_io {

visualization_msgs::MarkerArray plan_markers(const Scenario& scenario, const online::Plan& plan,
                                             const online::RobotRoster& roster, const std::vector<Estimate>& estimates,
                                             const ros::Time& stamp, const std::string& frame_id);

}  // namespace mrtt::ros_io
