// auction: a consensus-based auction in the spirit of CBAA (Choi, Brunet & How, 2009). The owner
// of a team (as distributed-greedy splits them) holds at most one claim at a time: its best pair
// that beats, in greedy's order, the best claim on the pair's target and every claim holding one
// of its robots. Each owner's newest word — its claim, or the release of its last one — carries
// the owner's own sequence number, and every robot keeps the newest word of every owner: a
// register per owner that merges by sequence, so a claim its owner has moved on from can never
// come back from a slow path. A claim wins when it is the best on its target and the best holding
// each of its robots; an owner whose claim stops winning claims its next best pair, or releases.
// A robot decides on the winning claim that holds it, or idle, once nothing has changed for
// 2d + 1 + `patience` rounds, d the farthest it knows a robot to be (a word's or a state's hops;
// it knows them all before such a quiet: for n = 1 every robot claims in round 1, and for n ≥ 2
// the states flood first). Why that is agreement on a connected lossless graph without hop
// limit: every new word reaches every robot, one at distance d(X, here) after that many rounds,
// and a change it sets off at a robot Y comes d(X, Y) + 1 rounds later and reaches here at most
// 2·d(Y, here) + 1 ≤ 2d + 1 rounds after X's word did. After that quiet nothing is on its way:
// every robot decides on the same words, and no robot is unmatched or duplicated (quiet for
// d + `patience` left a robot idle whose partners decided on a team with it on 2 of 600 random
// graphs). Teams of n ≥ 2 first flood the robots' states. Feasible whatever the losses (a team
// forms only when its members decided alike), not exact: the pairs that survive are not always
// greedy's. Which claims meet first decides what it settles on, so on a lossy radio it runs in
// epochs (synchronizer.cpp): its lossless run's messages and decisions exactly, later. Given fewer rounds than default_max_rounds, it repairs
// instead: a robot repeats every word it learned in the last `patience` + loss_wait rounds, so
// that each crosses a link with probability 1 − 10⁻⁶, and it decides after
// d_w · ⌈1 / (1 − p)⌉ + patience + loss_wait quiet rounds, d_w the farthest a word travelled to
// it (the expected time a word takes over that path, and the same margin): sooner, but on what
// met first, so without that agreement.

#include <algorithm>
#include <cstdint>
#include <map>
#include <set>

#include "decentralized/greedy_order.hpp"
#include "decentralized/local_step.hpp"
#include "decentralized/protocol.hpp"
#include "decentralized/state_flood.hpp"

namespace mrtt::detail {

namespace {

class Auction final : public Protocol {
 public:
  Auction(RobotView view, const RobotPlannerSettings& settings)
      : Protocol(std::move(view), settings),
        flood_(own_state(view_), robots_, settings_.hops, lossy()),
        best_on_target_(static_cast<std::size_t>(targets_)) {}

 private:
  std::optional<Message> next_message() override {
    if (!bidding_ && (team_size_ == 1 || flood_.complete() || round_ - 1 - flood_.last_news() >= wait_)) {
      owned_ = owned_rows(view_, flood_.states(), team_size_);
      evaluations_ += count_evaluations(owned_.step.instance, owned_.rows);
      for (const auto& state : flood_.states()) farthest_state_ = std::max(farthest_state_, state.second.hops);
      bidding_ = true, last_change_ = round_;
    }
    if (bidding_ && !decided()) {
      if (round_ - 1 - last_change_ >= quiet_rounds()) decide_on_winners();
      else update_claim();
    }
    Message message = blank_message();
    message.phase = bidding_ ? 1 : 0;
    if (team_size_ > 1) flood_.put(message, round_, !bidding_);
    // changed_ may name this robot before its first claim (a garbled word "older than ours" does):
    // it has no word to send yet.
    if (lossy()) {
      for (const auto& [owner, word] : words_)
        if ((changed_.contains(owner) || round_ - learned_.at(owner) < repeat_wait_) && relays(word.hops)) message.bids.push_back(word);
    } else {
      for (const int owner : changed_)
        if (const auto word = words_.find(owner); word != words_.end() && relays(word->second.hops))
          message.bids.push_back(word->second);
    }
    changed_.clear();
    const bool asks = lossy() && !bidding_ && !flood_.complete();  // its heard bits make the neighbours resend
    if (message.states.empty() && message.bids.empty() && !asks && round_ > 1) return std::nullopt;
    return message;
  }

  void take(const Message& message) override {
    if (team_size_ > 1) flood_.take(message, message.phase == 0);
    for (const Bid& bid : message.bids) {  // most are known already: only news is copied
      if (bid.kind != BidKind::claim && bid.kind != BidKind::release) continue;
      if (bid.key == view_.robot) {  // a neighbour still holds an older word of ours: say the newest again
        if (bid.stamp < sequence_) changed_.insert(view_.robot);
        continue;
      }
      if (const auto known = words_.find(bid.key); known != words_.end() && bid.stamp <= known->second.stamp) {
        // A neighbour still holding an older word of this owner is told the newer one again
        // (what heals a lost delivery); the same word again is news to nobody.
        if (bid.stamp < known->second.stamp) changed_.insert(bid.key);
        continue;
      }
      Bid& word = words_[bid.key] = bid;  // in place: the claims ranked point into words_
      if (lossy()) learned_[bid.key] = round_;
      farthest_ = std::max(farthest_, ++word.hops);
      changed_.insert(bid.key);
      changed_since_search_ = true, last_change_ = round_;
    }
  }

  /// The rounds without a change after which this robot decides (see the top of the file). In
  /// 64 bits: a neighbour's word may say it travelled up to INT_MAX − 1 deliveries.
  std::int64_t quiet_rounds() const {
    if (lossy()) return std::int64_t{farthest_} * hop_rounds_ + repeat_wait_;  // repairs: sooner, on what met first
    return 2 * std::int64_t{std::max(farthest_, farthest_state_)} + 1 + repeat_wait_;
  }

  /// A live claim of another owner's newest word, or null.
  const Bid* claim_of(int owner) const {
    const auto word = words_.find(owner);
    return word != words_.end() && word->second.kind == BidKind::claim ? &word->second : nullptr;
  }

  /// The best claim of the other owners holding robot `r`, or null.
  const Bid* best_holding(int r) const {
    const auto best = best_holding_.find(r);
    return best == best_holding_.end() ? nullptr : best->second;
  }

  /// The best claim of the other owners on each target and holding each robot.
  void rank_claims() {
    std::ranges::fill(best_on_target_, nullptr), best_holding_.clear();
    const auto keep = [](const Bid*& best, const Bid& claim) {
      if (!best || precedes(claim, *best)) best = &claim;
    };
    for (const auto& [owner, word] : words_) {
      if (owner == view_.robot || word.kind != BidKind::claim) continue;
      keep(best_on_target_[static_cast<std::size_t>(word.target)], word);
      for (int r : word.team) keep(best_holding_[r], word);
    }
  }

  /// Whether nothing the other owners claim beats this robot's claiming row t for `target`.
  bool claimable(int t, int target) const {
    const Bid* on_target = best_on_target_[static_cast<std::size_t>(target)];
    if (on_target && !owned_.precedes(t, target, *on_target)) return false;
    return std::ranges::none_of(owned_.fleet_team(t), [&](int r) {
      const Bid* holding = best_holding(r);
      return holding && !owned_.precedes(t, target, *holding);
    });
  }

  /// Whether `claim` beats every other claim on its target or holding one of its robots.
  bool winning(const Bid& claim) const {
    const auto beats = [&](const Bid* other) { return !other || other == &claim || precedes(claim, *other); };
    if (!beats(best_on_target_[static_cast<std::size_t>(claim.target)])) return false;
    if (!std::ranges::all_of(claim.team, [&](int r) { return beats(best_holding(r)); })) return false;
    const Bid* own = claim_of(view_.robot);
    const bool conflicts = own && own != &claim && (own->target == claim.target ||
                                                   std::ranges::find_first_of(own->team, claim.team) != own->team.end());
    return !conflicts || precedes(claim, *own);
  }

  /// Keeps this robot's claim as an owner while it wins; otherwise claims the best pair nothing
  /// beats, or releases.
  void update_claim() {
    if (!changed_since_search_) return;  // the same words give the same answer
    changed_since_search_ = false;
    rank_claims();
    const int self = view_.robot;
    if (const Bid* own = claim_of(self); own && winning(*own)) return;
    std::optional<int> best_team, best_target;
    for (int t = 0; t < owned_.rows.num_teams(); ++t)
      for (int j = 0; j < targets_; ++j) {
        if (best_team && !greedy_precedes(owned_.rows.weight(t, j), owned_.fleet_team(t), j,
                                          owned_.rows.weight(*best_team, *best_target), owned_.fleet_team(*best_team), *best_target))
          continue;
        if (claimable(t, j)) best_team = t, best_target = j;
      }
    const auto word = words_.find(self);
    if (!best_team && (word == words_.end() || word->second.kind == BidKind::release)) return;  // nothing held, nothing to claim
    Bid next = best_team ? pair_bid(owned_, *best_team, *best_target) : word->second;
    next.kind = best_team ? BidKind::claim : BidKind::release;
    next.key = view_.robot, next.hops = 0, next.stamp = ++sequence_;
    words_[self] = std::move(next);
    if (lossy()) learned_[self] = round_;
    changed_.insert(self), last_change_ = round_;
  }

  std::vector<int> known_covered() const override { return covered_; }

  void decide_on_winners() {
    rank_claims();
    for (const auto& [owner, word] : words_)
      if (word.kind == BidKind::claim && word.quality > 0.0 && winning(word)) covered_.push_back(word.target);
    std::ranges::sort(covered_);
    const Bid* holding = claim_of(view_.robot);
    if (const Bid* other = best_holding(view_.robot); other && (!holding || precedes(*other, *holding)))
      holding = other;
    if (holding && winning(*holding)) return decide({holding->target, holding->team, holding->actions, holding->quality});
    decide({});
  }

  StateFlood flood_;
  OwnedRows owned_{};
  bool bidding_ = false;
  // Only the owners heard of take room, not a slot per robot.
  std::map<int, Bid> words_;  ///< per owner robot: its newest claim or release
  std::set<int> changed_;     ///< owners whose word changed since the last broadcast
  std::map<int, int> learned_;  ///< a lossy radio's: per owner, the round its word here last changed
  std::vector<const Bid*> best_on_target_;  ///< over the other owners' claims, per target
  std::map<int, const Bid*> best_holding_;  ///< and per robot they hold
  int sequence_ = 0;  ///< this robot's words so far, the stamp of its newest
  int last_change_ = 0;
  int farthest_ = 1;        ///< the most deliveries a word travelled to this robot
  int farthest_state_ = 0;  ///< and a state, when it started bidding
  bool changed_since_search_ = true;
  std::vector<int> covered_{};  ///< the targets of the winning claims worth something, once decided
};

}  // namespace

std::unique_ptr<Protocol> make_auction(RobotView view, const RobotPlannerSettings& settings) {
  auto auction = std::make_unique<Auction>(view, settings);  // which checks the view and settings
  const int enough = default_max_rounds(view.num_robots, static_cast<int>(view.targets.size()), view.settings.team_size,
                                        settings.drop_probability);
  if (!(settings.drop_probability > 0.0) || settings.max_rounds.value_or(enough) < enough) return auction;
  RobotPlannerSettings lossless = settings;
  lossless.drop_probability = 0.0;
  auto replayed = std::make_unique<Auction>(view, lossless);  // before the view moves
  return make_synchronized(std::move(replayed), std::move(view), settings);
}

}  // namespace mrtt::detail
