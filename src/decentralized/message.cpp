#include "mrtt/decentralized/message.hpp"

#include <bit>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>

#include "mrtt/error.hpp"

namespace mrtt {

namespace {

constexpr int format_version = 2;
constexpr int largest_team = 1 << 16;  // keeps team_size × bids from overflowing the size checks

/// Where a field sits, e.g. "message.bids[3].kind". Decoding names every field it reads, so the
/// name is only spelled out for an error: a string per field read cost a tenth of a planner's time.
template <class Where>
std::string spelled(const Where& where) {
  if constexpr (std::is_invocable_v<const Where&>) return where();
  else return std::string(where);
}

class Writer {
 public:
  /// An index or count, which the encoding holds as an unsigned LEB128 varint.
  template <class Where>
  void index(int value, const Where& where) {
    if (value < 0) throw InvalidInput(spelled(where), std::to_string(value) + " is negative");
    auto rest = static_cast<std::uint32_t>(value);
    for (; rest >= 0x80; rest >>= 7) bytes_.push_back(static_cast<std::uint8_t>(rest | 0x80));
    bytes_.push_back(static_cast<std::uint8_t>(rest));
  }
  void float64(double value) {
    const auto bits = std::bit_cast<std::uint64_t>(value);
    for (int k = 0; k < 8; ++k) bytes_.push_back(static_cast<std::uint8_t>(bits >> (8 * k)));
  }
  void byte(std::uint8_t value) { bytes_.push_back(value); }
  std::vector<std::uint8_t> take() { return std::move(bytes_); }

 private:
  std::vector<std::uint8_t> bytes_;
};

class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}

  template <class Where>
  int index(const Where& where) {
    std::uint32_t value = 0;
    for (int shift = 0;; shift += 7) {
      const std::uint8_t part = byte(where);
      if (shift == 28 && part > 0x07) throw InvalidInput(spelled(where), "more than 2³¹ − 1");
      value |= static_cast<std::uint32_t>(part & 0x7f) << shift;
      if (!(part & 0x80)) {
        if (part == 0 && shift > 0) throw InvalidInput(spelled(where), "not the shortest varint");
        return static_cast<int>(value);
      }
    }
  }
  template <class Where>
  double float64(const Where& where, bool may_be_infinite = false) {
    if (remaining() < 8) throw InvalidInput(spelled(where), "truncated");
    std::uint64_t bits = 0;
    for (int k = 0; k < 8; ++k) bits |= std::uint64_t{bytes_[at_ + static_cast<std::size_t>(k)]} << (8 * k);
    at_ += 8;
    const double value = std::bit_cast<double>(bits);
    if (!std::isfinite(value) && !(may_be_infinite && value == std::numeric_limits<double>::infinity()))
      throw InvalidInput(spelled(where), may_be_infinite ? "not a finite number or +inf" : "not a finite number");
    return value;
  }
  template <class Where>
  std::uint8_t byte(const Where& where) {
    if (remaining() < 1) throw InvalidInput(spelled(where), "truncated");
    return bytes_[at_++];
  }
  /// A count of items of at least `item_bytes` each that the bytes left can hold.
  template <class Where>
  int count(const Where& where, std::size_t item_bytes) {
    const int value = index(where);
    if (static_cast<std::size_t>(value) > remaining() / item_bytes)
      throw InvalidInput(spelled(where), std::to_string(value) + " items do not fit in the " + std::to_string(remaining()) +
                                             " bytes left");
    return value;
  }
  std::size_t remaining() const { return bytes_.size() - at_; }

 private:
  std::span<const std::uint8_t> bytes_;
  std::size_t at_ = 0;
};

/// The place of field `field` of element k of `list`, as a callable for Writer and Reader.
auto in_list(const char* list, std::size_t k, const char* field) {
  return [=] { return "message." + std::string(list) + "[" + std::to_string(k) + "]" + field; };
}

}  // namespace

std::vector<std::uint8_t> encode(const Message& message) {
  Writer out;
  out.index(format_version, "message.version");
  out.index(message.sender, "message.sender");
  out.index(message.phase, "message.phase");
  out.index(message.team_size, "message.team_size");
  out.index(static_cast<int>(message.heard.size()), "message.heard");
  for (std::size_t first = 0; first < message.heard.size(); first += 8) {
    std::uint8_t bits = 0;
    for (std::size_t k = first; k < std::min(first + 8, message.heard.size()); ++k)
      if (message.heard[k]) bits |= static_cast<std::uint8_t>(1u << (k - first));
    out.byte(bits);
  }
  out.index(static_cast<int>(message.states.size()), "message.states");
  for (std::size_t k = 0; k < message.states.size(); ++k) {
    const RobotState& state = message.states[k];
    out.index(state.robot, in_list("states", k, ".robot"));
    out.index(state.hops, in_list("states", k, ".hops"));
    out.float64(state.pose.x), out.float64(state.pose.y), out.float64(state.pose.theta);
    out.index(static_cast<int>(state.sensor), in_list("states", k, ".sensor"));
    out.float64(state.region.max_range), out.float64(state.region.fov);
    out.index(static_cast<int>(state.actions.size()), in_list("states", k, ".actions"));
    for (const Action& action : state.actions) out.float64(action.v), out.float64(action.omega);
  }
  out.index(static_cast<int>(message.bids.size()), "message.bids");
  for (std::size_t k = 0; k < message.bids.size(); ++k) {
    const Bid& bid = message.bids[k];
    if (bid.team.size() != static_cast<std::size_t>(message.team_size) || bid.actions.size() != bid.team.size())
      throw InvalidInput(in_list("bids", k, ".team")(), "not team_size = " + std::to_string(message.team_size) +
                                                            " robots with one action each");
    out.index(static_cast<int>(bid.kind), in_list("bids", k, ".kind"));
    out.index(bid.key, in_list("bids", k, ".key"));
    out.index(bid.target, in_list("bids", k, ".target"));
    out.index(bid.hops, in_list("bids", k, ".hops"));
    out.index(bid.stamp, in_list("bids", k, ".stamp"));
    for (int robot : bid.team) out.index(robot, in_list("bids", k, ".team"));
    for (int action : bid.actions) out.index(action, in_list("bids", k, ".actions"));
    out.float64(bid.quality);
  }
  return out.take();
}

Message decode(std::span<const std::uint8_t> bytes) {
  Reader in(bytes);
  Message message;
  if (const int version = in.index("message.version"); version != format_version)
    throw InvalidInput("message.version", "unknown encoding version " + std::to_string(version));
  message.sender = in.index("message.sender");
  message.phase = in.index("message.phase");
  message.team_size = in.index("message.team_size");
  if (message.team_size < 1 || message.team_size > largest_team)
    throw InvalidInput("message.team_size", "team size " + std::to_string(message.team_size) + " is not in [1, " +
                                                std::to_string(largest_team) + "]");
  const int heard = in.index("message.heard_count");
  if (static_cast<std::size_t>(heard) > 8 * in.remaining())
    throw InvalidInput("message.heard_count", "bit count " + std::to_string(heard) + " does not fit in the bytes left");
  message.heard.resize(static_cast<std::size_t>(heard));
  for (std::size_t first = 0; first < message.heard.size(); first += 8) {
    const std::uint8_t bits = in.byte("message.heard");
    const std::size_t used = std::min<std::size_t>(8, message.heard.size() - first);
    if (used < 8 && (bits >> used) != 0) throw InvalidInput("message.heard", "bits set past heard_count");
    for (std::size_t k = 0; k < used; ++k) message.heard[first + k] = (bits >> k) & 1u;
  }
  constexpr std::size_t state_bytes = 1 + 1 + 3 * 8 + 1 + 2 * 8 + 1, action_bytes = 16;  // the least they take
  message.states.resize(static_cast<std::size_t>(in.count("message.state_count", state_bytes)));
  for (std::size_t k = 0; k < message.states.size(); ++k) {
    RobotState& state = message.states[k];
    state.robot = in.index(in_list("states", k, ".robot"));
    state.hops = in.index(in_list("states", k, ".hops"));
    state.pose.x = in.float64(in_list("states", k, ".pose.x"));
    state.pose.y = in.float64(in_list("states", k, ".pose.y"));
    state.pose.theta = in.float64(in_list("states", k, ".pose.theta"));
    const int sensor = in.index(in_list("states", k, ".sensor"));
    if (sensor > static_cast<int>(SensorKind::range_bearing))
      throw InvalidInput(in_list("states", k, ".sensor")(), "unknown sensor " + std::to_string(sensor));
    state.sensor = static_cast<SensorKind>(sensor);
    state.region.max_range = in.float64(in_list("states", k, ".max_range"), true);
    state.region.fov = in.float64(in_list("states", k, ".fov"));
    state.actions.resize(static_cast<std::size_t>(in.count(in_list("states", k, ".action_count"), action_bytes)));
    for (std::size_t a = 0; a < state.actions.size(); ++a) {
      const auto field = [&](const char* name) {
        return [&, name] { return in_list("states", k, ".actions[")() + std::to_string(a) + "]." + name; };
      };
      state.actions[a].v = in.float64(field("v"));
      state.actions[a].omega = in.float64(field("omega"));
    }
  }
  const std::size_t n = static_cast<std::size_t>(message.team_size), bid_bytes = 5 + 2 * n + 8;
  message.bids.resize(static_cast<std::size_t>(in.count("message.bid_count", bid_bytes)));
  for (std::size_t k = 0; k < message.bids.size(); ++k) {
    Bid& bid = message.bids[k];
    const int kind = in.index(in_list("bids", k, ".kind"));
    if (kind > static_cast<int>(BidKind::release))
      throw InvalidInput(in_list("bids", k, ".kind")(), "unknown bid kind " + std::to_string(kind));
    bid.kind = static_cast<BidKind>(kind);
    bid.key = in.index(in_list("bids", k, ".key"));
    bid.target = in.index(in_list("bids", k, ".target"));
    bid.hops = in.index(in_list("bids", k, ".hops"));
    bid.stamp = in.index(in_list("bids", k, ".stamp"));
    bid.team.resize(n), bid.actions.resize(n);
    for (int& robot : bid.team) robot = in.index(in_list("bids", k, ".team"));
    for (int& action : bid.actions) action = in.index(in_list("bids", k, ".actions"));
    bid.quality = in.float64(in_list("bids", k, ".quality"));
  }
  if (in.remaining() != 0) throw InvalidInput("message", std::to_string(in.remaining()) + " bytes past the end");
  return message;
}

}  // namespace mrtt
