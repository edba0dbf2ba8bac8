#pragma once
/// Decentralized: the teams the robots' own decisions claim, as the world hears them (each
/// robot's last RobotTeam message), and who measures what from them, as in the simulator.

#include <vector>

#include "mrtt/assign/assignment.hpp"

namespace mrtt::online {

class TeamClaims {
 public:
  /// A claim older than `timeout` seconds (its robot's node stopped) no longer counts.
  TeamClaims(int robots, int targets, double timeout);

  /// Robot `robot`'s decision, received at `now`: its target (none when outside [0, targets)),
  /// its team's members and whether it committed (decided, on a team of positive quality).
  /// An unknown robot is ignored.
  void claim(int robot, int target, std::vector<int> team, bool committed, double now);

  /// mrtt::claiming_teams over the claims fresh at `now`: the targets of the teams that formed
  /// (every member committed to the same team and target) first.
  std::vector<TeamAssignment> measuring(double now) const;

 private:
  struct Claim {
    int target = -1;  ///< -1: none
    std::vector<int> team{};
    bool committed = false;
    double received = 0.0;
  };
  bool fresh(const Claim& claim, double now) const;

  int targets_;
  double timeout_;
  std::vector<Claim> claims_;
};

}  // namespace mrtt::online
