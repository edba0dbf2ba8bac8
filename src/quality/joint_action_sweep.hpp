#pragma once
/// The inner machinery shared by the quality table and the relaxed bound: per-(robot, action,
/// target) information terms, and the enumeration of a team's joint actions on them.

#include <algorithm>
#include <span>
#include <type_traits>
#include <vector>

#include "model/information_form.hpp"
#include "mrtt/problem/instance.hpp"
#include "parallel.hpp"
#include "lanes.hpp"

namespace mrtt::detail {

// Each metric of P⁺ = Y⁻¹ written as a score numerator / denominator of the information Y
// = [[a, b], [b, c]] with determinant d (denominator > 0) that is smaller for a better team. Candidates are compared by cross
// multiplication, so the inner loop needs no division, logarithm or square root (but for the
// largest eigenvalue); `posterior_metric` maps a score back to f(P⁺). T is double or Lanes.
struct TraceScore {
  template <class T> static T numerator(T a, T, T c, T) { return a + c; }
  template <class T> static T denominator(T, T, T, T d) { return d; }
  static double posterior_metric(double score) { return score; }
};
struct LogdetScore {
  template <class T> static T numerator(T, T, T, T d) { return -d; }
  template <class T> static T denominator(T, T, T, T) { return T{} + 1.0; }
  static double posterior_metric(double score) { return -std::log(-score); }
};
struct MaxEigenvalueScore {  // λmax(Y⁻¹) = 1 / λmin(Y) = λmax(Y) / det(Y)
  template <class T> static T numerator(T a, T b, T c, T) {
    return 0.5 * (a + c) + square_root(0.25 * (a - c) * (a - c) + b * b);
  }
  template <class T> static T denominator(T, T, T, T d) { return d; }
  static double posterior_metric(double score) { return score; }
};

/// numerator / denominator, for the few places that need the score itself.
template <class Score>
double score_of(const Information<>& y) {
  return Score::numerator(y.a, y.b, y.c, y.d) / Score::denominator(y.a, y.b, y.c, y.d);
}

/// Calls f(Score{}) with the score type of `metric`, so inner loops are compiled per metric.
template <class F>
void with_score(Metric metric, F&& f) {
  switch (metric) {
    case Metric::trace: f(TraceScore{}); return;
    case Metric::logdet: f(LogdetScore{}); return;
    case Metric::max_eigenvalue: f(MaxEigenvalueScore{}); return;
  }
}

/// Information terms of every (robot, action, target) for a block of consecutive targets,
/// structure of arrays with the targets innermost: for one (robot, action) the block's targets
/// are contiguous, padded with zero terms to whole lane groups, so the kernels load a lane
/// group of targets at once. Blocks keep memory bounded.
struct InformationTerms {
  std::vector<double> a, b, c, d;
  std::vector<std::size_t> first_row;  ///< row of (robot, action 0); rows of one robot are consecutive
  std::vector<int> action_count;
  int first_target = 0;
  int block_size = 0;      ///< targets in this block
  std::size_t stride = 0;  ///< length of every row: block_size padded to whole lane groups
  /// Whether some term has det M ≠ 0 (a range_bearing sensor). Otherwise every term is rank one
  /// and `d` is left empty: the sweep neither stores nor adds the zeros.
  bool full_rank = true;

  std::size_t row(int robot, int action) const {
    return (first_row[static_cast<std::size_t>(robot)] + static_cast<std::size_t>(action)) * stride;
  }
};

/// What every sweep needs of an instance, computed once.
struct SweepInput {
  explicit SweepInput(const Instance& instance);
  const Instance& instance;
  std::vector<std::vector<Pose>> poses;  ///< each robot's pose after each of its actions
  std::vector<double> target_x, target_y;  ///< target means, padded with zeros by a lane group
  std::vector<Information<>> priors;     ///< (P⁻)⁻¹ of each target
  bool full_rank;                        ///< some sensor measures both range and bearing (terms carry d)
  int targets_per_block;                 ///< about 4 MiB of information terms per block
};

/// (P⁻)⁻¹ of a target's estimate (its off-diagonal symmetrised), with its determinant.
Information<> prior_information(const Estimate& target);

/// Calls f(information, region) with robot `robot`'s sensing region and its terms' closed form
/// information(frame, dx, dy) of a target offset (T double or Lanes); the frame is used only
/// when the robot has a sensing region or bearing-dependent noise. The choice is made once per
/// robot, outside the loops over targets: a select there would pay for the region test and the
/// bearings of every unlimited sensor too.
template <class F>
void with_term_form(const Instance& instance, int robot, F&& f) {
  const SensorKind sensor = instance.robots[static_cast<std::size_t>(robot)].sensor;
  const SensingRegion region = sensing_region(instance, robot);
  const SensorNoise& noise = instance.sensor_noise;
  if (needs_frame(region, noise))
    f([&](const SensorFrame& frame, auto dx, auto dy) { return information_form(sensor, noise, frame, dx, dy); }, region);
  else
    f([&](const SensorFrame&, auto dx, auto dy) { return information_form(sensor, noise, dx, dy); }, region);
}

/// Fills `terms` for targets [first_target, first_target + target_count), reusing its buffers
/// across blocks (a fresh allocation per block would cost a page fault and a memset per page).
/// `thread_information_terms()` keeps one set per thread across sweeps, for the same reason.
InformationTerms& thread_information_terms();
void compute_information_terms(const SweepInput& input, int first_target, int target_count, int threads,
                               InformationTerms& terms);

/// Summed information of a block of targets, rows of `InformationTerms::stride`.
struct BlockInformation {
  const double* a;
  const double* b;
  const double* c;
  const double* d;
};

/// Priors of targets [first, last) as rows of a, b, c, d padded to `stride` with the identity.
struct PriorRows {
  void assign(const SweepInput& input, int first, int last, std::size_t stride) {
    a.clear(), b.clear(), c.clear(), d.clear();
    for (int j = first; j < last; ++j) {
      const Information<>& p = input.priors[static_cast<std::size_t>(j)];
      a.push_back(p.a), b.push_back(p.b), c.push_back(p.c), d.push_back(p.d);
    }
    a.resize(stride, 1.0), b.resize(stride, 0.0), c.resize(stride, 1.0), d.resize(stride, 1.0);
  }
  BlockInformation block() const { return {a.data(), b.data(), c.data(), d.data()}; }
  std::vector<double> a, b, c, d;
};

/// A reader for `generate` that loads a group's vectors from rows a, b, c, d; d only when
/// `with_d` (else zero).
template <bool with_d>
auto row_reader(const double* a, const double* b, const double* c, const double* d) {
  return [=](auto lanes, std::size_t at) {
    using V = decltype(lanes);
    return Information<V>{load_lanes<V>(a + at), load_lanes<V>(b + at), load_lanes<V>(c + at),
                          with_d ? load_lanes<V>(d + at) : V{}};
  };
}

/// Information of a group of `vectors` × lane-count consecutive targets, one vector per lane
/// group, so a kernel over the group runs as many independent dependency chains.
template <class L, std::size_t vector_count>
struct GroupInformation {
  using Vector = L;
  static constexpr std::size_t vectors = vector_count, size = vectors * lane_count<L>;  ///< size: targets
  L a[vectors], b[vectors], c[vectors], d[vectors];
  /// This information plus a measurement's `term`, as `add_information<full_rank>`.
  template <bool full_rank>
  GroupInformation plus(const GroupInformation& term) const {
    GroupInformation sum;
    for (std::size_t v = 0; v < vectors; ++v) {
      const Information<L> y =
          add_information<full_rank, L>({a[v], b[v], c[v], d[v]}, {term.a[v], term.b[v], term.c[v], term.d[v]});
      sum.a[v] = y.a, sum.b[v] = y.b, sum.c[v] = y.c, sum.d[v] = y.d;
    }
    return sum;
  }
  /// The group whose vector of targets from `at` on is f(L{}, at), an Information<L>.
  template <class F>
  static GroupInformation generate(F&& f) {
    GroupInformation group;
    for (std::size_t v = 0; v < vectors; ++v) {
      const Information<L> y = f(L{}, v * lane_count<L>);
      group.a[v] = y.a, group.b[v] = y.b, group.c[v] = y.c, group.d[v] = y.d;
    }
    return group;
  }
  /// The group at these rows; d is read only when `with_d` (else zero).
  template <bool with_d = true>
  static GroupInformation load(const double* a, const double* b, const double* c, const double* d) {
    return generate(row_reader<with_d>(a, b, c, d));
  }
  void store(double* a_row, double* b_row, double* c_row, double* d_row) const {
    for (std::size_t v = 0; v < vectors; ++v) {
      const std::size_t at = v * lane_count<L>;
      store_lanes(a_row + at, a[v]), store_lanes(b_row + at, b[v]), store_lanes(c_row + at, c[v]);
      store_lanes(d_row + at, d[v]);
    }
  }
  /// The information of the group's target i.
  Information<> target(std::size_t i) const {
    const std::size_t v = i / lane_count<L>, lane = i % lane_count<L>;
    return {a[v][lane], b[v][lane], c[v][lane], d[v][lane]};
  }
};

/// A group of full vectors (Head) followed by one narrower vector (Tail), for a block whose last
/// targets fill at most half a vector: in a full vector its padding lanes would cost as much as
/// targets. Same interface as GroupInformation, and the same arithmetic in every lane.
template <class Head, class Tail>
struct SplitGroup {
  static constexpr std::size_t size = Head::size + Tail::size;
  Head head;
  Tail tail;
  template <bool full_rank>
  SplitGroup plus(const SplitGroup& term) const {
    return {head.template plus<full_rank>(term.head), tail.template plus<full_rank>(term.tail)};
  }
  template <class F>
  static SplitGroup generate(F&& f) {
    return {Head::generate(f), Tail::generate([&](auto lanes, std::size_t at) { return f(lanes, Head::size + at); })};
  }
  template <bool with_d = true>
  static SplitGroup load(const double* a, const double* b, const double* c, const double* d) {
    return generate(row_reader<with_d>(a, b, c, d));
  }
  void store(double* a, double* b, double* c, double* d) const {
    head.store(a, b, c, d), tail.store(a + Head::size, b + Head::size, c + Head::size, d + Head::size);
  }
  Information<> target(std::size_t i) const { return i < Head::size ? head.target(i) : tail.target(i - Head::size); }
};

/// Lane vectors per group of targets: each carries its own best-so-far chain (multiply, compare,
/// select), and the more chains overlap the less the enumeration waits on them; as many as the
/// registers hold without spilling (AVX-512 has 32 vector registers, AVX2 and SSE2 16).
template <std::size_t width>
inline constexpr std::size_t group_vectors = width == 8 ? 3 : 2;

/// The most targets a group holds (partial sums are kept for that many).
inline constexpr std::size_t max_group_size = group_vectors<max_lane_count> * max_lane_count;

/// Per-thread scratch space of the enumeration.
struct SearchWorkspace {
  explicit SearchWorkspace(std::size_t team_size)
      : choice(team_size), count(team_size), stride(team_size), partial(4 * max_group_size * team_size) {}
  std::vector<int> choice, count;
  std::vector<long long> stride;  ///< mixed-radix weight of each member's action in the joint index
  std::vector<double> partial;    ///< level k: priors plus the terms of members 0..k-1, as a, b, c, d rows
};

/// Calls visit(joint_index, information) for every joint action of `team`, in lexicographic
/// order (joint_index is its mixed-radix rank, so 0, 1, 2, ...), with the information under it
/// (prior plus every member's term) of the group of targets at `offset` in the block. The last
/// two members' actions run as two nested loops on sums held in registers, so the innermost loop
/// costs one group's sum per joint action and the visitor keeps its per-target state in
/// registers throughout; members 0..n-3 advance around them as an odometer with running partial
/// sums. `full_rank` is `terms.full_rank`, a template argument so that rank-one terms cost no
/// load or addition of d.
template <class Group, bool full_rank, class Visit>
void enumerate_joint_actions(const InformationTerms& terms, const BlockInformation& priors, std::span<const int> team,
                             std::size_t offset, SearchWorkspace& ws, Visit& visit) {
  constexpr std::size_t size = Group::size;
  const std::size_t n = team.size(), last = n - 1;
  const auto term = [&](std::size_t k, int action) {
    const std::size_t at = terms.row(team[k], action) + offset;
    return Group::template load<full_rank>(terms.a.data() + at, terms.b.data() + at, terms.c.data() + at,
                                           full_rank ? terms.d.data() + at : nullptr);
  };
  const auto level = [&](std::size_t k) {
    const double* p = ws.partial.data() + 4 * size * k;
    return Group::load(p, p + size, p + 2 * size, p + 3 * size);
  };
  const auto set_level = [&](std::size_t k, const Group& sum) {
    double* p = ws.partial.data() + 4 * size * k;
    sum.store(p, p + size, p + 2 * size, p + 3 * size);
  };
  for (std::size_t k = n; k-- > 0;) {
    ws.count[k] = terms.action_count[static_cast<std::size_t>(team[k])];
    ws.stride[k] = k == last ? 1 : ws.stride[k + 1] * ws.count[k + 1];
    ws.choice[k] = 0;
  }
  const Group prior = Group::load(priors.a + offset, priors.b + offset, priors.c + offset, priors.d + offset);
  const int last_count = ws.count[last];
  if (n == 1) {
    for (int action = 0; action < last_count; ++action) visit(action, prior.template plus<full_rank>(term(last, action)));
    return;
  }
  const std::size_t second = n - 2;  // members 0..second-1 form the odometer
  set_level(0, prior);
  const auto add_member = [&](std::size_t k) { set_level(k + 1, level(k).template plus<full_rank>(term(k, ws.choice[k]))); };
  for (std::size_t k = 0; k < second; ++k) add_member(k);
  while (true) {
    long long index = 0;
    for (std::size_t k = 0; k < second; ++k) index += ws.choice[k] * ws.stride[k];
    const Group base = level(second);
    for (int second_action = 0; second_action < ws.count[second]; ++second_action, index += last_count) {
      const Group partial = base.template plus<full_rank>(term(second, second_action));
      for (int action = 0; action < last_count; ++action)
        visit(index + action, partial.template plus<full_rank>(term(last, action)));
    }
    std::ptrdiff_t k = static_cast<std::ptrdiff_t>(second) - 1;  // advance the odometer
    while (k >= 0 && ++ws.choice[static_cast<std::size_t>(k)] == ws.count[static_cast<std::size_t>(k)])
      ws.choice[static_cast<std::size_t>(k--)] = 0;
    if (k < 0) return;
    for (std::size_t l = static_cast<std::size_t>(k); l < second; ++l) add_member(l);
  }
}
/// `enumerate_joint_actions` with `full_rank` = `terms.full_rank`.
template <class Group, class Visit>
void for_each_joint_action(const InformationTerms& terms, const BlockInformation& priors, std::span<const int> team,
                           std::size_t offset, SearchWorkspace& ws, Visit&& visit) {
  if (terms.full_rank)
    enumerate_joint_actions<Group, true>(terms, priors, team, offset, ws, visit);
  else
    enumerate_joint_actions<Group, false>(terms, priors, team, offset, ws, visit);
}

/// Calls search(group value, offset) over the targets [0, count) of a block (rows padded to whole
/// lane groups), in groups of `group_vectors` lane vectors, but four vectors left go as two groups
/// of two: a group of one has a single chain and waits on it. When the last targets fill at most
/// half a vector, the last group ends in a vector of half the width (a SplitGroup).
template <std::size_t width, class Search>
void for_each_target_group(std::size_t count, Search&& search) {
  constexpr std::size_t most = group_vectors<width>, half = width / 2;
  using Full = Lanes<width>;
  const bool narrow_tail = width > 2 && count % width != 0 && count % width <= half;
  const auto run = [&](auto vector_count, std::size_t offset, bool last) {
    constexpr std::size_t vectors = decltype(vector_count)::value;
    if constexpr (width > 2) {
      using Tail = GroupInformation<Lanes<half>, 1>;
      if (last && narrow_tail) {
        if constexpr (vectors == 1)
          search(Tail{}, offset);
        else
          search(SplitGroup<GroupInformation<Full, vectors - 1>, Tail>{}, offset);
        return;
      }
    }
    search(GroupInformation<Full, vectors>{}, offset);
  };
  for (std::size_t offset = 0; offset < count;) {
    const std::size_t left = (count - offset + width - 1) / width;  // lane vectors holding a real target
    if (left >= most && left != most + 1) {
      run(std::integral_constant<std::size_t, most>{}, offset, left == most), offset += most * width;
    } else if (left >= 2) {
      run(std::integral_constant<std::size_t, 2>{}, offset, left == 2), offset += 2 * width;
    } else {
      run(std::integral_constant<std::size_t, 1>{}, offset, true), offset += width;
    }
  }
}

/// Member actions of joint-action ranks for one team, its members' action counts given. The
/// kernels track a rank as a double (an exact integer, far below 2⁵²); multiplying it by a
/// precomputed reciprocal and rounding leaves a quotient at most one off, which is corrected, so
/// decoding a cell costs no division and no branch.
class JointActionDecoder {
 public:
  void set_counts(std::span<const int> counts) {
    count_.assign(counts.begin(), counts.end());
    reciprocal_.clear();
    for (double count : count_) reciprocal_.push_back(1.0 / count);
  }
  void decode(double index, int* actions) const {
    decode(index, [&](std::size_t k, double action) { actions[k] = static_cast<int>(action); });
  }
  /// Calls write(k, action) for each member k with the member's action (a T of exact integers):
  /// T is double, or Lanes of as many ranks.
  template <class T, class Write>
  void decode(T index, Write&& write) const {
    constexpr double round = 0x1p52;  // x + 2⁵² − 2⁵² is x rounded to an integer, for 0 ≤ x < 2⁵²
    for (std::size_t k = count_.size(); k-- > 1;) {
      T quotient = (index * reciprocal_[k] + round) - round;
      T digit = index - quotient * count_[k];
      const auto low = digit < 0.0;
      quotient = low ? quotient - 1.0 : quotient, digit = low ? digit + count_[k] : digit;
      const auto high = digit >= count_[k];
      quotient = high ? quotient + 1.0 : quotient, digit = high ? digit - count_[k] : digit;
      write(k, digit);
      index = quotient;
    }
    write(0, index);
  }

 private:
  std::vector<double> count_, reciprocal_;
};

/// Actions of each member for the joint action of mixed-radix rank `index`.
inline void decode_joint_action(long long index, std::span<const int> counts, std::span<int> actions) {
  JointActionDecoder decoder;
  decoder.set_counts(counts);
  decoder.decode(static_cast<double>(index), actions.data());
}

/// Sweeps every (team, target): block by block of targets, the information terms are computed
/// in parallel, then body(team_begin, team_end, first_target, last_target, terms, priors, ws)
/// runs on chunks of teams in parallel. Each chunk must write only its own results.
template <class Body>
void sweep_teams_and_targets(const SweepInput& input, std::span<const int> members, int team_size, int threads,
                             Body&& body) {
  const int M = static_cast<int>(input.priors.size());
  const std::size_t teams = members.size() / static_cast<std::size_t>(team_size);
  InformationTerms& terms = thread_information_terms();
  PriorRows prior_rows;
  for (int first = 0; first < M; first += input.targets_per_block) {
    const int last = std::min(M, first + input.targets_per_block);
    compute_information_terms(input, first, last - first, threads, terms);
    prior_rows.assign(input, first, last, terms.stride);
    const BlockInformation priors = prior_rows.block();
    parallel_for(teams, threads, 64, [&](std::size_t begin, std::size_t end) {
      SearchWorkspace ws(static_cast<std::size_t>(team_size));
      body(begin, end, first, last, terms, priors, ws);
    });
  }
}

}  // namespace mrtt::detail
