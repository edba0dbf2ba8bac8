/// mrtt_ros_check: the integration test's subscriber. After ~track_seconds of tracking it
/// checks that every target's covariance trace is far below its initial value and that the
/// estimates of the last 10 s are close to the ground truth at their stamps (each scored once the
/// world's truth has reached its stamp, whichever process the scheduler ran first); then that
/// ~failed_robot, once its odometry stops, leaves the assignment, and that it rejoins when it
/// publishes again. Exits 0 on success.

#include <geometry_msgs/PoseArray.h>
#include <mrtt_ros/Assignment.h>
#include <mrtt_ros/TargetEstimates.h>
#include <ros/ros.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <deque>
#include <optional>
#include <vector>

namespace {

struct Truth {
  double stamp = 0.0;
  std::vector<Eigen::Vector2d> targets{};
};

struct Estimates {
  double stamp = 0.0;
  std::vector<Eigen::Vector2d> means{};
};

class Check {
 public:
  explicit Check(ros::NodeHandle private_nh) {
    private_nh.param("track_seconds", track_seconds_, track_seconds_);
    private_nh.param("trace_fraction", trace_fraction_, trace_fraction_);
    private_nh.param("max_error", max_error_, max_error_);
    private_nh.param<std::string>("failed_robot", failed_robot_, failed_robot_);
    ros::NodeHandle nh("mrtt");
    truth_sub_ = nh.subscribe("ground_truth", 100, &Check::on_truth, this);
    estimates_sub_ = nh.subscribe("estimates", 100, &Check::on_estimates, this);
    assignment_sub_ = nh.subscribe("assignment", 100, &Check::on_assignment, this);
  }

  std::optional<int> result() const { return result_; }

 private:
  enum class Phase { wait_for_teams, tracking, scoring, wait_for_failure, wait_for_rejoin };

  void finish(int code) {
    if (!result_) result_ = code;
  }

  void on_truth(const geometry_msgs::PoseArray::ConstPtr& message) {
    Truth truth{message->header.stamp.toSec(), {}};
    for (const geometry_msgs::Pose& pose : message->poses) truth.targets.emplace_back(pose.position.x, pose.position.y);
    truths_.push_back(truth);
    while (truths_.size() > 200) truths_.pop_front();
    score();
  }

  // The true position of target j at `stamp`, interpolated between the world's steps.
  std::optional<Eigen::Vector2d> truth_at(std::size_t j, double stamp) const {
    for (std::size_t k = 1; k < truths_.size(); ++k) {
      const Truth &a = truths_[k - 1], &b = truths_[k];
      if (a.stamp <= stamp && stamp <= b.stamp && b.stamp > a.stamp && j < a.targets.size() && j < b.targets.size()) {
        const double s = (stamp - a.stamp) / (b.stamp - a.stamp);
        return (1.0 - s) * a.targets[j] + s * b.targets[j];
      }
    }
    return std::nullopt;
  }

  void on_estimates(const mrtt_ros::TargetEstimates::ConstPtr& message) {
    std::vector<double> traces;
    for (const auto& target : message->targets) traces.push_back(target.covariance[0] + target.covariance[7]);
    if (initial_traces_.empty()) initial_traces_ = traces;
    if (phase_ != Phase::tracking) return;
    const double elapsed = (message->header.stamp - tracking_start_).toSec();
    if (elapsed < track_seconds_ - 10.0) return;

    // The last 10 s, scored against the truth at each estimate's stamp.
    Estimates& estimates = unscored_.emplace_back(Estimates{message->header.stamp.toSec(), {}});
    for (const auto& target : message->targets) estimates.means.emplace_back(target.pose.position.x, target.pose.position.y);
    if (elapsed < track_seconds_) return;
    final_traces_ = traces;
    tracked_seconds_ = elapsed;
    phase_ = Phase::scoring;
    score();
  }

  // Scores the estimates whose stamp the world's truth has reached: the planner stamps its
  // estimates by its own clock and the world its truth by its steps, so the truth after an
  // estimate's stamp may arrive after the estimate (by up to a step, more when the world's
  // process waits for a core). Once all are scored, judges the tracking.
  void score() {
    while (!unscored_.empty() && !truths_.empty() && unscored_.front().stamp <= truths_.back().stamp) {
      const Estimates& estimates = unscored_.front();
      for (std::size_t j = 0; j < estimates.means.size(); ++j)
        if (const std::optional<Eigen::Vector2d> truth = truth_at(j, estimates.stamp)) {
          error_sum_ += (estimates.means[j] - *truth).norm();
          ++error_count_;
        }
      unscored_.pop_front();
    }
    if (phase_ == Phase::scoring && unscored_.empty()) judge_tracking();
  }

  void judge_tracking() {
    bool ok = error_count_ > 0;
    for (std::size_t j = 0; j < final_traces_.size() && j < initial_traces_.size(); ++j) {
      ROS_INFO("mrtt_ros_check: target %zu covariance trace %.4f m^2 (initial %.4f)", j, final_traces_[j], initial_traces_[j]);
      ok = ok && final_traces_[j] < trace_fraction_ * initial_traces_[j];
    }
    const double mean_error = error_count_ > 0 ? error_sum_ / error_count_ : INFINITY;
    ROS_INFO("mrtt_ros_check: mean estimation error over the last 10 s: %.3f m over %d (estimate, target) (at most %.3f)",
             mean_error, error_count_, max_error_);
    if (!ok || mean_error > max_error_) {
      ROS_ERROR("mrtt_ros_check: FAILED: tracking did not converge");
      finish(1);
      return;
    }
    ROS_INFO("mrtt_ros_check: tracking ok after %.1f s", tracked_seconds_);
    if (failed_robot_.empty())
      finish(0);
    else
      phase_ = Phase::wait_for_failure;
  }

  static bool in_team(const mrtt_ros::Assignment& message, const std::string& robot) {
    for (const mrtt_ros::Team& team : message.teams)
      if (std::find(team.robots.begin(), team.robots.end(), robot) != team.robots.end()) return true;
    return false;
  }

  void on_assignment(const mrtt_ros::Assignment::ConstPtr& message) {
    const bool failed = std::find(message->failed_robots.begin(), message->failed_robots.end(), failed_robot_) !=
                        message->failed_robots.end();
    if (phase_ == Phase::wait_for_teams && !message->teams.empty()) {
      tracking_start_ = message->header.stamp;
      phase_ = Phase::tracking;
    } else if (phase_ == Phase::wait_for_failure && failed) {
      if (in_team(*message, failed_robot_)) {
        ROS_ERROR("mrtt_ros_check: FAILED: %s is reported failed but still in a team", failed_robot_.c_str());
        finish(1);
        return;
      }
      ROS_INFO("mrtt_ros_check: %s dropped from the assignment: %zu teams, %zu targets uncovered", failed_robot_.c_str(),
               message->teams.size(), message->uncovered_targets.size());
      phase_ = Phase::wait_for_rejoin;
    } else if (phase_ == Phase::wait_for_rejoin && in_team(*message, failed_robot_)) {
      ROS_INFO("mrtt_ros_check: %s rejoined a team", failed_robot_.c_str());
      finish(0);
    }
  }

  double track_seconds_ = 60.0, trace_fraction_ = 0.25, max_error_ = 0.6;
  std::string failed_robot_{};
  Phase phase_ = Phase::wait_for_teams;
  ros::Time tracking_start_{};
  std::vector<double> initial_traces_{}, final_traces_{};
  double tracked_seconds_ = 0.0;
  std::deque<Estimates> unscored_{};
  std::deque<Truth> truths_{};
  double error_sum_ = 0.0;
  int error_count_ = 0;
  std::optional<int> result_{};
  ros::Subscriber truth_sub_{}, estimates_sub_{}, assignment_sub_{};
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "mrtt_ros_check");
  Check check{ros::NodeHandle("~")};
  while (ros::ok() && !check.result()) {
    ros::spinOnce();
    ros::Duration(0.01).sleep();
  }
  return check.result().value_or(1);
}
