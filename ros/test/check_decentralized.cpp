/// mrtt_ros_check_decentralized: the decentralized integration test's judge. It listens to every
/// robot node (teams, estimates, diagnostics) and to the world for ~duration seconds of simulated
/// time, then checks what the protocol guarantees whatever the scheduling (the rounds are paced
/// by the clock, so what each robot receives in time depends on it):
///  - every step's decisions are teams: team_size distinct robots with the decider among them, so
///    that the assignment assembled from them (the teams all members committed to, the best one
///    per target) is feasible; decisions some member did not share are counted;
///  - the mean tracking error (over steps, robots up and targets) is within ~error_ratio of the
///    library's simulation of the same scenario given the same failures: the kill, and the robot
///    steps undecided at the deadline (the robot diagnostics report them); the killed robot counts
///    until it is killed only: its node restarts from the scenario's priors, while the library's
///    robot keeps its bank through a failure;
///  - ~killed_robot, once silent, is in no neighbour's team within two steps, and is in a team
///    again after it comes back;
///  - the scenario's partition, from the robots' reports: no broadcast crossed the cut while it
///    lasted and none of its measurements was fused across it, both did before and after; and
///    where both groups fused measurements of a target of one stamp, their beliefs of it were far
///    apart during the partition and close before and after (see partition());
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
  std::map<int, mrtt_ros::RobotDiagnostics> diagnostics{};  ///< by robot
  std::vector<Eigen::Vector2d> truth{};
};

class Check {
 public:
  explicit Check(ros::NodeHandle private_nh)
      : scenario_(mrtt::ros_io::load_scenario_parameter(private_nh)),
        names_(mrtt::ros_io::robot_names_parameter(private_nh, scenario_.fleet.robots.size())) {
    private_nh.param("duration", duration_, duration_);
    private_nh.param("error_ratio", error_ratio_, error_ratio_);
    private_nh.param("library_runs", library_runs_, library_runs_);
    if (library_runs_ < 1) throw mrtt::InvalidInput(private_nh.resolveName("library_runs"), "must be ≥ 1, got " + std::to_string(library_runs_));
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
      subscribers_.push_back(nh.subscribe<mrtt_ros::RobotDiagnostics>(names_[i] + "/diagnostics", 20, [this, robot](const mrtt_ros::RobotDiagnostics::ConstPtr& m) {
        if (const auto k = step_of(m->header.stamp)) {
          diagnostics_.push_back(*m);
          steps_[*k].diagnostics[robot] = *m;
        }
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
            static_cast<int>(members.size()) != scenario_.tracker.team_size || team.target >= static_cast<int>(scenario_.world.targets.size())) {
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

  // The partition's group of a robot; -1: in none.
  static int group_of(const mrtt::CommunicationPartition& cut, int robot) {
    for (std::size_t g = 0; g < cut.groups.size(); ++g)
      if (std::ranges::find(cut.groups[g], robot) != cut.groups[g].end()) return static_cast<int>(g);
    return -1;
  }

  // The partition judged by what the radio guarantees, from the robots' own reports (their
  // diagnostics list what was delivered to them and what they fused):
  //  - during it, no broadcast reached a robot from across the cut and no robot fused a
  //    measurement taken across it; before and after it, broadcasts and measurements crossed;
  //  - where a target's measurements of one stamp were fused on both sides, the two groups'
  //    beliefs of it (the mean over the robots that fused them) are far apart during the
  //    partition, when each side fused only its own measurements (the two teams that claim the
  //    target unaware of each other), and close before and after it, when those robots fused
  //    measurements of the same stamp that crossed the cut. The median gap over those (step,
  //    target) pairs during the partition must be over twice the median before it and the
  //    median from 10 steps after it must be below half of it.
  // The largest gap over all targets and robots, which the test judged before, is only printed:
  // a target that no robot measures after the heal is predicted apart by the two groups for as
  // long as nobody measures it, so its gap depends on the teams the run happened to form (the
  // library's own simulation of this scenario, no scheduling involved, fails that criterion on 4
  // of 30 seeds of its noise and radio).
  bool partition(int last) const {
    if (!scenario_.fleet.communication || scenario_.fleet.communication->partitions.empty()) return true;
    const mrtt::CommunicationPartition& cut = scenario_.fleet.communication->partitions[0];
    // Windows of the radio's steps: a step's exchange carries measurements of the radio's step
    // k (the world's step k), its planning messages are for step k + 1.
    const auto window = [&](int radio_step) { return radio_step < cut.from_step ? 0 : radio_step < cut.to_step ? 1 : 2; };
    std::array<int, 3> crossed{0, 0, 0}, fused_across{0, 0, 0};
    std::array<std::vector<double>, 3> gaps{}, largest{};
    const std::size_t targets = scenario_.world.targets.size();
    for (const auto& [k, log] : steps_) {
      if (k < 1 || k > last) continue;
      for (const auto& [robot, d] : log.diagnostics) {
        const int group = group_of(cut, robot);
        for (std::size_t sender = 0; sender < d.heard_exchange.size() && sender < d.heard_planning.size(); ++sender) {
          const int other = group_of(cut, static_cast<int>(sender));
          if (group < 0 || other < 0 || other == group) continue;
          crossed[static_cast<std::size_t>(window(k))] += static_cast<int>(d.heard_exchange[sender]);
          crossed[static_cast<std::size_t>(window(k + 1))] += static_cast<int>(d.heard_planning[sender]);
        }
        for (std::size_t m = 0; m < d.fused_taken_by.size(); ++m) {
          const int other = group_of(cut, static_cast<int>(d.fused_taken_by[m]));
          if (group >= 0 && other >= 0 && other != group) ++fused_across[static_cast<std::size_t>(window(k))];
        }
      }
      if (k < 10 || (k >= cut.to_step && k < cut.to_step + 10)) continue;
      const std::size_t w = static_cast<std::size_t>(window(k));
      double step_largest = -1.0;
      for (std::size_t j = 0; j < targets; ++j) {
        std::array<Eigen::Vector2d, 2> sum{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()}, all = sum;
        std::array<int, 2> informed{0, 0}, members{0, 0};
        for (const auto& [robot, means] : log.means) {
          const int group = group_of(cut, robot);
          if (group < 0 || group > 1 || !counted(robot, k) || means.size() != targets) continue;
          all[static_cast<std::size_t>(group)] += means[j], ++members[static_cast<std::size_t>(group)];
          const auto d = log.diagnostics.find(robot);
          if (d != log.diagnostics.end() && std::ranges::find(d->second.fused_target, static_cast<std::uint32_t>(j)) != d->second.fused_target.end())
            sum[static_cast<std::size_t>(group)] += means[j], ++informed[static_cast<std::size_t>(group)];
        }
        if (informed[0] > 0 && informed[1] > 0) gaps[w].push_back((sum[0] / informed[0] - sum[1] / informed[1]).norm());
        if (members[0] > 0 && members[1] > 0) step_largest = std::max(step_largest, (all[0] / members[0] - all[1] / members[1]).norm());
      }
      if (step_largest >= 0.0) largest[w].push_back(step_largest);
    }
    const double b = median(gaps[0]), d = median(gaps[1]), a = median(gaps[2]);
    const bool radio_ok = crossed[1] == 0 && fused_across[1] == 0 && crossed[0] > 0 && crossed[2] > 0 && fused_across[0] > 0 && fused_across[2] > 0;
    const bool enough = gaps[0].size() >= 10 && gaps[1].size() >= 10 && gaps[2].size() >= 10;
    const bool beliefs_ok = enough && d > 2.0 * b && a < d / 2.0;
    ROS_INFO("partition (steps %d-%d), radio: broadcasts delivered across the cut %d before, %d during, %d after; measurements "
             "fused across it %d, %d, %d: %s", cut.from_step, cut.to_step, crossed[0], crossed[1], crossed[2], fused_across[0],
             fused_across[1], fused_across[2], radio_ok ? "cut while it lasted, crossed before and after" : "NOT as expected");
    ROS_INFO("partition, beliefs: gap between the groups' beliefs of a target where both fused measurements of one stamp, "
             "median %.3f m before (%zu steps x targets), %.3f m during (%zu), %.3f m after (%zu): %s", b, gaps[0].size(), d,
             gaps[1].size(), a, gaps[2].size(), beliefs_ok ? "apart during, together before and after" : "NOT as expected");
    ROS_INFO("partition, for information: largest gap between the groups' mean beliefs over all targets, median %.3f m "
             "before, %.3f m during, %.3f m after", median(largest[0]), median(largest[1]), median(largest[2]));
    return radio_ok && beliefs_ok;
  }

  // The mean tracking error (steps, robots counted, targets) against the library's simulation
  // of the same scenario given the same failures: the kill, and every robot step that ended
  // undecided at the deadline (that robot took the idle policy and measured nothing, as a robot
  // down for that step does in the library). How many robots decide in time depends on the
  // scheduling, so the reference takes what the scheduler gave; the radio's losses the library
  // draws by its seed, so the reference is the mean over ~library_runs radio seeds (the
  // scenario's and the next ones). Robots undecided at the deadline in half the robot steps or
  // more fail the check: then there is no tracking left to compare.
  bool error(int last) const {
    std::vector<double> errors;
    int robot_steps = 0, undecided = 0;
    std::vector<mrtt::RobotFailure> failures;
    if (down_) failures.push_back({killed_, down_->first, down_->second});
    for (const auto& [k, log] : steps_) {
      if (k < 1 || k > last) continue;
      for (const auto& [robot, d] : log.diagnostics) {
        if (!counted(robot, k)) continue;
        ++robot_steps;
        if (d.decided) continue;
        ++undecided;
        if (k + 1 <= last) failures.push_back({robot, k + 1, k + 2});  // its idle step is the world's next
      }
      if (log.truth.empty()) continue;
      for (const auto& [robot, means] : log.means)
        for (std::size_t j = 0; counted(robot, k) && j < means.size() && j < log.truth.size(); ++j)
          errors.push_back((means[j] - log.truth[j]).norm());
    }
    std::vector<double> library;
    for (int run = 0; run < library_runs_; ++run) {
      mrtt::Scenario same = scenario_;
      same.steps = last;
      if (same.fleet.communication) same.fleet.communication->radio.seed += static_cast<std::uint64_t>(run);
      same.world.failures.insert(same.world.failures.end(), failures.begin(), failures.end());
      mrtt::Simulator simulator(same);
      double sum = 0.0;
      int count = 0;
      while (!simulator.done()) {
        const mrtt::StepRecord& record = simulator.step();
        for (std::size_t i = 0; i < record.beliefs.size(); ++i)
          for (std::size_t j = 0; counted(static_cast<int>(i), record.step) && j < record.targets.size(); ++j)
            sum += (record.beliefs[i][j].mean - record.targets[j].truth).norm(), ++count;
      }
      library.push_back(count ? sum / count : NAN);
    }
    double ros_sum = 0.0, library_sum = 0.0;
    for (const double e : errors) ros_sum += e;
    for (const double e : library) library_sum += e;
    const double ros_error = errors.empty() ? INFINITY : ros_sum / static_cast<double>(errors.size());
    const double library_error = library_sum / static_cast<double>(library.size());
    const bool ok = ros_error <= error_ratio_ * library_error && 2 * undecided < robot_steps;
    ROS_INFO("tracking error: mean %.3f m over %zu (step, robot, target) in ROS, %.3f m in the library's simulation given the "
             "kill and the %d of %d robot steps undecided at the deadline (mean of %zu radio seeds, %.3f-%.3f): ratio %.2f "
             "(at most %.2f)", ros_error, errors.size(), library_error, undecided, robot_steps, library.size(),
             *std::ranges::min_element(library), *std::ranges::max_element(library), ros_error / library_error, error_ratio_);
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
  int library_runs_ = 4;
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
