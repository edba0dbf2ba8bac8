/// mrtt_ros_check_tracks: the clutter integration test's subscriber. It pairs each step's
/// /mrtt/tracks with the world's truth of the same step (both stamped start + k dt, the step
/// counted from /mrtt/world_start), scores the confirmed tracks by GOSPA (DESIGN.md §9, the
/// scenario's cut-off) over steps 1 .. ~steps, and requires the mean within ~ratio times
/// ~reference_gospa, the library simulation's on the same scenario and seed. It judges the steps
/// by their stamps, not by when their messages came; the latency (truth in, tracks out, as this
/// node receives them) and the planner's counts are printed, not judged. Exits 0 on success.
/// ~tracks names the tracks topic (default mrtt/tracks; a robot node's: /robot0/tracks); with
/// ~teams (robot nodes), it also follows every robot's /<robot>/team and fails when one step's
/// decided teams put a robot in two different teams.

#include <geometry_msgs/PoseArray.h>
#include <mrtt_ros/RobotTeam.h>
#include <mrtt_ros/Tracks.h>
#include <ros/ros.h>
#include <std_msgs/Time.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "mrtt/tracking/gospa.hpp"
#include "node_parameters.hpp"

namespace {

struct Step {
  std::optional<std::vector<Eigen::Vector2d>> truth{}, confirmed{};
  double truth_received = 0.0, tracks_received = 0.0;  // wall clock at this node
};

class Check {
 public:
  explicit Check(ros::NodeHandle private_nh) {
    const mrtt::Scenario scenario = mrtt::ros_io::load_scenario_parameter(private_nh);
    dt_ = scenario.dt;
    cutoff_ = scenario.tracker.gospa_cutoff;
    private_nh.param("steps", steps_, steps_);
    private_nh.param("ratio", ratio_, ratio_);
    if (!private_nh.getParam("reference_gospa", reference_)) {
      ROS_FATAL("mrtt_ros_check_tracks: ~reference_gospa is required (the library simulation's mean GOSPA)");
      result_ = 2;
    }
    ros::NodeHandle nh("mrtt");
    start_sub_ = nh.subscribe<std_msgs::Time>("world_start", 1, [this](const std_msgs::Time::ConstPtr& m) { start_ = m->data; });
    truth_sub_ = nh.subscribe("ground_truth", 100, &Check::on_truth, this);
    tracks_sub_ = ros::NodeHandle().subscribe(private_nh.param<std::string>("tracks", "mrtt/tracks"), 100, &Check::on_tracks, this);
    if (private_nh.param("teams", false))
      for (const std::string& name : mrtt::ros_io::robot_names_parameter(private_nh, scenario.fleet.robots.size()))
        team_subs_.push_back(ros::NodeHandle().subscribe(name + "/team", 100, &Check::on_team, this));
  }

  std::optional<int> result() const { return result_; }

 private:
  // The world's step of a stamp; none before the world started.
  std::optional<int> step_of(const ros::Time& stamp) const {
    if (!start_) return std::nullopt;
    const double k = std::round((stamp - *start_).toSec() / dt_);
    if (k < 1.0) return std::nullopt;
    return static_cast<int>(k);
  }

  void on_truth(const geometry_msgs::PoseArray::ConstPtr& message) {
    const std::optional<int> k = step_of(message->header.stamp);
    if (!k || *k > steps_) return;
    Step& step = steps_seen_[*k];
    step.truth.emplace();
    for (const geometry_msgs::Pose& pose : message->poses) step.truth->emplace_back(pose.position.x, pose.position.y);
    step.truth_received = ros::WallTime::now().toSec();
    judge_when_done();
  }

  void on_tracks(const mrtt_ros::Tracks::ConstPtr& message) {
    last_counts_ = *message;
    const std::optional<int> k = step_of(message->header.stamp);
    if (!k) return;
    newest_tracks_ = std::max(newest_tracks_, *k);
    if (*k <= steps_) {
      Step& step = steps_seen_[*k];
      step.confirmed.emplace();
      for (const mrtt_ros::Track& track : message->tracks)
        if (track.status == mrtt_ros::Track::CONFIRMED)
          step.confirmed->emplace_back(track.estimate.pose.position.x, track.estimate.pose.position.y);
      step.tracks_received = ros::WallTime::now().toSec();
    }
    judge_when_done();
  }

  // A robot's decided team of a step: every member must be in no other team of that step.
  void on_team(const mrtt_ros::RobotTeam::ConstPtr& message) {
    const std::optional<int> k = step_of(message->header.stamp);
    if (!k || *k > steps_ || !message->decided || message->team.empty()) return;
    std::vector<std::string> team = message->team;
    std::ranges::sort(team);
    for (const std::string& member : team) {
      const auto [known, fresh] = teams_of_[*k].try_emplace(member, team);
      if (!fresh && known->second != team) {
        ROS_ERROR("mrtt_ros_check_tracks: step %d: %s is in two teams (%s's says %zu members, another %zu)", *k, member.c_str(),
                  message->robot.c_str(), team.size(), known->second.size());
        ++double_teams_;
      }
    }
    ++teams_heard_;
  }

  // Once the tracks of step ~steps or later came, no earlier step's will (the tracker fuses in
  // order); the world's truth of those steps came before their scans were fused.
  void judge_when_done() {
    if (result_ || newest_tracks_ < steps_) return;
    double sum = 0.0;
    int scored = 0;
    std::vector<double> latencies;
    for (const auto& [k, step] : steps_seen_) {
      if (!step.truth || !step.confirmed) continue;
      sum += mrtt::gospa(*step.truth, *step.confirmed, cutoff_).distance;
      ++scored;
      latencies.push_back(step.tracks_received - step.truth_received);
    }
    std::ranges::sort(latencies);
    const double mean = scored > 0 ? sum / scored : INFINITY;
    ROS_INFO("mrtt_ros_check_tracks: mean GOSPA %.4f m over %d of %d steps; the library's %.4f m: ratio %.3f (at most %.2f)",
             mean, scored, steps_, reference_, mean / reference_, ratio_);
    if (!latencies.empty())
      ROS_INFO("mrtt_ros_check_tracks: step latency, truth in to tracks in: median %.0f ms, max %.0f ms",
               1e3 * latencies[latencies.size() / 2], 1e3 * latencies.back());
    ROS_INFO("mrtt_ros_check_tracks: planner: %u steps and %u scans fused, %u late scans, %u malformed", last_counts_.steps,
             last_counts_.scans, last_counts_.late_scans, last_counts_.malformed_scans);
    if (!team_subs_.empty())
      ROS_INFO("mrtt_ros_check_tracks: %d decided teams heard, %d robots in two teams", teams_heard_, double_teams_);
    // Half the steps without their tracks would mean the scans were mostly late.
    if (2 * scored < steps_ || !(mean <= ratio_ * reference_) || double_teams_ > 0 || (!team_subs_.empty() && teams_heard_ == 0)) {
      ROS_ERROR("mrtt_ros_check_tracks: FAILED");
      result_ = 1;
      return;
    }
    result_ = 0;
  }

  double dt_ = 1.0, cutoff_ = 2.0, ratio_ = 1.5, reference_ = 0.0;
  int steps_ = 30;
  std::optional<ros::Time> start_{};
  std::map<int, Step> steps_seen_{};
  int newest_tracks_ = 0;
  mrtt_ros::Tracks last_counts_{};
  std::optional<int> result_{};
  std::map<int, std::map<std::string, std::vector<std::string>>> teams_of_{};  ///< per step: each member's team
  int teams_heard_ = 0, double_teams_ = 0;
  ros::Subscriber start_sub_{}, truth_sub_{}, tracks_sub_{};
  std::vector<ros::Subscriber> team_subs_{};
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "mrtt_ros_check_tracks");
  try {
    Check check{ros::NodeHandle("~")};
    while (ros::ok() && !check.result()) {
      ros::spinOnce();
      ros::Duration(0.01).sleep();
    }
    return check.result().value_or(1);
  } catch (const mrtt::Error& error) {
    ROS_FATAL("mrtt_ros_check_tracks: %s", error.what());
    return 2;
  }
}
