// auction: a consensus-based auction in the spirit of CBAA (Choi, Brunet & How, 2009). Every
// robot keeps a winner list, one entry per target: the best claim it knows (team, actions, w,
// the round it was made in) or the release of one. The owner of a team (as distributed-greedy
// splits them) claims, at most one at a time, its best pair that beats the target's winner and
// every claim holding one of its robots; a claim that later loses one of its robots to a better
// claim is released by its owner, with a newer stamp. Winner lists merge entry by entry (the
// better claim wins; a newer stamp of the same team replaces an older one). A robot decides on
// the winning claim that holds it, or idle, once its list has been quiet for the longest path
// a claim has travelled to it plus `patience` rounds. Teams of n ≥ 2 first flood the robots'
// states. Feasible whatever the losses (a team forms only when its members decided alike),
// but not exact: a robot may decide before a far claim reaches it.

#include <algorithm>

#include "decentralized/greedy_order.hpp"
#include "decentralized/local_step.hpp"
#include "decentralized/protocol.hpp"
#include "decentralized/state_flood.hpp"

namespace mrtt::detail {

namespace {

bool is_release(const Bid& bid) { return bid.kind == BidKind::release; }

class Auction final : public Protocol {
 public:
  Auction(RobotView view, const RobotPlannerSettings& settings)
      : Protocol(std::move(view), settings),
        flood_(own_state(view_), robots_, settings_.hops),
        winners_(static_cast<std::size_t>(targets_)),
        changed_(static_cast<std::size_t>(targets_), false) {}

 private:
  std::optional<Message> next_message() override {
    if (!bidding_ && (team_size_ == 1 || flood_.complete() || round_ - 1 - flood_.last_news() >= settings_.patience)) {
      owned_ = owned_rows(view_, flood_.states(), team_size_);
      evaluations_ += count_evaluations(owned_.step.instance, owned_.rows);
      bidding_ = true, last_change_ = round_;
    }
    if (bidding_ && !decided()) {
      if (round_ - 1 - last_change_ >= farthest_ + settings_.patience) decide_on_winners();
      else update_claim();
    }
    Message message = blank_message();
    message.phase = bidding_ ? 1 : 0;
    if (team_size_ > 1) flood_.put(message, round_, !bidding_);
    for (std::size_t j = 0; j < winners_.size(); ++j) {
      if (!changed_[j]) continue;
      changed_[j] = false;
      if (relays(winners_[j]->hops)) message.bids.push_back(*winners_[j]);
    }
    if (message.states.empty() && message.bids.empty() && round_ > 1) return std::nullopt;
    return message;
  }

  void take(const Message& message) override {
    if (team_size_ > 1) flood_.take(message, message.phase == 0);
    for (Bid bid : message.bids) {
      if (bid.kind != BidKind::claim && bid.kind != BidKind::release) continue;
      ++bid.hops;
      farthest_ = std::max(farthest_, bid.hops);
      merge(std::move(bid));
    }
  }

  void merge(Bid bid) {
    std::optional<Bid>& known = winners_[static_cast<std::size_t>(bid.target)];
    const bool same_team = known && known->team == bid.team;
    const bool replaces = !known || (same_team ? bid.stamp > known->stamp
                                               : is_release(*known) || (!is_release(bid) && precedes(bid, *known)));
    if (!replaces) return;
    known = std::move(bid);
    changed_[static_cast<std::size_t>(known->target)] = true;
    last_change_ = round_, rescan_ = true;
  }

  /// The best live claim holding `robot` in this robot's winner list.
  const Bid* claim_holding(int robot) const {
    const Bid* best = nullptr;
    for (const std::optional<Bid>& winner : winners_)
      if (winner && !is_release(*winner) && std::ranges::find(winner->team, robot) != winner->team.end() &&
          (!best || precedes(*winner, *best)))
        best = &*winner;
    return best;
  }

  /// Whether `claim` wins its target and every one of its robots in this robot's list.
  bool winning(const Bid& claim) const {
    const std::optional<Bid>& winner = winners_[static_cast<std::size_t>(claim.target)];
    return winner && !is_release(*winner) && same_pair(*winner, claim) &&
           std::ranges::all_of(claim.team, [&](int r) { return same_pair(*claim_holding(r), claim); });
  }

  /// Keeps, releases or makes this robot's one claim as an owner.
  void update_claim() {
    if (claim_) {
      const std::optional<Bid>& winner = winners_[static_cast<std::size_t>(claim_->target)];
      if (!winner || winner->team != claim_->team || is_release(*winner)) {
        claim_.reset();  // outbid on its target
      } else if (!winning(*claim_)) {
        Bid release = *claim_;
        release.kind = BidKind::release, release.stamp = round_, release.hops = 0;
        merge(std::move(release));
        claim_.reset();
      } else {
        return;
      }
    }
    // The best claim depends only on the winner list: without a change since the last search
    // came up empty, it would come up empty again.
    if (!rescan_) return;
    rescan_ = false;
    std::optional<Bid> best;
    for (int t = 0; t < owned_.rows.num_teams(); ++t)
      for (int j = 0; j < targets_; ++j) {
        if (best && !owned_.precedes(t, j, *best)) continue;
        const std::optional<Bid>& winner = winners_[static_cast<std::size_t>(j)];
        if (winner && !is_release(*winner) && !owned_.precedes(t, j, *winner)) continue;
        if (std::ranges::any_of(owned_.fleet_team(t), [&](int r) {
              const Bid* holding = claim_holding(r);
              return holding && !owned_.precedes(t, j, *holding);
            }))
          continue;
        best = pair_bid(owned_, t, j);
      }
    if (!best) return;
    best->kind = BidKind::claim, best->key = best->target, best->stamp = round_, best->hops = 0;
    claim_ = best;
    merge(std::move(*best));
  }

  void decide_on_winners() {
    const Bid* holding = claim_holding(view_.robot);
    if (holding && winning(*holding)) return decide({holding->target, holding->team, holding->actions, holding->quality});
    decide({});
  }

  StateFlood flood_;
  OwnedRows owned_{};
  bool bidding_ = false;
  std::vector<std::optional<Bid>> winners_;  ///< per target: the best claim known, or a release
  std::vector<bool> changed_;                ///< since the last broadcast
  std::optional<Bid> claim_;                 ///< this robot's claim as an owner
  int last_change_ = 0, farthest_ = 1;
  bool rescan_ = true;  ///< the winner list changed since update_claim last searched
};

}  // namespace

std::unique_ptr<Protocol> make_auction(RobotView view, const RobotPlannerSettings& settings) {
  return std::make_unique<Auction>(std::move(view), settings);
}

}  // namespace mrtt::detail
