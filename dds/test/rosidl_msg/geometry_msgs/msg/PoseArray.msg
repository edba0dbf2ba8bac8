# The fields of geometry_msgs/msg/PoseArray as its rosidl definition (ROS 2 Humble and Jazzy) declares them.
std_msgs/Header header
Pose[] poses
