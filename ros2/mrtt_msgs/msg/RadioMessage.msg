# One robot's broadcast on the radio (docs/ros.md): the library's binary encoding (DESIGN.md §6)
# of a planner message or of a measurement broadcast, with who sent it, for which step and round.
std_msgs/Header header           # stamp: the start of the step it belongs to (the robot's odometry stamp)
uint32 sender           # the sender's robot index (scenario order)
int64 step              # the step: round(stamp / dt)
uint32 round            # 1, 2, ... within the step's measurement exchange or its planning

uint8 MEASUREMENTS=0
uint8 PLANNING=1
uint8 traffic

uint8[] data            # encode(MeasurementBroadcast) or encode(Message)
