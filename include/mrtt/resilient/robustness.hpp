#pragma once
/// What a plan is worth when up to α of its robots fail (DESIGN.md §8), and the backups that make
/// it hold up: what the resilient layer adds to an assignment (SolveResult).

#include <vector>

namespace mrtt {

/// A robot added to a covered target beyond its primary team of n; the target's quality is that
/// of the union of its surviving members.
struct Backup {
  int target = 0;
  int robot = 0;
  int action = 0;  ///< into the robot's action set
};

/// The plan's worst case under `attacks` robot failures chosen by an adversary who knows it.
struct Robustness {
  int attacks = 0;                ///< α
  double robust_value = 0.0;      ///< min over removal sets A, |A| ≤ α, of Σ_j q(S_j \ A, j)
  std::vector<int> attack{};      ///< the robots removed in the worst case found, increasing
  bool attack_exact = false;      ///< true: every removal set was tried; false: a greedy attack (an upper bound)
  double value_no_failure = 0.0;  ///< Σ_j q(S_j, j), backups included
};

}  // namespace mrtt
