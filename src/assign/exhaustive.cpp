#include "mrtt/assign/exhaustive.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "binomial.hpp"
#include "count_limit.hpp"
#include "stop_request.hpp"
#include "mrtt/error.hpp"

namespace mrtt {

namespace {

/// Depth-first enumeration over targets; a target's team is built member by member from the
/// free robots, and its index found by the lexicographic rank of the combination, so each
/// leaf costs O(n) instead of a scan over all teams.
class Enumerator {
 public:
  Enumerator(const QualityTable& table, std::stop_token stop)
      : table_(table),
        check_stop_(std::move(stop)),
        n_(table.team_size),
        covered_(covered_target_count(table.num_robots, table.num_targets, table.team_size)),
        binomial_(static_cast<std::size_t>(table.num_robots + 1) * static_cast<std::size_t>(n_ + 1), 0),
        used_(static_cast<std::size_t>(table.num_robots), false),
        members_(static_cast<std::size_t>(n_) * static_cast<std::size_t>(table.num_targets)),
        team_of_target_(static_cast<std::size_t>(table.num_targets), -1),
        best_team_of_target_(team_of_target_) {
    for (int m = 0; m <= table.num_robots; ++m)
      for (int k = 0; k <= n_; ++k) binomial_[index(m, k)] = detail::binomial<long long>(m, k);
  }

  std::vector<int> run() {
    visit_target(0, 0, 0.0);
    return best_team_of_target_;
  }

 private:
  std::size_t index(int m, int k) const { return static_cast<std::size_t>(m) * static_cast<std::size_t>(n_ + 1) + static_cast<std::size_t>(k); }

  /// Robots chosen so far for target j (each depth of the recursion has its own).
  int& member(int j, int k) { return members_[static_cast<std::size_t>(j) * static_cast<std::size_t>(n_) + static_cast<std::size_t>(k)]; }

  /// Lexicographic rank of target j's team among the C(N, n) teams: C(N, n) − 1 − Σ_k C(N − 1 − c_k, n − k).
  int team_index(int j) {
    const int N = table_.num_robots;
    long long rank = binomial_[index(N, n_)] - 1;
    for (int k = 0; k < n_; ++k) rank -= binomial_[index(N - 1 - member(j, k), n_ - k)];
    return static_cast<int>(rank);
  }

  void visit_target(int j, int covered, double value) {
    check_stop_();
    if (covered == covered_) {  // the remaining targets stay uncovered
      if (value > best_value_) {
        best_value_ = value;
        best_team_of_target_ = team_of_target_;
      }
      return;
    }
    if (j == table_.num_targets) return;
    choose_member(j, covered, value, 0, 0);
    if (table_.num_targets - j - 1 >= covered_ - covered) visit_target(j + 1, covered, value);  // leave j uncovered
  }

  void choose_member(int j, int covered, double value, int k, int first_robot) {
    if (k == n_) {
      const int t = team_index(j);
      team_of_target_[static_cast<std::size_t>(j)] = t;
      visit_target(j + 1, covered + 1, value + table_.weight(t, j));
      team_of_target_[static_cast<std::size_t>(j)] = -1;
      return;
    }
    for (int r = first_robot; r < table_.num_robots; ++r) {
      if (used_[static_cast<std::size_t>(r)]) continue;
      used_[static_cast<std::size_t>(r)] = true;
      member(j, k) = r;
      choose_member(j, covered, value, k + 1, r + 1);
      used_[static_cast<std::size_t>(r)] = false;
    }
  }

  const QualityTable& table_;
  detail::StopCheck check_stop_;
  const int n_;
  const int covered_;
  std::vector<long long> binomial_;
  std::vector<bool> used_;
  std::vector<int> members_;
  std::vector<int> team_of_target_, best_team_of_target_;
  double best_value_ = -std::numeric_limits<double>::infinity();
};

}  // namespace

double count_assignments(int robots, int targets, int team_size) {
  const int K = covered_target_count(robots, targets, team_size);
  double count = detail::binomial<double>(targets, K);
  for (int k = 0; k < K; ++k) count *= detail::binomial<double>(robots - k * team_size, team_size);
  return count;
}

Assignment exhaustive(const QualityTable& table, double max_combinations, std::stop_token stop) {
  detail::check_count_limit(max_combinations, "max_combinations");
  const double count = count_assignments(table.num_robots, table.num_targets, table.team_size);
  if (count > max_combinations) {
    char message[200];
    std::snprintf(message, sizeof message, "exhaustive: %.3g feasible assignments, above the limit of %.3g", count,
                  max_combinations);
    throw LimitExceeded(Limit::assignments, count, max_combinations, message);
  }
  Assignment result = assignment_from_teams(table, Enumerator(table, std::move(stop)).run());
  result.algorithm = Algorithm::exhaustive;
  result.status = AssignmentStatus::proven_optimal;
  return result;
}

}  // namespace mrtt
