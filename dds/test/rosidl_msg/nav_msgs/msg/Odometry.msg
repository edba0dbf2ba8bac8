# The fields of nav_msgs/msg/Odometry as its rosidl definition (ROS 2 Humble and Jazzy) declares them.
std_msgs/Header header
string child_frame_id
geometry_msgs/PoseWithCovariance pose
geometry_msgs/TwistWithCovariance twist
