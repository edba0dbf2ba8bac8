# One planning step's assignment.
std_msgs/Header header
string algorithm
uint32 team_size
float64 value                 # summed planned quality
Team[] teams                  # ordered by target
string[] idle_robots          # up, but in no team (they stop)
string[] failed_robots        # no odometry within the pose timeout (left out of the planning)
uint32[] uncovered_targets    # targets without a team
