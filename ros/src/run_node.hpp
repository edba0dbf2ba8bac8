#pragma once
/// What both nodes' main() does: build the node and spin, and stop on a library error with a
/// fatal log line and the CLI's exit code for its class (2 bad input, 4 I/O, 1 otherwise).

#include <ros/ros.h>

#include "mrtt/error.hpp"

namespace mrtt::ros_io {

template <class Node>
int run_node(const char* name) {
  try {
    Node node(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
    return 0;
  } catch (const Error& error) {
    ROS_FATAL("%s: %s", name, error.what());
    if (dynamic_cast<const InvalidInput*>(&error)) return 2;
    return dynamic_cast<const IoError*>(&error) ? 4 : 1;
  }
}

}  // namespace mrtt::ros_io
