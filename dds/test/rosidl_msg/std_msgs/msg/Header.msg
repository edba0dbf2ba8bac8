# The fields of std_msgs/msg/Header as its rosidl definition (ROS 2 Humble and Jazzy) declares them.
builtin_interfaces/Time stamp
string frame_id
