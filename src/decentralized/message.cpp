#include "mrtt/decentralized/message.hpp"

#include <bit>
#include <cmath>
#include <limits>
#include <string>

#include "mrtt/error.hpp"

namespace mrtt {

namespace {

constexpr std::int32_t format_version = 1;
constexpr int largest_team = 1 << 16;  // keeps team_size × bids from overflowing the size checks

class Writer {
 public:
  void int32(std::int32_t value) { raw(static_cast<std::uint32_t>(value)); }
  void float64(double value) { raw(std::bit_cast<std::uint64_t>(value)); }
  void byte(std::uint8_t value) { bytes_.push_back(value); }
  std::vector<std::uint8_t> take() { return std::move(bytes_); }

 private:
  template <class Unsigned>
  void raw(Unsigned value) {
    for (std::size_t k = 0; k < sizeof value; ++k) bytes_.push_back(static_cast<std::uint8_t>(value >> (8 * k)));
  }
  std::vector<std::uint8_t> bytes_;
};

class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}

  std::int32_t int32(const std::string& where) { return static_cast<std::int32_t>(raw<std::uint32_t>(where)); }
  double float64(const std::string& where, bool may_be_infinite = false) {
    const double value = std::bit_cast<double>(raw<std::uint64_t>(where));
    if (!std::isfinite(value) && !(may_be_infinite && value == std::numeric_limits<double>::infinity()))
      throw InvalidInput(where, may_be_infinite ? "not a finite number or +inf" : "not a finite number");
    return value;
  }
  std::uint8_t byte(const std::string& where) { return raw<std::uint8_t>(where); }
  /// A count of items of at least `item_bytes` each that the bytes left can hold.
  int count(const std::string& where, std::size_t item_bytes) {
    const std::int32_t value = int32(where);
    if (value < 0) throw InvalidInput(where, "negative count " + std::to_string(value));
    if (static_cast<std::size_t>(value) > remaining() / item_bytes)
      throw InvalidInput(where, std::to_string(value) + " items do not fit in the " + std::to_string(remaining()) +
                                    " bytes left");
    return value;
  }
  std::size_t remaining() const { return bytes_.size() - at_; }

 private:
  template <class Unsigned>
  Unsigned raw(const std::string& where) {
    if (remaining() < sizeof(Unsigned)) throw InvalidInput(where, "truncated");
    Unsigned value = 0;
    for (std::size_t k = 0; k < sizeof value; ++k) value |= static_cast<Unsigned>(Unsigned{bytes_[at_ + k]} << (8 * k));
    at_ += sizeof value;
    return value;
  }
  std::span<const std::uint8_t> bytes_;
  std::size_t at_ = 0;
};

std::string indexed(const std::string& list, std::size_t k) { return "message." + list + "[" + std::to_string(k) + "]"; }

}  // namespace

std::vector<std::uint8_t> encode(const Message& message) {
  Writer out;
  out.int32(format_version);
  out.int32(message.sender);
  out.int32(message.phase);
  out.int32(message.team_size);
  out.int32(static_cast<std::int32_t>(message.heard.size()));
  for (std::size_t first = 0; first < message.heard.size(); first += 8) {
    std::uint8_t bits = 0;
    for (std::size_t k = first; k < std::min(first + 8, message.heard.size()); ++k)
      if (message.heard[k]) bits |= static_cast<std::uint8_t>(1u << (k - first));
    out.byte(bits);
  }
  out.int32(static_cast<std::int32_t>(message.states.size()));
  for (const RobotState& state : message.states) {
    out.int32(state.robot);
    out.int32(state.hops);
    out.float64(state.pose.x), out.float64(state.pose.y), out.float64(state.pose.theta);
    out.int32(static_cast<std::int32_t>(state.sensor));
    out.float64(state.region.max_range), out.float64(state.region.fov);
    out.int32(static_cast<std::int32_t>(state.actions.size()));
    for (const Action& action : state.actions) out.float64(action.v), out.float64(action.omega);
  }
  out.int32(static_cast<std::int32_t>(message.bids.size()));
  for (std::size_t k = 0; k < message.bids.size(); ++k) {
    const Bid& bid = message.bids[k];
    if (bid.team.size() != static_cast<std::size_t>(message.team_size) || bid.actions.size() != bid.team.size())
      throw InvalidInput(indexed("bids", k) + ".team", "not team_size = " + std::to_string(message.team_size) +
                                                          " robots with one action each");
    out.int32(static_cast<std::int32_t>(bid.kind));
    out.int32(bid.key), out.int32(bid.target), out.int32(bid.hops), out.int32(bid.stamp);
    for (int robot : bid.team) out.int32(robot);
    for (int action : bid.actions) out.int32(action);
    out.float64(bid.quality);
  }
  return out.take();
}

Message decode(std::span<const std::uint8_t> bytes) {
  Reader in(bytes);
  Message message;
  if (const std::int32_t version = in.int32("message.version"); version != format_version)
    throw InvalidInput("message.version", "unknown encoding version " + std::to_string(version));
  message.sender = in.int32("message.sender");
  message.phase = in.int32("message.phase");
  message.team_size = in.int32("message.team_size");
  if (message.team_size < 1 || message.team_size > largest_team)
    throw InvalidInput("message.team_size", "team size " + std::to_string(message.team_size) + " is not in [1, " +
                                                std::to_string(largest_team) + "]");
  const std::int32_t heard = in.int32("message.heard_count");
  if (heard < 0 || static_cast<std::size_t>(heard) > 8 * in.remaining())
    throw InvalidInput("message.heard_count", "bit count " + std::to_string(heard) + " does not fit in the bytes left");
  message.heard.resize(static_cast<std::size_t>(heard));
  for (std::size_t first = 0; first < message.heard.size(); first += 8) {
    const std::uint8_t bits = in.byte("message.heard");
    const std::size_t used = std::min<std::size_t>(8, message.heard.size() - first);
    if (used < 8 && (bits >> used) != 0) throw InvalidInput("message.heard", "bits set past heard_count");
    for (std::size_t k = 0; k < used; ++k) message.heard[first + k] = (bits >> k) & 1u;
  }
  constexpr std::size_t state_bytes = 4 + 4 + 3 * 8 + 4 + 2 * 8 + 4, action_bytes = 16;
  message.states.resize(static_cast<std::size_t>(in.count("message.state_count", state_bytes)));
  for (std::size_t k = 0; k < message.states.size(); ++k) {
    const std::string where = indexed("states", k);
    RobotState& state = message.states[k];
    state.robot = in.int32(where + ".robot");
    state.hops = in.int32(where + ".hops");
    state.pose = {in.float64(where + ".pose.x"), in.float64(where + ".pose.y"), in.float64(where + ".pose.theta")};
    const std::int32_t sensor = in.int32(where + ".sensor");
    if (sensor < 0 || sensor > static_cast<std::int32_t>(SensorKind::range_bearing))
      throw InvalidInput(where + ".sensor", "unknown sensor " + std::to_string(sensor));
    state.sensor = static_cast<SensorKind>(sensor);
    state.region.max_range = in.float64(where + ".max_range", true);
    state.region.fov = in.float64(where + ".fov");
    state.actions.resize(static_cast<std::size_t>(in.count(where + ".action_count", action_bytes)));
    for (std::size_t a = 0; a < state.actions.size(); ++a) {
      const std::string action = where + ".actions[" + std::to_string(a) + "]";
      state.actions[a] = {in.float64(action + ".v"), in.float64(action + ".omega")};
    }
  }
  const std::size_t n = static_cast<std::size_t>(message.team_size), bid_bytes = 5 * 4 + 2 * 4 * n + 8;
  message.bids.resize(static_cast<std::size_t>(in.count("message.bid_count", bid_bytes)));
  for (std::size_t k = 0; k < message.bids.size(); ++k) {
    const std::string where = indexed("bids", k);
    Bid& bid = message.bids[k];
    const std::int32_t kind = in.int32(where + ".kind");
    if (kind < 0 || kind > static_cast<std::int32_t>(BidKind::release))
      throw InvalidInput(where + ".kind", "unknown bid kind " + std::to_string(kind));
    bid.kind = static_cast<BidKind>(kind);
    bid.key = in.int32(where + ".key");
    bid.target = in.int32(where + ".target");
    bid.hops = in.int32(where + ".hops");
    bid.stamp = in.int32(where + ".stamp");
    bid.team.resize(n), bid.actions.resize(n);
    for (int& robot : bid.team) robot = in.int32(where + ".team");
    for (int& action : bid.actions) action = in.int32(where + ".actions");
    bid.quality = in.float64(where + ".quality");
  }
  if (in.remaining() != 0) throw InvalidInput("message", std::to_string(in.remaining()) + " bytes past the end");
  return message;
}

}  // namespace mrtt
