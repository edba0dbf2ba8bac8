# One track of the planner's tracker (DESIGN.md §9).
uint32 id                                 # never reused within one run
uint8 TENTATIVE=0
uint8 CONFIRMED=1
uint8 status
geometry_msgs/PoseWithCovariance estimate # position in pose.position; 2x2 covariance in the x/y block
time birth                                # the stamp of the step that started it
