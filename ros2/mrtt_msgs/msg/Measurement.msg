# One robot's measurement of one target, on <robot>/detections (labelled: association known).
# header.stamp: when it was taken; header.frame_id: the frame of sensor_pose (the world frame).
std_msgs/Header header
string robot                  # the measuring robot's name (one of the nodes' --robots; empty: the topic's robot)
uint32 target                 # target index, 0-based, as in the scenario file

uint8 RANGE=0
uint8 BEARING=1
uint8 RANGE_BEARING=2
uint8 kind                    # which of range / bearing are set

# The planner weighs a measurement by the scenario's noise model at its estimate of the target,
# the model it plans with, so the message carries no variance.
float64 range                 # m (RANGE, RANGE_BEARING)
float64 bearing               # rad, relative to the robot's heading, in (-pi, pi] (BEARING, RANGE_BEARING)

geometry_msgs/Pose2D sensor_pose   # the robot's pose when it measured
