// A synchronizer: a planner's lossless protocol run over a lossy radio in epochs, one lossless
// round each, so that it sends and decides exactly what it would over a lossless radio (the
// α-synchronizer of Awerbuch 1985, with the acknowledgements carried by every message).
//
// Epoch e's message of a robot is what its lossless protocol sends in round e, after taking its
// neighbours' messages of epoch e − 1 in increasing sender order, as the lossless radio delivers
// them. A robot moves on from epoch e once it holds every neighbour's message of epoch e (a
// neighbour silent in e says so), so no two neighbours are more than one epoch apart, and each
// robot only ever needs a neighbour's message of its own epoch or the next. Every message says the
// sender's epoch and whose messages of it the sender holds; from that a robot knows what a
// neighbour still lacks of its own, and every round it sends the earliest such epoch's message,
// or only its report when nobody lacks anything. A report heard is never newer than the truth,
// so a robot resends until it hears the neighbour holds it: what is lost is sent again.
//
// Neighbours: the robots heard in the first patience + loss_wait rounds, in which every robot
// speaks every round and nobody moves on (a link delivers none of them with probability at most
// 10⁻⁶, or its cut heals within patience rounds); its epoch-1 message goes out, as any epoch's
// does, while a report heard lacks it (not every round: a report alone is enough to be heard). A robot heard only later
// is answered but not waited for, and a neighbour more than one epoch ahead is not waiting for
// this robot: it stops waiting for it too. Either costs the exactness, never the feasibility.

#include <algorithm>
#include <map>
#include <set>

#include "decentralized/protocol.hpp"
#include "mrtt/error.hpp"

namespace mrtt::detail {

namespace {

class Synchronized final : public Protocol {
 public:
  Synchronized(std::unique_ptr<Protocol> lossless, RobotView view, const RobotPlannerSettings& settings)
      : Protocol(std::move(view), settings), lossless_(std::move(lossless)) {}

 private:
  /// A robot's lossless message of one epoch; none when its protocol was silent in it.
  using Content = std::optional<Message>;

  /// One of this robot's messages, and the last round it went out.
  struct Own {
    Content content;
    int last_sent = 0;
  };

  /// What this robot knows of a robot it hears: its newest report, the round it arrived, and its
  /// messages of this robot's epoch and the next.
  struct Peer {
    int epoch = 0;
    std::vector<bool> holds;
    int reported = 0;
    std::map<int, Content> contents;
  };

  std::vector<int> known_covered() const override { return lossless_->known_covered(); }

  std::optional<Message> next_message() override {
    if (epoch_ == 0 || (round_ > repeat_wait_ && holds_the_neighbours_epoch())) advance();
    const int content = content_to_send();
    Own* own = content > 0 ? &own_.at(content) : nullptr;
    Message message = own && own->content ? *own->content : blank_message();
    if (own) own->last_sent = round_;
    EpochReport& report = message.epochs.emplace();
    report.epoch = epoch_, report.content = content, report.silent = own && !own->content;
    report.holds.assign(static_cast<std::size_t>(robots_), false);
    for (const auto& [robot, peer] : peers_) report.holds[static_cast<std::size_t>(robot)] = peer.contents.contains(epoch_);
    return message;
  }

  void take(const Message& message) override {
    if (!message.epochs) throw InvalidInput("message.epochs", "missing: a lossy radio's auction planner says its epoch");
    const EpochReport& report = *message.epochs;
    Peer& peer = peers_[message.sender];
    peer.epoch = report.epoch, peer.holds = report.holds, peer.reported = round_;
    if (round_ <= repeat_wait_) neighbours_.insert(message.sender);
    if (report.content < std::max(epoch_, 1) || report.content > epoch_ + 1 || peer.contents.contains(report.content)) return;
    Content& content = peer.contents[report.content];
    if (!report.silent) content = message, content->epochs.reset();
  }

  /// Whether every neighbour's message of this epoch is here. A neighbour more than one epoch
  /// ahead did not wait for this robot's messages: this robot stops waiting for its.
  bool holds_the_neighbours_epoch() {
    std::erase_if(neighbours_, [&](int robot) { return peers_.at(robot).epoch > epoch_ + 1; });
    return std::ranges::all_of(neighbours_, [&](int robot) { return peers_.at(robot).contents.contains(epoch_); });
  }

  /// The next lossless round, on the neighbours' messages of this epoch.
  void advance() {
    if (epoch_ > 0)
      for (const int robot : neighbours_)  // increasing, as the lossless radio delivers them
        if (const Content& content = peers_.at(robot).contents.at(epoch_)) lossless_->receive(*content);
    own_[++epoch_] = {lossless_->outbox()};
    own_.erase(own_.begin(), own_.lower_bound(epoch_ - 1));
    for (auto& peer : peers_) peer.second.contents.erase(peer.second.contents.begin(), peer.second.contents.lower_bound(epoch_));
    evaluations_ = lossless_->evaluations();
    if (lossless_->timed_out()) time_out();
    else if (lossless_->decided()) decide(lossless_->decision());
  }

  /// The earliest epoch whose message of this robot a robot it hears may lack (the previous
  /// one first: a neighbour behind waits for it), or 0. A report is made before the round's
  /// deliveries, so right after a send of the previous epoch's message only a report made after
  /// it asks for it again (otherwise, on a good link, every epoch would cost a round more); the
  /// current one goes out until every report holds it.
  int content_to_send() const {
    const std::size_t self = static_cast<std::size_t>(view_.robot);
    const auto lacking = [&](int content, int reported_after) {
      return std::ranges::any_of(peers_, [&](const auto& heard) {
        const Peer& peer = heard.second;  // one two epochs behind does not wait for this robot
        return peer.reported > reported_after && peer.epoch >= epoch_ - 1 &&
               (peer.epoch < content || (peer.epoch == content && !peer.holds[self]));
      });
    };
    if (const int sent = epoch_ > 1 ? own_.at(epoch_ - 1).last_sent : 0; epoch_ > 1 && lacking(epoch_ - 1, round_ - sent > 1 ? 0 : sent))
      return epoch_ - 1;
    return lacking(epoch_, 0) ? epoch_ : 0;
  }

  std::unique_ptr<Protocol> lossless_;
  int epoch_ = 0;                       ///< the lossless rounds run so far
  std::map<int, Own> own_;              ///< this robot's messages of this epoch and the one before
  std::map<int, Peer> peers_;           ///< by the robots heard
  std::set<int> neighbours_;            ///< the robots waited for
};

}  // namespace

std::unique_ptr<Protocol> make_synchronized(std::unique_ptr<Protocol> lossless, RobotView view,
                                            const RobotPlannerSettings& settings) {
  return std::make_unique<Synchronized>(std::move(lossless), std::move(view), settings);
}

}  // namespace mrtt::detail
