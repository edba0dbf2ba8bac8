# The fields of geometry_msgs/msg/PoseWithCovariance as its rosidl definition (ROS 2 Humble and Jazzy) declares them.
Pose pose
float64[36] covariance
