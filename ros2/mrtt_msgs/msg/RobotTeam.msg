# A robot's own decision for one step, published when it acts.
std_msgs/Header header           # stamp: the step's start
string robot
bool decided            # false: undecided by the step deadline, so on the idle policy
int32 target            # the target its team tracks; -1: idle
string[] team           # its team's robot names, itself among them (empty when idle)
geometry_msgs/Twist action   # its own command (linear.x = v, angular.z = omega)
float64 quality         # the team's planned quality (0 when idle)
