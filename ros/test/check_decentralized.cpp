/// mrtt_ros_check_decentralized: the decentralized integration test's judge. It listens to every
/// robot node (teams, estimates, diagnostics) and to the world for ~duration seconds of simulated
/// time, then checks that
///  - every step's decisions are teams: team_size distinct robots with the decider among them, so
///    that the assignment assembled from them (the teams all members committed to, the best one
///    per target) is feasible; decisions some member did not share are counted;
///  - the mean tracking error (over steps, robots up and targets) is within ~error_ratio of the
///    library's simulation of the same scenario, run here with the observed failure; the killed
///    robot counts until it is killed only: its node restarts from the scenario's priors, while the
///    library's robot keeps its bank through a failure;
///  - ~killed_robot, once silent, is in no neighbour's team within two steps, and is in a team
///    again after it comes back;
///  - the scenario's partition makes the two groups' beliefs drift apart (the gap between their
///    mean beliefs, median over the partition's steps, over twice the median before it), and they
///    come together after it heals (median from 10 steps on below half the partition's);
/// and prints what the radio cost: rounds per step, bytes per robot per second, step latency.

#include <geometry_msgs/PoseArray.h>
#include <mrtt_ros/RobotDiagnostics.h>
#include <mrtt_ros/RobotTeam.h>
#include <mrtt_ros/TargetEstimates.h>
#include <ros/ros.h>
#include <std_msgs/Time.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "mrtt/error.hpp"
#include "mrtt/sim/simulator.hpp"
#include "node_parameters.hpp"

namespace {

double median(std::vector<double> values) {
  if (values.empty()) return NAN;
  std::ranges::sort(values);
  return values[values.size() / 2];
}

struct StepLog {
  std::map<int, mrtt_ros::RobotTeam> teams{};            ///< by robot
  std::map<int, std::vector<Eigen::Vector2d>> means{};   ///< by robot: its fused estimates
  std::vector<Eigen::Vector2d> truth{};
};

class Check {
 public:
  explicit Check(ros::NodeHandle private_nh)
      : scenario_(mrtt::ros_io::load_scenario_parameter(private_nh)),
        names_(mrtt::ros_io::robot_names_parameter(private_nh, scenario_.robots.size())) {
    private_nh.param("duration", duration_, duration_);
    private_nh.param("error_ratio", error_ratio_, error_ratio_);
    private_nh.param<std::string>("killed_robot", killed_name_, killed_name_);
    killed_ = static_cast<int>(std::ranges::find(names_, killed_name_) - names_.begin());
    if (!killed_name_.empty() && killed_ == static_cast<int>(names_.size()))
      throw mrtt::InvalidInput(private_nh.resolveName("killed_robot"), "\"" + killed_name_ + "\" is not one of ~robots");
    ros::NodeHandle nh;
    subscribers_.push_back(nh.subscribe<std_msgs::Time>("mrtt/world_start", 1, [this](const std_msgs::Time::ConstPtr& m) { start_ = m->data; }));
    subscribers_.push_back(nh.subscribe("mrtt/ground_truth", 100, &Check::on_truth, this));
    for (std::size_t i = 0; i < names_.size(); ++i) {
      const int robot = static_cast<int>(i);
      subscribers_.push_back(nh.subscribe<mrtt_ros::RobotTeam>(names_[i] + "/team", 20, [this, robot](const mrtt_ros::RobotTeam::ConstPtr& m) {
        if (const auto k = step_of(m->header.stamp)) steps_[*k].teams[robot] = *m;
      }));
      subscribers_.push_back(nh.subscribe<mrtt_ros::TargetEstimates>(names_[i] + "/estimates", 20, [this, robot](const mrtt_ros::TargetEstimates::ConstPtr& m) {
        if (const auto k = step_of(m->header.stamp)) {
          std::vector<Eigen::Vector2d>& means = steps_[*k].means[robot];
          for (const auto& target : m->targets) means.emplace_back(target.pose.position.x, target.pose.position.y);
        }
      }));
      subscribers_.push_back(nh.subscribe<mrtt_ros::RobotDiagnostics>(names_[i] + "/diagnostics", 20, [this](const mrtt_ros::RobotDiagnostics::ConstPtr& m) {
        if (step_of(m->header.stamp)) diagnostics_.push_back(*m);
      }));
    }
  }

  bool done() const { return last_truth_ >= static_cast<int>(std::lround(duration_ / scenario_.dt)) + 2; }

  int judge() {
    const int last = static_cast<int>(std::lround(duration_ / scenario_.dt));
    bool ok = feasible(last);
    ok = kill_and_rejoin(last) && ok;
    ok = partition(last) && ok;
    ok = error(last) && ok;
    report(last);
    ROS_INFO("mrtt_ros_check_decentralized: %s", ok ? "PASSED" : "FAILED");
    return ok ? 0 : 1;
  }

 private:
  std::optional<int> step_of(const ros::Time& stamp) const {
    if (!start_ || stamp < *start_) return std::nullopt;
    return static_cast<int>(std::lround((stamp - *start_).toSec() / scenario_.dt));
  }

  void on_truth(const geometry_msgs::PoseArray::ConstPtr& message) {
    const std::optional<int> k = step_of(message->header.stamp);
    if (!k) return;
    for (const geometry_msgs::Pose& pose : message->poses) steps_[*k].truth.emplace_back(pose.position.x, pose.position.y);
    last_truth_ = std::max(last_truth_, *k);
  }

  // The robots whose team every member committed to, per step.
  std::vector<std::vector<std::string>> complete_teams(const StepLog& log) const {
    std::set<std::vector<std::string>> teams;
    for (const auto& entry : log.teams) {
      const mrtt_ros::RobotTeam& team = entry.second;  // not a structured binding: a lambda reads it
      if (team.target < 0) continue;
      const bool all = std::ranges::all_of(team.team, [&](const std::string& member) {
        const int m = static_cast<int>(std::ranges::find(names_, member) - names_.begin());
        const auto other = log.teams.find(m);
        return other != log.teams.end() && other->second.team == team.team && other->second.target == team.target;
      });
      if (all) teams.insert(team.team);
    }
    return {teams.begin(), teams.end()};
  }

  // Every decision is a team: team_size distinct robots of the fleet, itself among them, for
  // one of the targets. The step's assignment is then the teams all members committed to, one
  // per target (the best of duplicate claims), as the library assembles it: feasible as built.
  // Decisions some member did not share (that robot acts without its team) are counted.
  bool feasible(int last) const {
    int bad = 0, unshared = 0, duplicates = 0, steps = 0;
    for (const auto& [k, log] : steps_) {
      if (k < 1 || k > last || log.teams.empty()) continue;
      ++steps;
      for (const auto& [robot, team] : log.teams) {
        if (team.target < 0) continue;
        std::set<std::string> members(team.team.begin(), team.team.end());
        const bool known = std::ranges::all_of(members, [&](const std::string& m) { return std::ranges::find(names_, m) != names_.end(); });
        if (!members.contains(names_[static_cast<std::size_t>(robot)]) || !known || members.size() != team.team.size() ||
            static_cast<int>(members.size()) != scenario_.tracker.team_size || team.target >= static_cast<int>(scenario_.targets.size())) {
          ++bad;
          ROS_ERROR("step %d: %s's decision is not a team of %d distinct robots with itself", k, team.robot.c_str(),
                    scenario_.tracker.team_size);
        }
      }
      const std::vector<std::vector<std::string>> teams = complete_teams(log);
      std::map<int, int> per_target;
      std::set<std::string> committed;
      for (const std::vector<std::string>& team : teams) {
        committed.insert(team.begin(), team.end());
        ++per_target[log.teams.at(static_cast<int>(std::ranges::find(names_, team[0]) - names_.begin())).target];
      }
      for (const auto& [target, count] : per_target) duplicates += count - 1;
      for (const auto& [robot, team] : log.teams)
        if (team.target >= 0 && !committed.contains(names_[static_cast<std::size_t>(robot)])) ++unshared;
    }
    ROS_INFO("feasibility: %d steps, %d decisions that are not a team, %d robot steps on a team some member did not "
             "share, %d duplicate claims of a target (resolved by the greedy order)", steps, bad, unshared, duplicates);
    return bad == 0 && steps >= last * 9 / 10;
  }

  bool kill_and_rejoin(int last) {
    if (killed_name_.empty()) return true;
    std::vector<int> present;
    for (const auto& [k, log] : steps_)
      if (k >= 1 && k <= last && log.teams.contains(killed_)) present.push_back(k);
    for (std::size_t p = 1; p < present.size(); ++p)
      if (present[p] - present[p - 1] > 3) down_ = {present[p - 1] + 1, present[p]};
    if (!down_) {
      ROS_ERROR("kill: %s never fell silent and came back", killed_name_.c_str());
      return false;
    }
    const auto [from, back] = *down_;
    bool dropped = true, rejoined = false;
    for (const auto& [k, log] : steps_) {
      const auto teams = complete_teams(log);
      const bool in_team = std::ranges::any_of(teams, [&](const auto& team) { return std::ranges::find(team, killed_name_) != team.end(); });
      const bool claimed = std::ranges::any_of(log.teams, [&](const auto& entry) {
        return std::ranges::find(entry.second.team, killed_name_) != entry.second.team.end();
      });
      if (k >= from + 2 && k < back && claimed) {
        dropped = false;
        ROS_ERROR("step %d: a neighbour still plans with %s", k, killed_name_.c_str());
      }
      if (k >= back && in_team) rejoined = true;
    }
    ROS_INFO("kill: %s silent from step %d to %d; dropped from its neighbours' plans within two steps: %s; rejoined a team: %s",
             killed_name_.c_str(), from, back, dropped ? "yes" : "no", rejoined ? "yes" : "no");
    return dropped && rejoined;
  }

  // Whether robot `robot`'s beliefs at step k enter the error and the spread.
  bool counted(int robot, int k) const { return !(down_ && robot == killed_ && k >= down_->first); }

  // Per step, the largest distance over targets between the mean beliefs of the partition's two
  // groups (the mean over a group's robots averages out what each robot's own losses add).
  std::vector<double> group_gap(int last, const mrtt::CommunicationPartition& cut) const {
    std::vector<double> gap(static_cast<std::size_t>(last + 1), NAN);
    for (const auto& [k, log] : steps_) {
      if (k < 0 || k > last) continue;
      std::vector<std::vector<Eigen::Vector2d>> centre(2, std::vector<Eigen::Vector2d>(scenario_.targets.size(), Eigen::Vector2d::Zero()));
      std::array<int, 2> members{0, 0};
      for (std::size_t g = 0; g < 2 && g < cut.groups.size(); ++g)
        for (const int robot : cut.groups[g]) {
          const auto belief = log.means.find(robot);
          if (belief == log.means.end() || !counted(robot, k) || belief->second.size() != scenario_.targets.size()) continue;
          for (std::size_t j = 0; j < belief->second.size(); ++j) centre[g][j] += belief->second[j];
          ++members[g];
        }
      if (members[0] == 0 || members[1] == 0) continue;
      double largest = 0.0;
      for (std::size_t j = 0; j < scenario_.targets.size(); ++j)
        largest = std::max(largest, (centre[0][j] / members[0] - centre[1][j] / members[1]).norm());
      gap[static_cast<std::size_t>(k)] = largest;
    }
    return gap;
  }

  // The groups' beliefs drift apart while the partition lasts (the gap's median over its steps
  // is over twice its median before) and come together once it heals (median from 10 steps
  // after it below half the partition's).
  bool partition(int last) const {
    if (!scenario_.communication || scenario_.communication->partitions.empty()) return true;
    const mrtt::CommunicationPartition& cut = scenario_.communication->partitions[0];
    const std::vector<double> gap = group_gap(last, cut);
    std::vector<double> before, during, after;
    for (int k = 10; k <= last; ++k) {
      const double g = gap[static_cast<std::size_t>(k)];
      if (std::isnan(g)) continue;
      if (k < cut.from_step) before.push_back(g);
      else if (k < cut.to_step) during.push_back(g);
      else if (k >= cut.to_step + 10) after.push_back(g);
    }
    const double b = median(before), d = median(during), a = median(after);
    const bool ok = d > 2.0 * b && a < d / 2.0;
    ROS_INFO("partition (steps %d-%d): largest gap between the groups' mean beliefs of a target, median %.3f m before, "
             "%.3f m during, %.3f m after: %s", cut.from_step, cut.to_step, b, d, a, ok ? "diverged and re-converged" : "NOT as expected");
    return ok;
  }

  bool error(int last) const {
    double sum = 0.0;
    int count = 0;
    for (const auto& [k, log] : steps_) {
      if (k < 1 || k > last || log.truth.empty()) continue;
      for (const auto& [robot, means] : log.means)
        for (std::size_t j = 0; counted(robot, k) && j < means.size() && j < log.truth.size(); ++j)
          sum += (means[j] - log.truth[j]).norm(), ++count;
    }
    // The library's simulation of the same scenario, with the failure the kill caused.
    mrtt::Scenario same = scenario_;
    same.steps = last;
    if (down_) same.failures.push_back({killed_, down_->first, down_->second});
    mrtt::Simulator simulator(same);
    double library_sum = 0.0;
    int library_count = 0;
    while (!simulator.done()) {
      const mrtt::StepRecord& record = simulator.step();
      for (std::size_t i = 0; i < record.beliefs.size(); ++i) {
        if (record.robots[i].status == mrtt::RobotStatus::failed || !counted(static_cast<int>(i), record.step)) continue;
        for (std::size_t j = 0; j < record.targets.size(); ++j)
          library_sum += (record.beliefs[i][j].mean - record.targets[j].truth).norm(), ++library_count;
      }
    }
    const double ros_error = count ? sum / count : INFINITY, library_error = library_count ? library_sum / library_count : NAN;
    const bool ok = ros_error <= error_ratio_ * library_error;
    ROS_INFO("tracking error: mean %.3f m over %d (step, robot, target) in ROS, %.3f m in the library's simulation: ratio %.2f (at most %.2f)",
             ros_error, count, library_error, ros_error / library_error, error_ratio_);
    return ok;
  }

  void report(int last) const {
    std::vector<double> planning, exchange, latency;
    double bytes = 0.0;
    int undecided = 0, late = 0;
    for (const mrtt_ros::RobotDiagnostics& d : diagnostics_) {
      planning.push_back(d.planning_rounds), exchange.push_back(d.exchange_rounds), latency.push_back(d.latency);
      bytes += static_cast<double>(d.bytes_sent);
      undecided += !d.decided, late += static_cast<int>(d.late_messages);
    }
    const double seconds = last * scenario_.dt;
    ROS_INFO("radio: %zu robot steps; planning rounds per step median %.0f, max %.0f; exchange rounds median %.0f; "
             "%.0f bytes per robot per second; %d undecided at the deadline; %d late messages",
             diagnostics_.size(), median(planning), planning.empty() ? NAN : *std::ranges::max_element(planning), median(exchange),
             bytes / (static_cast<double>(names_.size()) * seconds), undecided, late);
    ROS_INFO("step latency (odometry in -> cmd_vel out): median %.1f ms, max %.1f ms", 1e3 * median(latency),
             latency.empty() ? NAN : 1e3 * *std::ranges::max_element(latency));
  }

  mrtt::Scenario scenario_;
  std::vector<std::string> names_;
  double duration_ = 60.0, error_ratio_ = 1.5;
  std::string killed_name_{};
  int killed_ = -1;
  std::optional<ros::Time> start_{};
  int last_truth_ = -1;
  std::map<int, StepLog> steps_{};
  std::vector<mrtt_ros::RobotDiagnostics> diagnostics_{};
  std::optional<std::pair<int, int>> down_{};
  std::vector<ros::Subscriber> subscribers_{};
};

}  // namespace

int main(int argc, char** argv) try {
  ros::init(argc, argv, "mrtt_ros_check_decentralized");
  Check check{ros::NodeHandle("~")};
  while (ros::ok() && !check.done()) {
    ros::spinOnce();
    ros::Duration(0.01).sleep();
  }
  return ros::ok() ? check.judge() : 1;
} catch (const mrtt::Error& error) {
  ROS_FATAL("mrtt_ros_check_decentralized: %s", error.what());
  return 2;
}
