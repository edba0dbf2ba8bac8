#pragma once
/// The robots not yet in a team, with the lowest free one at or above any index in near-constant
/// time: what completes a sparse entry to a team the way the dense path's team order would.

#include <algorithm>
#include <numeric>
#include <span>
#include <vector>

namespace mrtt::detail {

class FreeRobots {
 public:
  FreeRobots() = default;
  explicit FreeRobots(int robots) { reset(robots); }
  /// All of `robots` free again, in the buffer of the previous robots.
  void reset(int robots) {
    next_.resize(static_cast<std::size_t>(robots) + 1);
    std::iota(next_.begin(), next_.end(), 0);
    free_ = robots;
  }
  std::size_t capacity_bytes() const { return next_.capacity() * sizeof(int); }
  bool is_free(int robot) const { return next_[static_cast<std::size_t>(robot)] == robot; }
  int count() const { return free_; }
  void take(int robot) {
    next_[static_cast<std::size_t>(robot)] = robot + 1;
    --free_;
  }
  /// The lowest free robot ≥ `from`, or the robot count when none (union-find with path halving).
  int lowest_from(int from) {
    int r = from;
    while (next_[static_cast<std::size_t>(r)] != r) {
      next_[static_cast<std::size_t>(r)] = next_[static_cast<std::size_t>(next_[static_cast<std::size_t>(r)])];
      r = next_[static_cast<std::size_t>(r)];
    }
    return r;
  }
  /// Free robots among the increasing list `robots`.
  int count_free(std::span<const int> robots) const {
    return static_cast<int>(std::count_if(robots.begin(), robots.end(), [&](int r) { return is_free(r); }));
  }
  /// Takes the `count` lowest free robots outside the increasing list `excluded` (then, if too
  /// few are outside it, the lowest free ones inside) and appends them to `out`.
  void take_lowest(int count, std::span<const int> excluded, std::vector<int>& out) {
    for (int pass = 0; pass < 2 && count > 0; ++pass)
      for (int r = lowest_from(0); count > 0 && r < static_cast<int>(next_.size()) - 1; r = lowest_from(r + 1))
        if (pass == 1 || !std::binary_search(excluded.begin(), excluded.end(), r)) {
          take(r);
          out.push_back(r);
          --count;
        }
  }

 private:
  std::vector<int> next_;  ///< next_[r] == r: r is free; else a lower bound on the next free robot above r
  int free_ = 0;
};

}  // namespace mrtt::detail
