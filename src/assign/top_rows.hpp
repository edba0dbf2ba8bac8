#pragma once
/// A target's best rows for the relaxed-Hungarian bound, kept in a bounded heap while the rows
/// stream past.

#include <algorithm>
#include <cstddef>
#include <vector>

namespace mrtt::detail {

template <class Row>
struct ScoredRow {
  double score;  ///< the kernel's numerator / denominator: smaller is better
  Row row;
};

/// The `capacity` (≥ 1) best rows of one target in the order (score, row): a strict total order
/// when rows are distinct, so the kept set does not depend on the order rows are offered in. A
/// heap whose front is the worst kept row.
template <class Row>
class TopRows {
 public:
  explicit TopRows(std::size_t capacity) : capacity_(capacity) {}
  /// Whether a row of this score could be kept (cross-multiplied: no division for most rows).
  bool would_keep(double numerator, double denominator) const {
    return rows_.size() < capacity_ || numerator <= rows_.front().score * denominator;
  }
  /// Keeps `row` if it is among the best; returns whether it was.
  bool offer(const ScoredRow<Row>& row) {
    if (rows_.size() < capacity_) {
      rows_.push_back(row);
      std::push_heap(rows_.begin(), rows_.end(), better);
      return true;
    }
    if (!better(row, rows_.front())) return false;
    std::pop_heap(rows_.begin(), rows_.end(), better);
    rows_.back() = row;
    std::push_heap(rows_.begin(), rows_.end(), better);
    return true;
  }
  const std::vector<ScoredRow<Row>>& rows() const { return rows_; }
  void clear(std::size_t capacity) { rows_.clear(), capacity_ = capacity; }

 private:
  static bool better(const ScoredRow<Row>& a, const ScoredRow<Row>& b) {
    return a.score != b.score ? a.score < b.score : a.row < b.row;
  }
  std::size_t capacity_;
  std::vector<ScoredRow<Row>> rows_;
};

}  // namespace mrtt::detail
