# What one robot's step cost on the radio, published at the step deadline.
Header header           # stamp: the step's start
string robot
uint32 exchange_rounds  # measurement exchange rounds
uint32 planning_rounds  # planning rounds until it decided, or until the deadline
bool decided            # false: undecided by the deadline (idle policy)
uint64 bytes_sent       # radio payload bytes this robot sent in the step
uint32 late_messages    # radio messages that arrived after their round (delivered) or their phase (dropped)
float64 latency         # s, from receiving its odometry of the step to publishing its cmd_vel
