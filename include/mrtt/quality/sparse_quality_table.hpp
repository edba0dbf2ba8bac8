#pragma once
/// w(S, j) for sensors with a limited reach, stored only where it can be positive.
///
/// Representation. For each target j, R_j is the set of robots that some action brings within
/// range (and field of view) of j's a priori mean, found with a uniform grid over the targets.
/// A robot outside R_j adds zero information to j with every action, so a team S scores
/// w(S, j) = w(S ∩ R_j, j). The table keeps one *entry* per target and non-empty T ⊆ R_j with
/// |T| ≤ n and w(T, j) > 0: T's robots (the *sensing members*) and their best joint action.
/// An entry with |T| < n stands for every team T ∪ X with X outside R_j; X (the *fillers*) is
/// chosen only when the entry is assigned, and takes action 0.
///
/// Invariant. Each entry's quality and actions are bitwise those of the dense table's cell for
/// any team T ∪ X (X outside R_j): the information sums run in robot order with the same
/// arithmetic, and the added zeros change nothing, so the first best joint action is the same.
/// Entries of a target are contiguous, each T increasing, in order of |T| then lexicographic.
///
/// Complexity. O(N + M) for the grid, O(Σ_j |R_j| · A) information terms and
/// O(Σ_j Σ_{k ≤ n} C(|R_j|, k) · A^k) joint-action evaluations: at a constant density of robots
/// per sensing area, linear in M instead of the dense table's C(N, n) · M cells.

#include <cstddef>
#include <span>
#include <vector>

#include "mrtt/problem/instance.hpp"
#include "mrtt/quality/quality_table.hpp"

namespace mrtt {

struct SparseQualityTable {
  int team_size = 1;
  int num_robots = 0;
  int num_targets = 0;
  std::vector<int> reach_begin;   ///< robots in reach of target j at reach[reach_begin[j], reach_begin[j + 1])
  std::vector<int> reach;         ///< increasing within each target
  std::vector<int> entry_begin;   ///< entries of target j at [entry_begin[j], entry_begin[j + 1])
  std::vector<int> entry_target;  ///< the target of each entry
  std::vector<int> members;       ///< entry e's sensing members at [e·n, e·n + size), then -1 (filler slots)
  std::vector<int> best_actions;  ///< their action indices at the same positions, -1 for filler slots
  std::vector<double> quality;    ///< w(T, j) > 0 of each entry

  int num_entries() const { return static_cast<int>(quality.size()); }
  std::span<const int> in_reach(int j) const {
    return {reach.data() + reach_begin[static_cast<std::size_t>(j)],
            static_cast<std::size_t>(reach_begin[static_cast<std::size_t>(j) + 1] - reach_begin[static_cast<std::size_t>(j)])};
  }
  /// Sensing members of entry e (without the filler slots).
  std::span<const int> sensing(int e) const {
    const int* first = members.data() + static_cast<std::size_t>(e) * static_cast<std::size_t>(team_size);
    std::size_t size = 0;
    while (size < static_cast<std::size_t>(team_size) && first[size] >= 0) ++size;
    return {first, size};
  }
  std::span<const int> actions(int e) const {
    return {best_actions.data() + static_cast<std::size_t>(e) * static_cast<std::size_t>(team_size), sensing(e).size()};
  }
};

/// For each target, the robots that some action brings within its sensing region (increasing),
/// as a target-major list: robots of target j at robots[first[j], first[j + 1]).
struct ReachLists {
  std::vector<int> first;
  std::vector<int> robots;
};

/// Checks caller-given reach lists against `instance`: first.size() == M + 1, first[0] == 0,
/// first non-decreasing up to first.back() == robots.size(), and each target's robots increasing
/// robots of the instance. Throws InvalidInput naming the first bad index and value.
void validate(const ReachLists& reach, const Instance& instance);

/// R_j for every target via a uniform grid over the target means with cells of the largest
/// finite reach (max_range plus the farthest action displacement); robots without a range limit
/// are tested against every target. O(N + M + Σ_j |R_j| · A) for a constant density.
ReachLists reach_lists(const Instance& instance);

/// The same into `reach`, reusing its buffers.
void reach_lists(const Instance& instance, ReachLists& reach);

/// Entries the sparse table would hold before dropping zero qualities: Σ_j Σ_{k ≤ n} C(|R_j|, k).
double sparse_entry_count(const ReachLists& reach, int team_size);

/// Builds the table (see the file comment). Throws InvalidInput for an invalid instance and
/// LimitExceeded (Limit::memory_bytes) when its entries need more than `options.max_bytes`.
/// `options.threads` splits the targets; the table is identical for every count.
SparseQualityTable build_sparse_quality_table(const Instance& instance, const QualityTableOptions& options = {});

/// The same into `table`, reusing its buffers (its reach lists are table.reach_begin and table.reach).
/// InvalidInput and LimitExceeded are thrown before `table` is written: it is then left as it was.
void build_sparse_quality_table(const Instance& instance, SparseQualityTable& table, const QualityTableOptions& options = {});

/// The same from reach lists already computed for `instance` (by reach_lists); the instance is
/// not validated again, the lists are (validate).
SparseQualityTable build_sparse_quality_table(const Instance& instance, const ReachLists& reach,
                                              const QualityTableOptions& options = {});

/// The same into `table`, reusing its buffers, and left as it was on InvalidInput or LimitExceeded.
/// Every build keeps its scratch space per thread (up to 64 MiB, also when it throws), so a build in
/// place whose sizes have been seen allocates nothing new.
void build_sparse_quality_table(const Instance& instance, const ReachLists& reach, SparseQualityTable& table,
                                const QualityTableOptions& options = {});

/// Whether every robot has a finite max_range: only then can the sparse table be smaller.
bool has_finite_reach(const Instance& instance);

}  // namespace mrtt
