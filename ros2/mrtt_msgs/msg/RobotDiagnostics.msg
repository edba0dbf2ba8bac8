# What one robot's step cost on the radio, published at the step deadline.
std_msgs/Header header           # stamp: the step's start
string robot
uint32 exchange_rounds  # measurement exchange rounds
uint32 planning_rounds  # planning rounds until it decided, or until the deadline
bool decided            # false: undecided by the deadline (idle policy)
uint64 bytes_sent       # radio payload bytes this robot sent in the step
uint32 late_messages    # radio messages that arrived after their round (delivered) or their phase (dropped)
float64 latency         # s, from receiving its odometry of the step to publishing its cmd_vel
# What reached this robot and what it fused, for judging the radio from the robots' side
# (per robot, in the scenario's order; broadcasts delivered to the agent this step, late included):
uint32[] heard_exchange # measurement broadcasts from each robot
uint32[] heard_planning # planner messages from each robot
# One entry per measurement fused this step (stamped the step's start):
uint32[] fused_taken_by # the robot that took it
uint32[] fused_target   # its target
