#include "quality/joint_action_sweep.hpp"

#include <Eigen/Dense>

#include "mrtt/quality/team_quality.hpp"

namespace mrtt::detail {

SweepInput::SweepInput(const Instance& instance)
    : instance(instance), poses(instance.robots.size()),
      full_rank(std::any_of(instance.robots.begin(), instance.robots.end(),
                            [](const RobotSpec& robot) { return robot.sensor == SensorKind::range_bearing; })) {
  std::size_t actions = 0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const std::size_t count = robot_actions(instance, static_cast<int>(i)).size();
    for (std::size_t k = 0; k < count; ++k)
      poses[i].push_back(pose_after_action(instance, static_cast<int>(i), static_cast<int>(k)));
    actions += count;
  }
  for (const Estimate& target : instance.targets) {
    target_x.push_back(target.mean.x());
    target_y.push_back(target.mean.y());
    priors.push_back(prior_information(target));
  }
  target_x.resize(target_x.size() + max_lane_count), target_y.resize(target_y.size() + max_lane_count);
  // Whole groups of targets per block, so that only the last block's rows carry padding; when
  // not even a group of the widest kind fits, whole lane vectors. Staying near the budget matters:
  // a few MiB more per table made glibc return the heap to the system after every table, and
  // fault it back in page by page on the next.
  const std::size_t per_target = std::max<std::size_t>(1, actions * (full_rank ? 4 : 3) * sizeof(double));  // a, b, c (, d)
  const std::size_t fitting = (std::size_t{4} << 20) / per_target;
  const std::size_t whole = fitting >= max_group_size ? max_group_size : max_lane_count;
  targets_per_block = static_cast<int>(std::max<std::size_t>(1, std::min(priors.size(), std::max(fitting / whole, std::size_t{1}) * whole)));
}

Information<> prior_information(const Estimate& target) {
  const Eigen::Matrix2d L = target.covariance.inverse();
  const double b = 0.5 * (L(0, 1) + L(1, 0));
  return {L(0, 0), b, L(1, 1), L(0, 0) * L(1, 1) - b * b};
}

InformationTerms& thread_information_terms() {
  thread_local InformationTerms terms;
  return terms;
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
  terms.stride = padded_to_lanes(static_cast<std::size_t>(target_count));
  const Instance& instance = input.instance;
  terms.full_rank = input.full_rank;
  const std::size_t total = rows * terms.stride;
  terms.a.resize(total);
  terms.b.resize(total);
  terms.c.resize(total);
  terms.d.resize(terms.full_rank ? total : 0);
  const double* x = input.target_x.data() + first_target;
  const double* y = input.target_y.data() + first_target;
  // Starting and joining a thread costs about 60 µs here, the time of some 10⁵ terms: smaller
  // blocks are computed on the calling thread.
  const int workers = total < (std::size_t{1} << 17) ? 1 : threads;
  parallel_for(input.poses.size(), workers, 8, [&](std::size_t begin, std::size_t end) {
    with_vector_lanes([&](auto lanes) {
      using L = Lanes<decltype(lanes)::value>;
      for (std::size_t i = begin; i < end; ++i)
        with_term_form(instance, static_cast<int>(i), [&](auto information, const SensingRegion& region) {
          for (std::size_t k = 0; k < input.poses[i].size(); ++k) {
            const Pose& pose = input.poses[i][k];
            const SensorFrame frame(pose.theta, region);
            const std::size_t row = terms.row(static_cast<int>(i), static_cast<int>(k));
            double *a = terms.a.data() + row, *b = terms.b.data() + row, *c = terms.c.data() + row;
            double* d = terms.full_rank ? terms.d.data() + row : nullptr;
            for (std::size_t j = 0; j < terms.stride; j += lane_count<L>) {
              const Information<L> term = information(frame, load_lanes<L>(x + j) - pose.x, load_lanes<L>(y + j) - pose.y);
              store_lanes(a + j, term.a), store_lanes(b + j, term.b), store_lanes(c + j, term.c);
              if (d) store_lanes(d + j, term.d);
            }
            for (std::size_t j = static_cast<std::size_t>(target_count); j < terms.stride; ++j) {
              a[j] = b[j] = c[j] = 0.0;
              if (d) d[j] = 0.0;
            }
          }
        });
    });
  });
}

}  // namespace mrtt::detail
