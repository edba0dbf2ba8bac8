# The fields of geometry_msgs/msg/Quaternion as its rosidl definition (ROS 2 Humble and Jazzy) declares them.
float64 x 0
float64 y 0
float64 z 0
float64 w 1
