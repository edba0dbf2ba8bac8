#include "quality/joint_action_sweep.hpp"

#include <Eigen/Dense>

#include "mrtt/quality/team_quality.hpp"

namespace mrtt::detail {

SweepInput::SweepInput(const Instance& instance) : instance(instance), poses(instance.robots.size()) {
  std::size_t actions = 0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const std::size_t count = robot_actions(instance, static_cast<int>(i)).size();
    for (std::size_t k = 0; k < count; ++k)
      poses[i].push_back(pose_after_action(instance, static_cast<int>(i), static_cast<int>(k)));
    actions += count;
  }
  for (const Estimate& target : instance.targets) {
    const Eigen::Matrix2d L = target.covariance.inverse();
    priors.push_back({L(0, 0), 0.5 * (L(0, 1) + L(1, 0)), L(1, 1)});
  }
  const std::size_t per_target = std::max<std::size_t>(1, actions * 3 * sizeof(double));
  targets_per_block = static_cast<int>(std::clamp<std::size_t>((std::size_t{4} << 20) / per_target, 1,
                                                                std::max<std::size_t>(priors.size(), 1)));
}

void compute_information_terms(const SweepInput& input, int first_target, int target_count, int threads,
                               InformationTerms& terms) {
  terms.first_target = first_target;
  terms.block_size = target_count;
  terms.first_row.clear();
  terms.action_count.clear();
  std::size_t rows = 0;
  for (const auto& robot_poses : input.poses) {
    terms.first_row.push_back(rows);
    terms.action_count.push_back(static_cast<int>(robot_poses.size()));
    rows += robot_poses.size();
  }
  const std::size_t total = rows * static_cast<std::size_t>(target_count);
  terms.a.resize(total);
  terms.b.resize(total);
  terms.c.resize(total);
  const Instance& instance = input.instance;
  parallel_for(input.poses.size(), threads, 8, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const SensorKind sensor = instance.robots[i].sensor;
      for (std::size_t k = 0; k < input.poses[i].size(); ++k) {
        const std::size_t row = terms.row(static_cast<int>(i), static_cast<int>(k));
        for (int j = 0; j < target_count; ++j) {
          const Eigen::Vector2d& mean = instance.targets[static_cast<std::size_t>(first_target + j)].mean;
          const Eigen::Matrix2d I = measurement_information(sensor, instance.sensor_noise, input.poses[i][k], mean);
          terms.a[row + static_cast<std::size_t>(j)] = I(0, 0);
          terms.b[row + static_cast<std::size_t>(j)] = I(0, 1);
          terms.c[row + static_cast<std::size_t>(j)] = I(1, 1);
        }
      }
    }
  });
}

void decode_joint_action(long long index, std::span<const int> counts, std::span<int> actions) {
  for (std::size_t k = counts.size(); k-- > 0;) {
    actions[k] = static_cast<int>(index % counts[k]);
    index /= counts[k];
  }
}

}  // namespace mrtt::detail
