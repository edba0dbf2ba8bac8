#include "mrtt/decentralized/message.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "mrtt/error.hpp"
#include "wire_format.hpp"

namespace mrtt {

namespace {

using detail::Reader;
using detail::Writer;

/// Version 1 is the base encoding; each optional part adds its flag: 1 an epoch report (the
/// lossy radio's auction), 2 each state's p_D after its fov. A message without them is written
/// as version 1, byte for byte as before they existed.
constexpr std::int32_t base_version = 1, epochs_flag = 1, detection_flag = 2, newest_version = 4;

bool carries_detection(const Message& message) {
  return std::any_of(message.states.begin(), message.states.end(),
                     [](const RobotState& state) { return !state.region.detection.certain(); });
}
constexpr int largest_team = 1 << 16;  // keeps team_size × bids from overflowing the size checks

/// The place of field `field` of element k of `list`, as a callable for Writer and Reader.
auto in_list(const char* list, std::size_t k, const char* field) {
  return [=] { return "message." + std::string(list) + "[" + std::to_string(k) + "]" + field; };
}

void write_bits(Writer& out, const std::vector<bool>& bits) {
  out.int32(static_cast<std::int32_t>(bits.size()));
  for (std::size_t first = 0; first < bits.size(); first += 8) {
    std::uint8_t byte = 0;
    for (std::size_t k = first; k < std::min(first + 8, bits.size()); ++k)
      if (bits[k]) byte |= static_cast<std::uint8_t>(1u << (k - first));
    out.byte(byte);
  }
}

/// `name`_count, then its bits (`name`: "message.heard", ...).
std::vector<bool> read_bits(Reader& in, const std::string& name) {
  const std::int32_t count = in.int32(name + "_count");
  if (count < 0 || static_cast<std::size_t>(count) > 8 * in.remaining())
    throw InvalidInput(name + "_count", "bit count " + std::to_string(count) + " does not fit in the bytes left");
  std::vector<bool> bits(static_cast<std::size_t>(count));
  for (std::size_t first = 0; first < bits.size(); first += 8) {
    const std::uint8_t byte = in.byte(name);
    const std::size_t used = std::min<std::size_t>(8, bits.size() - first);
    if (used < 8 && (byte >> used) != 0) throw InvalidInput(name, "bits set past " + name.substr(name.rfind('.') + 1) + "_count");
    for (std::size_t k = 0; k < used; ++k) bits[first + k] = (byte >> k) & 1u;
  }
  return bits;
}

}  // namespace

std::vector<std::uint8_t> encode(const Message& message) {
  Writer out;
  const bool detection = carries_detection(message);
  out.int32(base_version + (message.epochs ? epochs_flag : 0) + (detection ? detection_flag : 0));
  out.int32(message.sender);
  out.int32(message.phase);
  out.int32(message.team_size);
  write_bits(out, message.heard);
  out.int32(static_cast<std::int32_t>(message.states.size()));
  for (const RobotState& state : message.states) {
    out.int32(state.robot);
    out.int32(state.hops);
    out.float64(state.pose.x), out.float64(state.pose.y), out.float64(state.pose.theta);
    out.int32(static_cast<std::int32_t>(state.sensor));
    out.float64(state.region.max_range), out.float64(state.region.fov);
    if (detection) {
      const double edge = state.region.detection.edge_probability;
      out.float64(state.region.detection.probability), out.float64(std::isnan(edge) ? 0.0 : edge);
    }
    out.int32(static_cast<std::int32_t>(state.actions.size()));
    for (const Action& action : state.actions) out.float64(action.v), out.float64(action.omega);
  }
  out.int32(static_cast<std::int32_t>(message.bids.size()));
  for (std::size_t k = 0; k < message.bids.size(); ++k) {
    const Bid& bid = message.bids[k];
    if (bid.team.size() != static_cast<std::size_t>(message.team_size) || bid.actions.size() != bid.team.size())
      throw InvalidInput(in_list("bids", k, ".team")(), "not team_size = " + std::to_string(message.team_size) +
                                                          " robots with one action each");
    out.int32(static_cast<std::int32_t>(bid.kind));
    out.int32(bid.key), out.int32(bid.target), out.int32(bid.hops), out.int32(bid.stamp);
    for (int robot : bid.team) out.int32(robot);
    for (int action : bid.actions) out.int32(action);
    out.float64(bid.quality);
  }
  if (const std::optional<EpochReport>& epochs = message.epochs) {
    out.int32(epochs->epoch), out.int32(epochs->content), out.int32(epochs->silent ? 1 : 0);
    write_bits(out, epochs->holds);
  }
  return out.take();
}

Message decode(std::span<const std::uint8_t> bytes) {
  Reader in(bytes);
  Message message;
  const std::int32_t version = in.int32("message.version");
  if (version < base_version || version > newest_version)
    throw InvalidInput("message.version", "unknown encoding version " + std::to_string(version));
  const bool detection = (version - base_version) & detection_flag, epochs = (version - base_version) & epochs_flag;
  message.sender = in.int32("message.sender");
  message.phase = in.int32("message.phase");
  message.team_size = in.int32("message.team_size");
  if (message.team_size < 1 || message.team_size > largest_team)
    throw InvalidInput("message.team_size", "team size " + std::to_string(message.team_size) + " is not in [1, " +
                                                std::to_string(largest_team) + "]");
  message.heard = read_bits(in, "message.heard");
  constexpr std::size_t action_bytes = 16;
  const std::size_t state_bytes = 4 + 4 + 3 * 8 + 4 + (detection ? 4 : 2) * 8 + 4;
  message.states.resize(static_cast<std::size_t>(in.count("message.state_count", state_bytes)));
  for (std::size_t k = 0; k < message.states.size(); ++k) {
    RobotState& state = message.states[k];
    state.robot = in.int32(in_list("states", k, ".robot"));
    state.hops = in.int32(in_list("states", k, ".hops"));
    state.pose.x = in.float64(in_list("states", k, ".pose.x"));
    state.pose.y = in.float64(in_list("states", k, ".pose.y"));
    state.pose.theta = in.float64(in_list("states", k, ".pose.theta"));
    const std::int32_t sensor = in.int32(in_list("states", k, ".sensor"));
    if (sensor < 0 || sensor > static_cast<std::int32_t>(SensorKind::range_bearing))
      throw InvalidInput(in_list("states", k, ".sensor")(), "unknown sensor " + std::to_string(sensor));
    state.sensor = static_cast<SensorKind>(sensor);
    state.region.max_range = in.float64(in_list("states", k, ".max_range"), true);
    state.region.fov = in.float64(in_list("states", k, ".fov"));
    if (detection) {
      state.region.detection.probability = in.float64(in_list("states", k, ".detection_probability"));
      const double edge = in.float64(in_list("states", k, ".p_edge"));
      // +0 is none (p_D without an edge value); −0, like any other number, reads back as written.
      state.region.detection.edge_probability =
          edge == 0.0 && !std::signbit(edge) ? std::numeric_limits<double>::quiet_NaN() : edge;
    }
    state.actions.resize(static_cast<std::size_t>(in.count(in_list("states", k, ".action_count"), action_bytes)));
    for (std::size_t a = 0; a < state.actions.size(); ++a) {
      const auto field = [&](const char* name) {
        return [&, name] { return in_list("states", k, ".actions[")() + std::to_string(a) + "]." + name; };
      };
      state.actions[a].v = in.float64(field("v"));
      state.actions[a].omega = in.float64(field("omega"));
    }
  }
  const std::size_t n = static_cast<std::size_t>(message.team_size), bid_bytes = 5 * 4 + 2 * 4 * n + 8;
  message.bids.resize(static_cast<std::size_t>(in.count("message.bid_count", bid_bytes)));
  for (std::size_t k = 0; k < message.bids.size(); ++k) {
    Bid& bid = message.bids[k];
    const std::int32_t kind = in.int32(in_list("bids", k, ".kind"));
    if (kind < 0 || kind > static_cast<std::int32_t>(BidKind::taken))
      throw InvalidInput(in_list("bids", k, ".kind")(), "unknown bid kind " + std::to_string(kind));
    bid.kind = static_cast<BidKind>(kind);
    bid.key = in.int32(in_list("bids", k, ".key"));
    bid.target = in.int32(in_list("bids", k, ".target"));
    bid.hops = in.int32(in_list("bids", k, ".hops"));
    bid.stamp = in.int32(in_list("bids", k, ".stamp"));
    bid.team.resize(n), bid.actions.resize(n);
    for (int& robot : bid.team) robot = in.int32(in_list("bids", k, ".team"));
    for (int& action : bid.actions) action = in.int32(in_list("bids", k, ".actions"));
    bid.quality = in.float64(in_list("bids", k, ".quality"));
  }
  if (epochs) {
    EpochReport& epochs = message.epochs.emplace();
    epochs.epoch = in.int32("message.epochs.epoch");
    epochs.content = in.int32("message.epochs.content");
    const std::int32_t silent = in.int32("message.epochs.silent");
    if (silent != 0 && silent != 1) throw InvalidInput("message.epochs.silent", std::to_string(silent) + " is not 0 or 1");
    epochs.silent = silent == 1;
    epochs.holds = read_bits(in, "message.epochs.holds");
  }
  if (in.remaining() != 0) throw InvalidInput("message", std::to_string(in.remaining()) + " bytes past the end");
  // One encoding per message: the p_D flag only when some state detects with p_D < 1.
  if (detection && !carries_detection(message))
    throw InvalidInput("message.version", "version " + std::to_string(version) + " carries p_D, but every state's is 1");
  return message;
}

}  // namespace mrtt
