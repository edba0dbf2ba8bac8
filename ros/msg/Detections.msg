# One robot's scan: its unlabelled detections of one step (DESIGN.md §9), targets and clutter
# alike, in no particular order. A scan with no detections still says the robot looked.
Header header                      # stamp: when taken; frame_id: frame of sensor_pose
string robot                       # the detecting robot's name
uint32 robot_index                 # its index in the scenario
uint8 RANGE=0
uint8 BEARING=1
uint8 RANGE_BEARING=2
uint8 kind
geometry_msgs/Pose2D sensor_pose   # the robot's pose when it detected
float64 max_range                  # m, its sensing region; inf: no range limit
float64 fov                        # rad, centred on the heading, in (0, 2 pi]; 2 pi: all round
Detection[] detections
