#include "test_support.hpp"

#include <regex>

namespace mrtt::test {

std::size_t count(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

std::vector<SvgAttributes> svg_tags(const std::string& xml, const std::string& start) {
  static const std::regex attribute(R"(([\w:-]+)="([^"]*)\")");
  std::vector<SvgAttributes> found;
  for (std::size_t i = xml.find(start); i != std::string::npos; i = xml.find(start, i + 1)) {
    const std::string tag = xml.substr(i, xml.find('>', i) - i);
    SvgAttributes attributes;
    for (std::sregex_iterator m(tag.begin(), tag.end(), attribute), end; m != end; ++m)
      attributes[(*m)[1]] = (*m)[2];
    found.push_back(attributes);
  }
  return found;
}

std::vector<std::pair<SvgAttributes, std::string>> svg_texts(const std::string& xml, const std::string& cls) {
  const std::string start = "<text class=\"" + cls + "\"";
  const std::vector<SvgAttributes> attributes = svg_tags(xml, start);
  std::vector<std::pair<SvgAttributes, std::string>> found;
  std::size_t n = 0;
  for (std::size_t i = xml.find(start); i != std::string::npos; i = xml.find(start, i + 1)) {
    const std::size_t open = xml.find('>', i) + 1;
    found.emplace_back(attributes[n++], xml.substr(open, xml.find("</text>", open) - open));
  }
  return found;
}

void add_detection_records(SimulationResult& result, double range) {
  result.scenario.tracker.association = Association::gnn;
  result.scenario.fleet.sensing.max_range = range;
  const std::vector<SensorKind> sensors = {SensorKind::range_bearing, SensorKind::bearing, SensorKind::range};
  for (std::size_t i = 0; i < sensors.size(); ++i) result.scenario.fleet.robots[i].sensor = sensors[i];
  for (StepRecord& step : result.steps) {
    DetectionRecord d;
    const auto seen = [&](int robot, int target) {
      const Pose& pose = step.robots[static_cast<std::size_t>(robot)].pose;
      return measure(sensors[static_cast<std::size_t>(robot)], pose, step.targets[static_cast<std::size_t>(target)].truth);
    };
    d.reported = {{0, seen(0, 0), 0}, {0, Detection(Eigen::Vector2d(1.5, 0.4)), -1}, {1, seen(1, 1), 1}, {2, seen(2, 2), 2}};
    d.detections = 4;
    d.clutter = 1;
    const Pose& pose = step.robots[0].pose;
    const Eigen::Vector2d clutter(pose.x + 1.5 * std::cos(pose.theta + 0.4), pose.y + 1.5 * std::sin(pose.theta + 0.4));
    const Estimate near_clutter{clutter, 0.05 * Eigen::Matrix2d::Identity()};
    const Estimate beside_1{step.targets[1].truth + Eigen::Vector2d(2.0, 0.0), 0.02 * Eigen::Matrix2d::Identity()};
    d.tracks = {{{.id = 0, .status = TrackStatus::confirmed, .estimate = step.targets[0].estimate}, 0},
                {{.id = 3, .status = TrackStatus::confirmed, .estimate = beside_1}, -1},
                {{.id = 5, .status = TrackStatus::tentative, .estimate = near_clutter}, -1},
                {{.id = 6, .status = TrackStatus::deleted, .estimate = near_clutter}, -1}};
    d.confirmed = 2;
    d.tentative = 1;
    d.gospa_localisation = 0.01 * step.step;
    d.gospa_missed = 2.0 * (step.step % 3);
    d.gospa_false = 2.0;
    d.gospa = std::sqrt(d.gospa_localisation + d.gospa_missed + d.gospa_false);
    step.detection = d;
    step.robots[0].track = 0;
    step.robots[1].track = 3;
    for (TargetRecord& target : step.targets) target.estimated = &target == &step.targets[0];
    step.targets[0].track = 0;
  }
}

std::string slurp(const std::filesystem::path& path) {
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

double uniform(std::mt19937_64& rng, double low, double high) {
  return std::uniform_real_distribution<double>(low, high)(rng);
}

std::vector<ScanStep> random_recorded_scans(std::mt19937_64& rng, int steps, int robots, int targets,
                                               double dt) {
  const SensorKind kinds[] = {SensorKind::range_bearing, SensorKind::bearing, SensorKind::range};
  std::vector<Eigen::Vector2d> positions, velocities;
  for (int j = 0; j < targets; ++j) {
    positions.emplace_back(uniform(rng, 0, 20), uniform(rng, 0, 20));
    velocities.emplace_back(uniform(rng, -1, 1), uniform(rng, -1, 1));
  }
  std::vector<Scan> robot_scans;
  for (int i = 0; i < robots; ++i) {
    Scan scan;
    scan.robot = i;
    scan.pose = {uniform(rng, 0, 20), uniform(rng, 0, 20), uniform(rng, -std::numbers::pi, std::numbers::pi)};
    scan.sensor = kinds[i % 3];
    if (i % 2) scan.region = {uniform(rng, 10, 30), uniform(rng, 2, 2 * std::numbers::pi)};
    robot_scans.push_back(scan);
  }
  std::normal_distribution<double> noise(0.0, 0.05);
  std::vector<ScanStep> recorded;
  for (int k = 0; k < steps; ++k) {
    ScanStep step{k * dt, {}};
    for (Scan scan : robot_scans) {
      for (int j = 0; j < targets; ++j) {
        if (!scan.region.contains(scan.pose, positions[static_cast<std::size_t>(j)]) || uniform(rng, 0, 1) > 0.9) continue;
        Measurement z = measure(scan.sensor, scan.pose, positions[static_cast<std::size_t>(j)]);
        for (int d = 0; d < z.size(); ++d) z[d] += noise(rng);
        scan.detections.push_back(z);
      }
      for (int c = std::uniform_int_distribution<int>(0, 2)(rng); c > 0; --c) {
        Measurement z = measure(scan.sensor, scan.pose, {uniform(rng, 0, 20), uniform(rng, 0, 20)});
        scan.detections.push_back(z);
      }
      std::shuffle(scan.detections.begin(), scan.detections.end(), rng);
      step.scans.push_back(scan);
    }
    recorded.push_back(step);
    for (int j = 0; j < targets; ++j) positions[static_cast<std::size_t>(j)] += dt * velocities[static_cast<std::size_t>(j)];
  }
  return recorded;
}

Instance random_test_instance(std::mt19937_64& rng, int robots, int targets, int team_size,
                              Metric metric) {
  Instance instance;
  instance.team_size = team_size;
  instance.dt = uniform(rng, 0.2, 1.0);
  instance.metric = metric;
  instance.actions = action_grid(std::vector{0.0, 1.5}, std::vector{0.0, 0.7, -0.7});
  instance.sensor_noise = {{uniform(rng, 1e-4, 1e-2), uniform(rng, 0.01, 0.2)},
                           {uniform(rng, 1e-4, 1e-2), uniform(rng, 0.01, 0.2)}};
  const SensorKind kinds[] = {SensorKind::range, SensorKind::bearing, SensorKind::range_bearing};
  for (int i = 0; i < robots; ++i) {
    RobotSpec robot;
    robot.pose = {uniform(rng, 0, 10), uniform(rng, 0, 10), uniform(rng, -std::numbers::pi, std::numbers::pi)};
    robot.sensor = kinds[std::uniform_int_distribution<int>(0, 2)(rng)];
    if (std::uniform_int_distribution<int>(0, 3)(rng) == 0) {
      const int count = std::uniform_int_distribution<int>(1, 4)(rng);
      for (int k = 0; k < count; ++k) robot.actions.push_back({uniform(rng, -1.5, 1.5), uniform(rng, -1, 1)});
    }
    instance.robots.push_back(robot);
  }
  for (int j = 0; j < targets; ++j) {
    Eigen::Matrix2d A;
    A << uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1);
    instance.targets.push_back(
        {{uniform(rng, 0, 10), uniform(rng, 0, 10)}, A * A.transpose() + uniform(rng, 0.2, 2.0) * Eigen::Matrix2d::Identity()});
  }
  return instance;
}

void add_random_sensing_limits(std::mt19937_64& rng, Instance& instance) {
  constexpr double pi = std::numbers::pi;
  instance.sensing = {uniform(rng, 1.5, 4.0), uniform(rng, 0.5, 2 * pi)};
  for (RobotSpec& robot : instance.robots) {
    const int kind = std::uniform_int_distribution<int>(0, 4)(rng);
    if (kind == 1 || kind == 3) robot.max_range = uniform(rng, 0.5, 4.0);
    if (kind == 2 || kind == 3) robot.fov = uniform(rng, 0.2, 2.5);
    if (kind == 4) robot.max_range = std::numeric_limits<double>::infinity(), robot.fov = uniform(rng, 0.2, 1.0);
  }
  if (rng() % 3 == 0) instance.sensor_noise.bearing.per_radian = uniform(rng, 0.0, 0.05);
  if (rng() % 3 == 0) instance.unicycle = UnicycleOrder::turn_then_move;
}

void add_random_detection(std::mt19937_64& rng, Instance& instance) {
  instance.sensing.detection.probability = uniform(rng, 0.3, 1.0);
  if (std::isfinite(instance.sensing.max_range)) instance.sensing.detection.edge_probability = uniform(rng, 0.05, 1.0);
  for (RobotSpec& robot : instance.robots) {
    const int kind = std::uniform_int_distribution<int>(0, 3)(rng);
    if (kind == 1 || kind == 3) robot.detection_probability = uniform(rng, 0.05, 1.0);
    if (kind >= 2 && std::isfinite(robot.max_range.value_or(instance.sensing.max_range)))
      robot.edge_probability = uniform(rng, 0.05, 1.0);
  }
}

Eigen::Matrix2d direct_expected_information(const Instance& instance, int robot, int action, int target) {
  const RobotSpec& spec = instance.robots[static_cast<std::size_t>(robot)];
  const Pose pose = pose_after_action(instance, robot, action);
  const Eigen::Vector2d d = instance.targets[static_cast<std::size_t>(target)].mean - Eigen::Vector2d(pose.x, pose.y);
  const double r = d.norm();
  const double max_range = spec.max_range.value_or(instance.sensing.max_range), fov = spec.fov.value_or(instance.sensing.fov);
  const double bearing = std::abs(std::remainder(std::atan2(d.y(), d.x()) - pose.theta, 2 * std::numbers::pi));
  if (r == 0.0 || r > max_range || bearing > 0.5 * fov) return Eigen::Matrix2d::Zero();
  const double p0 = spec.detection_probability.value_or(instance.sensing.detection.probability);
  const double edge = spec.edge_probability.value_or(instance.sensing.detection.edge_probability);
  const double p_D = std::isfinite(max_range) && !std::isnan(edge) ? p0 + (edge - p0) * r / max_range : p0;
  const auto variance = [&](const DistanceNoise& noise) { return noise.base + noise.per_meter * r + noise.per_radian * bearing; };
  Eigen::Matrix2d information = Eigen::Matrix2d::Zero();
  if (spec.sensor != SensorKind::bearing) {
    const Eigen::RowVector2d H = d.transpose() / r;
    information += H.transpose() * H / variance(instance.sensor_noise.range);
  }
  if (spec.sensor != SensorKind::range) {
    const Eigen::RowVector2d H(-d.y() / (r * r), d.x() / (r * r));
    information += H.transpose() * H / variance(instance.sensor_noise.bearing);
  }
  return p_D * information;
}

double direct_metric(Metric metric, const Eigen::Matrix2d& P) {
  switch (metric) {
    case Metric::trace: return P.trace();
    case Metric::logdet: return std::log(P.determinant());
    case Metric::max_eigenvalue: return Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(P).eigenvalues().maxCoeff();
  }
  return std::numeric_limits<double>::quiet_NaN();
}

double direct_expected_quality(const Instance& instance, int target, std::span<const int> robots,
                               std::span<const int> actions) {
  const Eigen::Matrix2d& prior = instance.targets[static_cast<std::size_t>(target)].covariance;
  Eigen::Matrix2d information = prior.inverse();
  for (std::size_t k = 0; k < robots.size(); ++k)
    information += direct_expected_information(instance, robots[k], actions[k], target);
  return direct_metric(instance.metric, prior) - direct_metric(instance.metric, information.inverse());
}

void for_each_joint_action(const Instance& instance, std::span<const int> team,
                           const std::function<void(const std::vector<int>&)>& visit) {
  std::vector<int> actions(team.size(), 0);
  while (true) {
    visit(actions);
    std::size_t k = team.size();
    while (k > 0 && ++actions[k - 1] == static_cast<int>(robot_actions(instance, team[k - 1]).size())) actions[--k] = 0;
    if (k == 0) return;
  }
}

double direct_best_quality(const Instance& instance, int target, std::span<const int> team) {
  double best = -std::numeric_limits<double>::infinity();
  for_each_joint_action(instance, team, [&](const std::vector<int>& actions) {
    best = std::max(best, direct_expected_quality(instance, target, team, actions));
  });
  return best;
}

void for_each_feasible_assignment(const QualityTable& table, const std::function<void(const std::vector<int>&)>& visit) {
  const int M = table.num_targets;
  const int K = std::min(M, table.num_robots / table.team_size);
  std::vector<int> team_of_target(static_cast<std::size_t>(M), -1);
  std::vector<bool> used(static_cast<std::size_t>(table.num_robots), false);
  std::function<void(int, int)> recurse = [&](int j, int covered) {
    if (j == M) {
      if (covered == K) visit(team_of_target);
      return;
    }
    if (M - j > K - covered) recurse(j + 1, covered);  // leave target j uncovered
    if (covered == K) return;
    for (int t = 0; t < table.num_teams(); ++t) {
      const auto team = table.team(t);
      if (std::any_of(team.begin(), team.end(), [&](int r) { return used[static_cast<std::size_t>(r)]; })) continue;
      for (int r : team) used[static_cast<std::size_t>(r)] = true;
      team_of_target[static_cast<std::size_t>(j)] = t;
      recurse(j + 1, covered + 1);
      team_of_target[static_cast<std::size_t>(j)] = -1;
      for (int r : team) used[static_cast<std::size_t>(r)] = false;
    }
  };
  recurse(0, 0);
}

double brute_force_optimum(const QualityTable& table) {
  double best = -std::numeric_limits<double>::infinity();
  for_each_feasible_assignment(table, [&](const std::vector<int>& team_of_target) {
    double value = 0.0;
    for (int j = 0; j < table.num_targets; ++j)
      if (team_of_target[static_cast<std::size_t>(j)] >= 0) value += table.weight(team_of_target[static_cast<std::size_t>(j)], j);
    best = std::max(best, value);
  });
  return best;
}

Eigen::Matrix2d planned_posterior(const Instance& instance, int target, std::span<const int> robots,
                                  std::span<const int> actions) {
  Eigen::Matrix2d information = Eigen::Matrix2d::Zero();
  for (std::size_t k = 0; k < robots.size(); ++k) information += action_information(instance, robots[k], actions[k], target);
  return planning_update(instance.targets[static_cast<std::size_t>(target)].covariance, information);
}

Instance limited_instance(std::mt19937_64& rng, int robots, int targets, int team_size, double range) {
  const Metric metrics[] = {Metric::trace, Metric::logdet, Metric::max_eigenvalue};
  Instance instance = random_test_instance(rng, robots, targets, team_size, metrics[rng() % 3]);
  if (std::isfinite(range)) {
    add_random_sensing_limits(rng, instance);
    instance.sensing.max_range = range;
    for (RobotSpec& robot : instance.robots)
      if (robot.max_range) robot.max_range = std::min(*robot.max_range, range);
  }
  return instance;
}

std::vector<std::tuple<int, std::vector<int>, std::vector<int>, double>> teams_of(const Assignment& a) {
  std::vector<std::tuple<int, std::vector<int>, std::vector<int>, double>> teams;
  for (const TeamAssignment& t : a.teams) teams.emplace_back(t.target, t.robots, t.actions, t.quality);
  return teams;
}

void expect_feasible_on_dense(const Assignment& a, const Instance& instance, const QualityTable& dense) {
  std::vector<int> uses(instance.robots.size(), 0);
  double value = 0.0;
  for (const TeamAssignment& t : a.teams) {
    ASSERT_EQ(static_cast<int>(t.robots.size()), instance.team_size);
    EXPECT_TRUE(std::ranges::is_sorted(t.robots) && std::ranges::adjacent_find(t.robots) == t.robots.end());
    for (int r : t.robots) ++uses[static_cast<std::size_t>(r)];
    const std::vector<int> all = enumerate_teams(dense.num_robots, dense.team_size);
    int index = 0;
    while (!std::equal(t.robots.begin(), t.robots.end(), all.begin() + index * instance.team_size)) ++index;
    EXPECT_EQ(t.quality, dense.weight(index, t.target));
    EXPECT_NEAR(team_quality(instance, t.target, t.robots, t.actions), t.quality, 1e-9 * (1 + t.quality));
    value += t.quality;
  }
  for (int r : a.idle_robots) ++uses[static_cast<std::size_t>(r)];
  EXPECT_TRUE(std::ranges::all_of(uses, [](int u) { return u == 1; }));
  EXPECT_DOUBLE_EQ(a.value, value);
}

void for_each_partial_matching(int detections, int tracks, const std::function<bool(int, int)>& allowed,
                               const std::function<void(const std::vector<int>&)>& visit) {
  std::vector<int> track_of(static_cast<std::size_t>(detections), -1);
  std::vector<bool> used(static_cast<std::size_t>(tracks), false);
  std::function<void(int)> walk = [&](int k) {
    if (k == detections) return visit(track_of);
    walk(k + 1);
    for (int j = 0; j < tracks; ++j) {
      if (used[static_cast<std::size_t>(j)] || !allowed(j, k)) continue;
      used[static_cast<std::size_t>(j)] = true;
      track_of[static_cast<std::size_t>(k)] = j;
      walk(k + 1);
      track_of[static_cast<std::size_t>(k)] = -1;
      used[static_cast<std::size_t>(j)] = false;
    }
  };
  walk(0);
}

std::vector<GatedPair> random_gated_pairs(std::mt19937_64& rng, int tracks, int detections, double density,
                                          double low, double high) {
  std::vector<GatedPair> pairs;
  std::uniform_real_distribution<double> unit(0.0, 1.0), ratio(low, high);
  for (int j = 0; j < tracks; ++j)
    for (int k = 0; k < detections; ++k)
      if (unit(rng) < density) pairs.push_back({j, k, ratio(rng)});
  return pairs;
}

}  // namespace mrtt::test
