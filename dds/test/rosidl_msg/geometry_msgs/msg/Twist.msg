# The fields of geometry_msgs/msg/Twist as its rosidl definition (ROS 2 Humble and Jazzy) declares them.
Vector3  linear
Vector3  angular
