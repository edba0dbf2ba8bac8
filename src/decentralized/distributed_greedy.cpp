// distributed-greedy: the centralized greedy, computed by the robots together. Each robot owns
// the rows of some of its teams (team t belongs to its member t[(Σ t) mod n], which splits the
// table evenly). In phases, every robot folds its best available (team, target) per target and
// per robot into two max-consensus vectors flooded through the network, with `heard` bits
// saying whose contributions are in; a phase ends when every robot is heard (or after
// `patience` rounds without news). Then every robot takes the same set of locally dominant
// pairs — best on their target and best for each of their robots —, which the greedy takes
// too (greedy_order.hpp's strict order), and the next phase starts without them. Teams of
// n ≥ 2 first flood the robots' states, and their members accept a pair before they commit.
//
// On a lossy radio a message that arrives must be enough on its own, so a robot sends all its
// slots, not their changes: a receiver may then take its heard bits as facts (whoever it has
// heard of, its slots hold at least that robot's contribution). It ends a phase only once it
// has heard every robot (or after 2 · loss_wait more rounds of silence), speaks every round
// until then, and for as long as a neighbour last said it is behind; a neighbour still in the
// phase it has left gets the pairs that phase took (`taken`), an established fact it settles on.

#include <algorithm>
#include <map>
#include <set>

#include "decentralized/greedy_order.hpp"
#include "decentralized/local_step.hpp"
#include "decentralized/protocol.hpp"
#include "decentralized/state_flood.hpp"

namespace mrtt::detail {

namespace {

/// Bids of one kind keyed by target or robot, with what changed since the last broadcast. Only
/// the keys that hold a bid take room: a robot keeps what it heard of, not a slot per robot.
struct BidSlots {
  std::map<int, Bid> slot;
  std::set<int> changed;
  const Bid* find(int key) const {
    const auto it = slot.find(key);
    return it == slot.end() ? nullptr : &it->second;
  }
};

class DistributedGreedy final : public Protocol {
 public:
  DistributedGreedy(RobotView view, const RobotPlannerSettings& settings)
      : Protocol(std::move(view), settings),
        flood_(own_state(view_), robots_, settings_.hops, lossy()),
        used_(static_cast<std::size_t>(robots_), false),
        covered_(static_cast<std::size_t>(targets_), false) {}

 private:
  std::optional<Message> next_message() override {
    if (phase_ == 0 && (team_size_ == 1 || flood_.complete() || round_ - 1 - flood_.last_news() >= wait_)) {
      owned_ = owned_rows(view_, flood_.states(), team_size_);
      evaluations_ += count_evaluations(owned_.step.instance, owned_.rows);
      start_phase(1);
    } else if (phase_ > 0 && settled_elsewhere_) {
      const std::vector<Bid> taken = std::move(*settled_elsewhere_);
      settle_phase(taken, !taken.empty());
      start_phase(phase_ + 1);
    } else if (phase_ > 0 && phase_sent_ && (round_ - 1 - last_growth_ >= wait_ ||
                                             (heard_count_ == robots_ && (lossy() || !unsent_phase_news())))) {
      end_phase();
      start_phase(phase_ + 1);
    }
    if (accepted_ && !decided()) settle_acceptance();

    Message message = blank_message();
    message.phase = phase_;
    if (team_size_ > 1) flood_.put(message, round_, phase_ == 0);
    bool changed = false;
    if (phase_ > 0) {
      message.heard = heard_;
      for (BidSlots* slots : {&target_best_, &robot_best_, &accepts_}) {
        changed = changed || !slots->changed.empty();
        if (lossy()) {
          for (const auto& held : slots->slot)
            if (relays(held.second.hops)) message.bids.push_back(held.second);
        } else {
          for (const int key : slots->changed)
            if (const Bid& bid = slots->slot.at(key); relays(bid.hops)) message.bids.push_back(bid);
        }
        slots->changed.clear();
      }
      if (lossy() && neighbour_in(phase_ - 1)) message.bids.insert(message.bids.end(), settled_.begin(), settled_.end());
    }
    const bool asks = lossy() && (phase_ == 0 ? !flood_.complete() : heard_count_ < robots_ || neighbour_behind());
    const bool news = !message.states.empty() || (lossy() ? changed || asks : !message.bids.empty()) || heard_changed_ ||
                      !phase_sent_;
    heard_changed_ = false;
    if (phase_ > 0) phase_sent_ = true;
    if (!news && round_ > 1) return std::nullopt;
    return message;
  }

  void take(const Message& message) override {
    if (team_size_ > 1) flood_.take(message, message.phase == 0);
    for (const Bid& bid : message.bids)
      if (bid.kind == BidKind::accept) fold_accept(arrived(bid));
    if (lossy()) hear_from(message);
    if (message.phase == 0) return;
    if (message.phase > phase_) future_[message.phase].push_back(message);
    else if (message.phase == phase_) fold_phase(message);
  }

  std::vector<int> known_covered() const override {
    std::vector<int> covered;
    for (int j = 0; j < targets_; ++j)
      if (covered_[static_cast<std::size_t>(j)] && !worthless_.contains(j)) covered.push_back(j);
    return covered;
  }

  /// Whether something of this phase is still to be relayed: a robot leaves a phase only after
  /// passing on all it learned in it, or the neighbours behind it would wait for it in vain.
  bool unsent_phase_news() const {
    return heard_changed_ || !target_best_.changed.empty() || !robot_best_.changed.empty();
  }

  /// What a lossy radio's robot keeps of a neighbour: where its last message said it was.
  struct NeighbourReport {
    int phase = 0;
    bool heard_all = false;
  };

  void hear_from(const Message& message) {
    const bool heard_all = message.heard.size() == static_cast<std::size_t>(robots_) &&
                           std::ranges::all_of(message.heard, [](bool heard) { return heard; });
    neighbours_[message.sender] = {message.phase, heard_all};
    if (phase_ == 0 || message.phase != phase_ + 1 || settled_elsewhere_) return;
    std::vector<Bid> taken;
    for (const Bid& bid : message.bids)
      if (bid.kind == BidKind::taken && bid.stamp == phase_) taken.push_back(bid);
    if (!taken.empty()) settled_elsewhere_ = std::move(taken);
  }

  /// Whether a neighbour last said it is in `phase` (≥ 1).
  bool neighbour_in(int phase) const {
    return phase > 0 && std::ranges::any_of(neighbours_, [&](const auto& heard) { return heard.second.phase == phase; });
  }

  /// Whether a neighbour last said it is in an earlier phase, or in this one without every robot heard.
  bool neighbour_behind() const {
    return std::ranges::any_of(neighbours_, [&](const auto& heard) {
      const NeighbourReport& report = heard.second;
      return report.phase > 0 && (report.phase < phase_ || (report.phase == phase_ && !report.heard_all));
    });
  }

  static Bid arrived(Bid bid) {
    ++bid.hops;
    return bid;
  }

  bool available(const Bid& bid) const {
    return !covered_[static_cast<std::size_t>(bid.target)] &&
           std::ranges::none_of(bid.team, [&](int r) { return used_[static_cast<std::size_t>(r)]; });
  }

  /// Clears the slots whose best pair was taken away (a robot or its target went to a dominant
  /// pair) and returns the keys still held, increasing: a pair still available is still the best
  /// of its slot, since pairs only ever leave, so only the other (stale) slots need the robots'
  /// contributions again.
  std::vector<int> clear_stale(BidSlots& slots) const {
    std::erase_if(slots.slot, [&](const auto& held) { return stalled_phases_ > 0 || !available(held.second); });
    slots.changed.clear();
    std::vector<int> kept;
    for (const auto& held : slots.slot) kept.push_back(held.first);
    return kept;
  }

  void start_phase(int phase) {
    phase_ = phase;
    phase_sent_ = false;
    settled_elsewhere_.reset();
    const std::vector<int> kept_target = clear_stale(target_best_), kept_robot = clear_stale(robot_best_);
    const auto stale = [](const std::vector<int>& kept, int key) { return !std::ranges::binary_search(kept, key); };
    heard_.assign(static_cast<std::size_t>(robots_), false);
    heard_[static_cast<std::size_t>(view_.robot)] = true;
    heard_count_ = 1, last_growth_ = round_;
    for (int t = 0; t < owned_.rows.num_teams(); ++t) {
      std::optional<Bid> best;
      if (std::ranges::any_of(owned_.rows.team(t), [&](int r) { return used_[static_cast<std::size_t>(owned_.step.fleet_index[static_cast<std::size_t>(r)])]; }))
        continue;
      for (int j = 0; j < targets_; ++j) {
        if (covered_[static_cast<std::size_t>(j)]) continue;
        const bool better = !best || owned_.precedes(t, j, *best);
        const Bid* slot = target_best_.find(j);
        const bool folds = stale(kept_target, j) && (!slot || owned_.precedes(t, j, *slot));
        if (!better && !folds) continue;
        Bid bid = pair_bid(owned_, t, j);
        if (better) best = bid;
        if (folds) fold(target_best_, j, std::move(bid), BidKind::target_best);
      }
      if (best)
        for (int r : best->team)
          if (stale(kept_robot, r)) fold(robot_best_, r, *best, BidKind::robot_best);
    }
    if (accepts_.slot.contains(view_.robot)) accepts_.changed.insert(view_.robot);  // again, for whoever missed it
    if (const auto early = future_.find(phase); early != future_.end())
      for (const Message& message : early->second) fold_phase(message);
    future_.erase(future_.begin(), future_.upper_bound(phase));
  }

  void fold(BidSlots& slots, int key, Bid bid, BidKind kind) {
    bid.kind = kind, bid.key = key;
    const auto [slot, empty] = slots.slot.try_emplace(key);
    if (!empty && !precedes(bid, slot->second)) return;
    slot->second = std::move(bid);
    slots.changed.insert(key);
  }

  void fold_accept(Bid bid) {
    const int key = bid.key;
    const auto [slot, empty] = accepts_.slot.try_emplace(key);
    if (!empty && slot->second.stamp >= bid.stamp) return;
    slot->second = std::move(bid);
    accepts_.changed.insert(key);
  }

  void fold_phase(const Message& message) {
    if (message.heard.size() == heard_.size())
      for (std::size_t r = 0; r < heard_.size(); ++r)
        if (message.heard[r] && !heard_[r]) heard_[r] = true, ++heard_count_, last_growth_ = round_, heard_changed_ = true;
    // Most bids lose to what their slot holds: only a winner is copied.
    for (const Bid& bid : message.bids) {
      BidSlots* slots = bid.kind == BidKind::target_best ? &target_best_ : bid.kind == BidKind::robot_best ? &robot_best_ : nullptr;
      if (!slots) continue;
      const Bid* slot = slots->find(bid.key);
      if (!slot || precedes(bid, *slot)) fold(*slots, bid.key, arrived(bid), bid.kind);
    }
  }

  /// Takes every locally dominant pair of this robot's view of the phase.
  void end_phase() {
    bool any = false;
    std::vector<Bid> dominant_pairs;
    for (const auto& [j, target_best] : target_best_.slot) {
      const Bid* best = &target_best;
      if (covered_[static_cast<std::size_t>(j)]) continue;
      any = true;
      const bool dominant = std::ranges::all_of(best->team, [&](int r) {
        const Bid* of_robot = robot_best_.find(r);
        return of_robot && same_pair(*of_robot, *best);
      });
      if (dominant) dominant_pairs.push_back(*best);
    }
    settle_phase(dominant_pairs, any);
  }

  /// Takes `pairs` as this phase's (`any`: the phase had a pair left to take).
  void settle_phase(const std::vector<Bid>& pairs, bool any) {
    for (const Bid& pair : pairs) {
      covered_[static_cast<std::size_t>(pair.target)] = true;
      if (pair.quality == 0.0) worthless_.insert(pair.target);
      for (int r : pair.team) used_[static_cast<std::size_t>(r)] = true;
      if (std::ranges::find(pair.team, view_.robot) == pair.team.end()) continue;
      if (team_size_ == 1) {
        decide({pair.target, pair.team, pair.actions, pair.quality});
      } else {
        accepted_ = pair;
        Bid accept = pair;
        accept.kind = BidKind::accept, accept.key = view_.robot, accept.hops = 0, accept.stamp = phase_;
        fold_accept(std::move(accept));
      }
    }
    if (lossy()) {
      settled_ = pairs;
      for (Bid& pair : settled_) pair.kind = BidKind::taken, pair.key = pair.target, pair.hops = 0, pair.stamp = phase_;
    }
    const bool took = !pairs.empty();
    const int free_robots = static_cast<int>(std::ranges::count(used_, false));
    over_ = !any || free_robots < team_size_ || std::ranges::all_of(covered_, [](bool c) { return c; });
    // With every robot heard, the best pair is dominant; a phase without one means this robot's
    // view is stale (losses, partitions): its next phase starts from scratch, and after
    // `patience` such phases it stops waiting.
    stalled_phases_ = took ? 0 : stalled_phases_ + 1;
    if (stalled_phases_ > settings_.patience) over_ = true;
    if (over_ && !accepted_) decide({});
  }

  /// Commits once every member accepted the same pair. Gives it up when a member accepted
  /// another pair, or said nothing for `patience` phases (it saw the greedy otherwise).
  void settle_acceptance() {
    bool all = true, lost = false;
    for (int member : accepted_->team) {
      const Bid* accept = accepts_.find(member);
      if (!accept) all = false;
      else if (!same_pair(*accept, *accepted_)) lost = true;
    }
    if (all && !lost) return decide({accepted_->target, accepted_->team, accepted_->actions, accepted_->quality});
    const int accepted_in = accepts_.slot.at(view_.robot).stamp;
    if (!lost && phase_ - accepted_in <= settings_.patience) return;
    used_[static_cast<std::size_t>(view_.robot)] = false;
    covered_[static_cast<std::size_t>(accepted_->target)] = false;
    worthless_.erase(accepted_->target);
    accepted_.reset();
    if (over_) decide({});
  }

  StateFlood flood_;
  OwnedRows owned_{};
  std::vector<bool> used_, covered_;  ///< this robot's view of the greedy so far
  std::set<int> worthless_{};         ///< the covered targets whose pair is worth nothing (no team)
  int phase_ = 0;
  bool phase_sent_ = false, over_ = false;
  int stalled_phases_ = 0;  ///< phases in a row that took no pair
  BidSlots target_best_, robot_best_, accepts_;
  std::vector<bool> heard_{};
  int heard_count_ = 0, last_growth_ = 0;
  bool heard_changed_ = false;
  std::map<int, std::vector<Message>> future_;  ///< messages of phases this robot has not reached
  std::optional<Bid> accepted_;
  // A lossy radio's repairs.
  std::map<int, NeighbourReport> neighbours_;       ///< by the robots heard
  std::vector<Bid> settled_;                        ///< the pairs the last phase took, as `taken`
  std::optional<std::vector<Bid>> settled_elsewhere_;  ///< this phase's, as a neighbour relayed them
};

}  // namespace

std::unique_ptr<Protocol> make_distributed_greedy(RobotView view, const RobotPlannerSettings& settings) {
  return std::make_unique<DistributedGreedy>(std::move(view), settings);
}

}  // namespace mrtt::detail
