#include <algorithm>
#include <numeric>

#include "assign/free_robots.hpp"
#include "assign/greedy_order.hpp"
#include "assign/sparse_assignment.hpp"
#include "kept_scratch.hpp"
#include "mrtt/assign/greedy.hpp"

namespace mrtt {

// The dense greedy's rounds on the entries. A target's candidates are its entries by quality,
// each still available while its sensing members are free and enough free robots outside its
// reach remain to fill it; that only ever stops holding, so each target's cursor only moves on.
// One candidate per uncovered target waits, in greedy order, and is checked when it comes out (a
// stale one goes back with the target's next available entry): O(E log E + E + N) for E entries,
// against the dense greedy's O(C(N, n)·M) first pass.
//
// The filled team is the dense path's: of all teams T ∪ X equal to entry T, the lowest in team
// order, X the lowest free robots outside the reach. Ties of bitwise-equal quality go to the
// lexicographically lower sensing members, then the lower target, where the dense greedy
// compares whole teams: the two differ only between distinct candidates of equal quality.
namespace {

/// Candidates carry their quality and target, so that ordering them reads no entry of the table.
struct Candidate {
  double quality;
  int entry, target;
};

/// Greedy's buffers, kept per thread (up to detail::kept_scratch_bytes) so that a repeated call
/// allocates nothing new.
struct GreedyScratch {
  std::vector<int> order, cursor, entry_of_target, chosen;
  detail::FreeRobots free;
  std::vector<Candidate> firsts, heap;
  detail::Fillers fillers;

  void trim() {
    const std::size_t bytes =
        (order.capacity() + cursor.capacity() + entry_of_target.capacity() + chosen.capacity() + fillers.capacity()) * sizeof(int) +
        free.capacity_bytes() + (firsts.capacity() + heap.capacity()) * sizeof(Candidate);
    if (bytes > detail::kept_scratch_bytes) *this = GreedyScratch{};
  }
};

}  // namespace

Assignment greedy(const SparseQualityTable& table) {
  const int n = table.team_size;
  thread_local GreedyScratch scratch;
  const detail::TrimOnExit trim(scratch);
  const auto before = [&](int e, int f) {  // greedy order of two entries, by their sensing members
    return detail::greedy_precedes(table.quality[static_cast<std::size_t>(e)], table.sensing(e),
                                   table.entry_target[static_cast<std::size_t>(e)], table.quality[static_cast<std::size_t>(f)],
                                   table.sensing(f), table.entry_target[static_cast<std::size_t>(f)]);
  };
  std::vector<int>& order = scratch.order;
  order.resize(static_cast<std::size_t>(table.num_entries()));
  std::iota(order.begin(), order.end(), 0);
  for (int j = 0; j < table.num_targets; ++j)
    std::sort(order.begin() + table.entry_begin[static_cast<std::size_t>(j)],
              order.begin() + table.entry_begin[static_cast<std::size_t>(j) + 1], before);
  std::vector<int>& cursor = scratch.cursor;
  cursor.assign(table.entry_begin.begin(), table.entry_begin.end() - 1);

  detail::FreeRobots& free = scratch.free;
  free.reset(table.num_robots);
  const auto available = [&](int e) {
    const auto sensing = table.sensing(e);
    if (!std::all_of(sensing.begin(), sensing.end(), [&](int r) { return free.is_free(r); })) return false;
    if (static_cast<int>(sensing.size()) == n) return true;  // no fillers needed: no reach list read
    const int j = table.entry_target[static_cast<std::size_t>(e)];
    return n - static_cast<int>(sensing.size()) <= free.count() - free.count_free(table.in_reach(j));
  };
  const auto next_candidate = [&](int j) {  // the target's best available entry, -1 when none
    int& at = cursor[static_cast<std::size_t>(j)];
    while (at < table.entry_begin[static_cast<std::size_t>(j) + 1] && !available(order[static_cast<std::size_t>(at)])) ++at;
    return at < table.entry_begin[static_cast<std::size_t>(j) + 1] ? order[static_cast<std::size_t>(at)] : -1;
  };
  // Every target's first candidate is sorted once; only those that replace a stale one go
  // through a heap, and the two are merged: the same sequence as one heap of them all.
  const auto after = [&](const Candidate& e, const Candidate& f) {
    return e.quality != f.quality ? e.quality < f.quality : before(f.entry, e.entry);
  };
  const auto candidate = [&](int j, int e) { return Candidate{table.quality[static_cast<std::size_t>(e)], e, j}; };
  std::vector<Candidate>& firsts = scratch.firsts;
  firsts.clear();
  for (int j = 0; j < table.num_targets; ++j)
    if (const int e = next_candidate(j); e >= 0) firsts.push_back(candidate(j, e));
  std::sort(firsts.begin(), firsts.end(), [&](const Candidate& e, const Candidate& f) { return after(f, e); });
  std::vector<Candidate>& heap = scratch.heap;  // a max-heap by `after`, as std::priority_queue keeps it
  heap.clear();

  std::vector<int>& entry_of_target = scratch.entry_of_target;
  entry_of_target.assign(static_cast<std::size_t>(table.num_targets), -1);
  detail::Fillers& fillers = scratch.fillers;
  fillers.assign(static_cast<std::size_t>(table.num_targets) * static_cast<std::size_t>(n), -1);
  std::vector<int>& chosen = scratch.chosen;
  for (std::size_t next_first = 0; next_first < firsts.size() || !heap.empty();) {
    Candidate best;
    if (heap.empty() || (next_first < firsts.size() && after(heap.front(), firsts[next_first]))) {
      best = firsts[next_first++];
    } else {
      best = heap.front();
      std::pop_heap(heap.begin(), heap.end(), after);
      heap.pop_back();
    }
    const int e = best.entry, j = best.target;
    if (!available(e)) {
      if (const int next = next_candidate(j); next >= 0) {
        heap.push_back(candidate(j, next));
        std::push_heap(heap.begin(), heap.end(), after);
      }
      continue;
    }
    entry_of_target[static_cast<std::size_t>(j)] = e;
    for (const int r : table.sensing(e)) free.take(r);
    chosen.clear();
    free.take_lowest(n - static_cast<int>(table.sensing(e).size()), table.in_reach(j), chosen);
    std::copy(chosen.begin(), chosen.end(), fillers.begin() + static_cast<std::ptrdiff_t>(j) * n);
  }
  Assignment result = detail::assignment_from_entries(table, entry_of_target, fillers);
  result.algorithm = Algorithm::greedy;
  return result;
}

}  // namespace mrtt
