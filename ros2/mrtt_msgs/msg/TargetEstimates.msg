# Every target's EKF estimate; targets[j] is target j. Position in pose.position (z = 0,
# identity orientation), its 2x2 covariance in the x/y block of the 6x6 row-major covariance
# (the other entries are zero).
std_msgs/Header header
geometry_msgs/PoseWithCovariance[] targets
