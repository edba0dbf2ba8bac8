# The fields of builtin_interfaces/msg/Time as its rosidl definition (ROS 2 Humble and Jazzy) declares them.
int32 sec
uint32 nanosec
