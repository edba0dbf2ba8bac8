# The fields of geometry_msgs/msg/TwistWithCovariance as its rosidl definition (ROS 2 Humble and Jazzy) declares them.
Twist twist
float64[36] covariance
