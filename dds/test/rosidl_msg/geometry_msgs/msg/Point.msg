# The fields of geometry_msgs/msg/Point as its rosidl definition (ROS 2 Humble and Jazzy) declares them.
float64 x
float64 y
float64 z
