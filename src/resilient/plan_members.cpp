#include "resilient/plan_members.hpp"

#include <algorithm>
#include <cstdio>
#include <iterator>

#include "count_limit.hpp"
#include "mrtt/error.hpp"
#include "mrtt/quality/team_quality.hpp"

namespace mrtt::detail {

PlanMembers::PlanMembers(const Instance& instance, std::span<const Member> members)
    : instance_(&instance),
      members_(members.begin(), members.end()),
      members_of_target_(instance.targets.size()),
      quality_(instance.targets.size(), 0.0),
      scratch_(members.size(), 0),
      affected_(instance.targets.size(), 0) {
  std::sort(members_.begin(), members_.end(), [](const Member& a, const Member& b) { return a.robot < b.robot; });
  information_.reserve(members_.size());
  for (int m = 0; m < size(); ++m) {
    const Member& member = members_[static_cast<std::size_t>(m)];
    information_.push_back(action_information(instance, member.robot, member.action, member.target));
    members_of_target_[static_cast<std::size_t>(member.target)].push_back(m);
  }
  for (int j = 0; j < static_cast<int>(quality_.size()); ++j) {
    quality_[static_cast<std::size_t>(j)] = target_quality(j);
    value_ += quality_[static_cast<std::size_t>(j)];
  }
}

PlanMembers::PlanMembers(const Instance& instance, const ResilientPlan& plan)
    : PlanMembers(instance, flattened(members_of(instance, plan))) {}

double PlanMembers::target_quality(int target) const {
  const std::vector<int>& own = members_of_target_[static_cast<std::size_t>(target)];
  Eigen::Matrix2d information = Eigen::Matrix2d::Zero();
  for (int m : own)
    if (!scratch_[static_cast<std::size_t>(m)]) information += information_[static_cast<std::size_t>(m)];
  return members_quality(*instance_, target, information);  // nobody left: exactly 0
}

double PlanMembers::value_without(std::span<const int> removed) const {
  for (int m : removed) {
    scratch_[static_cast<std::size_t>(m)] = 1;
    affected_[static_cast<std::size_t>(members_[static_cast<std::size_t>(m)].target)] = 1;
  }
  // Summed in target order, as value(): removing nobody gives value() exactly, everybody 0.
  double value = 0.0;
  for (int j = 0; j < static_cast<int>(quality_.size()); ++j)
    value += affected_[static_cast<std::size_t>(j)] ? target_quality(j) : quality_[static_cast<std::size_t>(j)];
  for (int m : removed) {
    scratch_[static_cast<std::size_t>(m)] = 0;
    affected_[static_cast<std::size_t>(members_[static_cast<std::size_t>(m)].target)] = 0;
  }
  return value;
}

double backup_evaluations(int members, int spares, int covered, int actions, int attacks) {
  double count = 0.0;
  for (int added = 0; added < spares; ++added) {
    const double size = members + added + 1;  // of the plan with the candidate
    count += static_cast<double>(spares - added) * covered * actions * (size + covered + std::min<double>(attacks, size) * size);
  }
  return count;
}

int most_actions(const Instance& instance) {
  std::size_t most = 0;
  for (int r = 0; r < static_cast<int>(instance.robots.size()); ++r) most = std::max(most, robot_actions(instance, r).size());
  return static_cast<int>(most);
}

void check_evaluations(const char* algorithm, double count, const Instance& instance, int attacks, double max_evaluations) {
  check_count_limit(max_evaluations, "max_evaluations");
  if (count <= max_evaluations) return;
  char message[240];
  std::snprintf(message, sizeof message, "%s: about %.3g evaluations for %zu robots, %zu targets and α = %d, above the limit of %.3g",
                algorithm, count, instance.robots.size(), instance.targets.size(), attacks, max_evaluations);
  throw LimitExceeded(Limit::evaluations, count, max_evaluations, message);
}

Members members_of(const Instance& instance, const ResilientPlan& plan) {
  Members members(instance.targets.size());
  for (const TeamAssignment& team : plan.assignment.teams)
    for (std::size_t k = 0; k < team.robots.size(); ++k)
      members[static_cast<std::size_t>(team.target)].push_back({team.target, team.robots[k], team.actions[k]});
  for (const Backup& b : plan.backups) members[static_cast<std::size_t>(b.target)].push_back({b.target, b.robot, b.action});
  return members;
}

std::vector<Member> flattened(const Members& members) {
  std::vector<Member> all;
  for (const std::vector<Member>& own : members) all.insert(all.end(), own.begin(), own.end());
  return all;
}

double members_quality(const Instance& instance, int target, const Eigen::Matrix2d& information) {
  return information.isZero(0.0) ? 0.0 : information_quality(instance, target, information);
}

bool informs(const Instance& instance, const Member& member) {
  return !action_information(instance, member.robot, member.action, member.target).isZero(0.0);
}

ResilientPlan plan_from_members(const Instance& instance, const Members& team_of_target, Algorithm algorithm) {
  ResilientPlan result;
  Assignment& plan = result.assignment;
  plan.algorithm = algorithm;
  plan.team_size = instance.team_size;
  std::vector<bool> busy(instance.robots.size(), false);
  std::vector<Member> all;
  const auto primary_size = static_cast<std::ptrdiff_t>(instance.team_size);
  for (int j = 0; j < static_cast<int>(team_of_target.size()); ++j) {
    const std::vector<Member>& given = team_of_target[static_cast<std::size_t>(j)];
    std::vector<Member> members;
    if (!given.empty()) {
      members.assign(given.begin(), given.begin() + primary_size);
      std::copy_if(given.begin() + primary_size, given.end(), std::back_inserter(members),
                   [&](const Member& m) { return informs(instance, m); });
      if (PlanMembers(instance, members).value() == 0.0) members.clear();
    }
    if (members.empty()) {
      plan.uncovered_targets.push_back(j);
      continue;
    }
    std::vector<Member> primary(members.begin(), members.begin() + primary_size);
    std::sort(primary.begin(), primary.end(), [](const Member& a, const Member& b) { return a.robot < b.robot; });
    TeamAssignment team{.target = j};
    for (const Member& m : primary) {
      team.robots.push_back(m.robot);
      team.actions.push_back(m.action);
    }
    team.quality = team_quality(instance, j, team.robots, team.actions);
    plan.teams.push_back(std::move(team));
    for (std::size_t k = static_cast<std::size_t>(instance.team_size); k < members.size(); ++k)
      result.backups.push_back({j, members[k].robot, members[k].action});
    for (const Member& m : members) {
      busy[static_cast<std::size_t>(m.robot)] = true;
      all.push_back(m);
    }
  }
  std::sort(result.backups.begin(), result.backups.end(),
            [](const Backup& a, const Backup& b) { return a.target != b.target ? a.target < b.target : a.robot < b.robot; });
  for (int i = 0; i < static_cast<int>(busy.size()); ++i)
    if (!busy[static_cast<std::size_t>(i)]) plan.idle_robots.push_back(i);
  plan.value = PlanMembers(instance, all).value();
  return result;
}

}  // namespace mrtt::detail
