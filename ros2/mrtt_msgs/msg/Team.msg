# The team assigned to one target, with each member's action.
uint32 target
string[] robots               # robot names, in the order of actions
geometry_msgs/Twist[] actions # each member's command (linear.x = v, angular.z = omega)
float64 quality               # planned reduction of f(P), e.g. of the covariance trace (m^2)
