# The fields of geometry_msgs/msg/Pose as its rosidl definition (ROS 2 Humble and Jazzy) declares them.
Point position
Quaternion orientation
