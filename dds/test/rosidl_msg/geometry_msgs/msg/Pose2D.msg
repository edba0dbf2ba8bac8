# The fields of geometry_msgs/msg/Pose2D as its rosidl definition (ROS 2 Humble and Jazzy) declares them.
float64 x
float64 y
float64 theta
