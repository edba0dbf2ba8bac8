#include "team_claims.hpp"

#include <algorithm>
#include <utility>

#include "mrtt/sim/world.hpp"

namespace mrtt::online {

TeamClaims::TeamClaims(int robots, int targets, double timeout)
    : targets_(targets), timeout_(timeout), claims_(static_cast<std::size_t>(std::max(robots, 0))) {}

void TeamClaims::claim(int robot, int target, std::vector<int> team, bool committed, double now) {
  if (robot < 0 || robot >= static_cast<int>(claims_.size())) return;
  Claim& claim = claims_[static_cast<std::size_t>(robot)];
  claim = {.received = now};
  if (target < 0 || target >= targets_) return;
  claim.target = target;
  claim.team = std::move(team);
  claim.committed = committed;
}

bool TeamClaims::fresh(const Claim& claim, double now) const {
  return claim.target >= 0 && now - claim.received <= timeout_;
}

std::vector<TeamAssignment> TeamClaims::measuring(double now) const {
  std::vector<RobotCommand> commands(claims_.size());
  std::vector<int> formed;
  for (std::size_t i = 0; i < claims_.size(); ++i) {
    const Claim& claim = claims_[i];
    if (!fresh(claim, now)) continue;
    commands[i] = {RobotStatus::assigned, -1, claim.target};
    const bool agreed = claim.committed && !claim.team.empty() && std::ranges::all_of(claim.team, [&](int member) {
      if (member < 0 || member >= static_cast<int>(claims_.size())) return false;
      const Claim& other = claims_[static_cast<std::size_t>(member)];
      return fresh(other, now) && other.committed && other.target == claim.target && other.team == claim.team;
    });
    if (agreed) formed.push_back(claim.target);
  }
  std::ranges::sort(formed);
  formed.erase(std::unique(formed.begin(), formed.end()), formed.end());
  return claiming_teams(commands, formed);
}

}  // namespace mrtt::online
