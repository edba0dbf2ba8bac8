#include "mrtt/decentralized/message.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <random>

#include "mrtt/error.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

Message random_message(std::mt19937_64& rng) {
  const auto integer = [&](int low, int high) { return std::uniform_int_distribution<int>(low, high)(rng); };
  const auto number = [&] { return std::uniform_real_distribution<double>(-1e3, 1e3)(rng); };
  Message message{.sender = integer(0, 300), .phase = integer(0, 50), .team_size = integer(1, 4)};
  message.heard.resize(static_cast<std::size_t>(integer(0, 70)));
  for (std::size_t k = 0; k < message.heard.size(); ++k) message.heard[k] = integer(0, 1) == 1;
  for (int k = integer(0, 5); k-- > 0;) {
    RobotState state{.robot = integer(0, 300), .hops = integer(0, 9), .pose = {number(), number(), number()},
                     .sensor = static_cast<SensorKind>(integer(0, 2))};
    state.region = {integer(0, 1) ? std::numeric_limits<double>::infinity() : 1 + integer(0, 30), 0.5 + integer(0, 5)};
    if (integer(0, 3) == 0)  // p_D < 1: the message carries it (version 3, or 4 with epochs)
      state.region.detection = {0.05 * integer(1, 19), integer(0, 1) ? std::nan("") : 0.05 * integer(1, 20)};
    for (int a = integer(0, 9); a-- > 0;) state.actions.push_back({number(), number()});
    message.states.push_back(state);
  }
  for (int k = integer(0, 8); k-- > 0;) {
    Bid bid{.kind = static_cast<BidKind>(integer(0, 5)), .key = integer(0, 40), .target = integer(0, 40),
            .hops = integer(0, 9), .stamp = integer(0, 500), .quality = number()};
    for (int m = 0; m < message.team_size; ++m) bid.team.push_back(integer(0, 300)), bid.actions.push_back(integer(0, 8));
    message.bids.push_back(bid);
  }
  if (integer(0, 1)) {
    message.epochs = EpochReport{.epoch = integer(1, 500), .content = integer(0, 500), .silent = integer(0, 1) == 1};
    for (int k = integer(0, 70); k-- > 0;) message.epochs->holds.push_back(integer(0, 1) == 1);
  }
  return message;
}

void expect_equal(const Message& a, const Message& b) {
  EXPECT_EQ(a.sender, b.sender);
  EXPECT_EQ(a.phase, b.phase);
  EXPECT_EQ(a.team_size, b.team_size);
  EXPECT_EQ(a.heard, b.heard);
  ASSERT_EQ(a.states.size(), b.states.size());
  for (std::size_t k = 0; k < a.states.size(); ++k) {
    const RobotState &s = a.states[k], &t = b.states[k];
    EXPECT_EQ(s.robot, t.robot);
    EXPECT_EQ(s.hops, t.hops);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(s.pose.theta), std::bit_cast<std::uint64_t>(t.pose.theta));
    EXPECT_EQ(s.pose.x, t.pose.x);
    EXPECT_EQ(s.pose.y, t.pose.y);
    EXPECT_EQ(s.sensor, t.sensor);
    EXPECT_EQ(s.region.max_range, t.region.max_range);
    EXPECT_EQ(s.region.fov, t.region.fov);
    EXPECT_EQ(s.region.detection.probability, t.region.detection.probability);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(s.region.detection.edge_probability),
              std::bit_cast<std::uint64_t>(t.region.detection.edge_probability));
    ASSERT_EQ(s.actions.size(), t.actions.size());
    for (std::size_t a_ = 0; a_ < s.actions.size(); ++a_)
      EXPECT_TRUE(s.actions[a_].v == t.actions[a_].v && s.actions[a_].omega == t.actions[a_].omega);
  }
  ASSERT_EQ(a.bids.size(), b.bids.size());
  for (std::size_t k = 0; k < a.bids.size(); ++k) {
    const Bid &s = a.bids[k], &t = b.bids[k];
    EXPECT_TRUE(s.kind == t.kind && s.key == t.key && s.target == t.target && s.hops == t.hops && s.stamp == t.stamp);
    EXPECT_EQ(s.team, t.team);
    EXPECT_EQ(s.actions, t.actions);
    EXPECT_EQ(s.quality, t.quality);
  }
  ASSERT_EQ(a.epochs.has_value(), b.epochs.has_value());
  if (a.epochs) {
    EXPECT_TRUE(a.epochs->epoch == b.epochs->epoch && a.epochs->content == b.epochs->content &&
                a.epochs->silent == b.epochs->silent && a.epochs->holds == b.epochs->holds);
  }
}

/// Whether some state's p_D is below 1: then the message's version has its p_D flag (+2), each state 16 bytes longer.
bool carries_detection(const Message& m) {
  return std::ranges::any_of(m.states, [](const RobotState& s) { return !s.region.detection.certain(); });
}

/// The byte count the header of message.hpp documents.
std::size_t documented_size(const Message& m) {
  std::size_t bytes = 5 * 4 + (m.heard.size() + 7) / 8 + 4 + 4;
  const std::size_t detection = carries_detection(m) ? 2 * 8 : 0;
  for (const RobotState& s : m.states) bytes += 4 + 4 + 3 * 8 + 4 + 2 * 8 + detection + 4 + 16 * s.actions.size();
  bytes += m.bids.size() * (5 * 4 + 2 * 4 * static_cast<std::size_t>(m.team_size) + 8);
  return m.epochs ? bytes + 4 * 4 + (m.epochs->holds.size() + 7) / 8 : bytes;
}

TEST(Message, RandomMessagesRoundTripInTheDocumentedSize) {
  std::mt19937_64 rng(160);
  for (int trial = 0; trial < 500; ++trial) {
    const Message message = random_message(rng);
    const std::vector<std::uint8_t> bytes = encode(message);
    EXPECT_EQ(bytes.size(), documented_size(message));
    EXPECT_EQ(bytes[0], 1 + (message.epochs ? 1 : 0) + (carries_detection(message) ? 2 : 0)) << "the version";
    expect_equal(decode(bytes), message);
  }
}

TEST(Message, LittleEndianInt32AndFloat64) {
  Message message{.sender = 0x01020304, .team_size = 1};
  message.bids.push_back({.kind = BidKind::claim, .team = {7}, .actions = {2}, .quality = 1.0});
  const std::vector<std::uint8_t> bytes = encode(message);
  EXPECT_EQ((std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + 8)),
            (std::vector<std::uint8_t>{1, 0, 0, 0, 4, 3, 2, 1}));  // version 1, then the sender
  EXPECT_EQ((std::vector<std::uint8_t>(bytes.end() - 8, bytes.end())),
            (std::vector<std::uint8_t>{0, 0, 0, 0, 0, 0, 0xf0, 0x3f}));  // quality 1.0
}

TEST(Message, EveryTruncationIsRefusedByName) {
  std::mt19937_64 rng(161);
  for (int trial = 0; trial < 50; ++trial) {
    const std::vector<std::uint8_t> bytes = encode(random_message(rng));
    for (std::size_t length = 0; length < bytes.size(); ++length) {
      try {
        (void)decode(std::span(bytes.data(), length));
        ADD_FAILURE() << "a message cut to " << length << " of " << bytes.size() << " bytes decoded";
      } catch (const InvalidInput& error) {
        EXPECT_EQ(error.where().rfind("message", 0), 0u) << error.what();
      }
    }
  }
}

TEST(Message, CorruptedBytesDecodeOrRaiseAndNeverCrash) {
  std::mt19937_64 rng(162);
  int refused = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<std::uint8_t> bytes = encode(random_message(rng));
    for (int flips = 1 + trial % 3; flips-- > 0;)
      bytes[std::uniform_int_distribution<std::size_t>(0, bytes.size() - 1)(rng)] ^=
          static_cast<std::uint8_t>(1u << std::uniform_int_distribution<int>(0, 7)(rng));
    try {
      EXPECT_EQ(encode(decode(bytes)), bytes);  // what decodes is canonical
    } catch (const InvalidInput&) {
      ++refused;
    }
  }
  EXPECT_GT(refused, 0);
}

TEST(Message, NamesWhatIsWrong) {
  Message message{.team_size = 1};
  message.bids.push_back({.kind = BidKind::accept, .team = {3}, .actions = {0}, .quality = 2.0});
  std::vector<std::uint8_t> bytes = encode(message);
  const auto refusal = [](const std::vector<std::uint8_t>& b) {
    return test::refusal_message([&] { (void)decode(b); });
  };
  std::vector<std::uint8_t> kind = bytes;
  kind[5 * 4 + 4 + 4] = 9;  // the first bid's kind
  EXPECT_EQ(refusal(kind), "message.bids[0].kind: unknown bid kind 9");
  kind[5 * 4 + 4 + 4] = 6;  // the kind after taken, the last
  EXPECT_EQ(refusal(kind), "message.bids[0].kind: unknown bid kind 6");
  std::vector<std::uint8_t> nan = bytes;
  nan[nan.size() - 1] = 0x7f, nan[nan.size() - 2] = 0xf8;
  EXPECT_EQ(refusal(nan), "message.bids[0].quality: not a finite number");
  std::vector<std::uint8_t> longer = bytes;
  longer.push_back(0);
  EXPECT_EQ(refusal(longer), "message: 1 bytes past the end");
  std::vector<std::uint8_t> version = bytes;
  version[0] = 5;  // 1 to 4 are known: the base, + 1 with an epoch report, + 2 with p_D
  EXPECT_EQ(refusal(version), "message.version: unknown encoding version 5");
  version[0] = 0;
  EXPECT_EQ(refusal(version), "message.version: unknown encoding version 0");
  version[0] = 3;  // the p_D flag on a message with no state below p_D 1: not its one encoding
  EXPECT_EQ(refusal(version), "message.version: version 3 carries p_D, but every state's is 1");
  version[0] = 2;  // a version-1 body without the epoch report that version 2 adds
  EXPECT_EQ(refusal(version), "message.epochs.epoch: truncated");
  message.epochs = EpochReport{.epoch = 4, .content = 3, .silent = true, .holds = {true, false, true}};
  std::vector<std::uint8_t> report = encode(message);
  ASSERT_EQ(report.size(), bytes.size() + 4 * 4 + 1);
  EXPECT_EQ(report[0], 2);
  report[report.size() - 1 - 4 - 4] = 2;  // silent
  EXPECT_EQ(refusal(report), "message.epochs.silent: 2 is not 0 or 1");
  report[report.size() - 1 - 4 - 4] = 1;
  report.back() = 0x0d;  // bit 3 of three
  EXPECT_EQ(refusal(report), "message.epochs.holds: bits set past holds_count");
  Message wrong_team{.team_size = 2};
  wrong_team.bids.push_back({.team = {1}, .actions = {0}});
  EXPECT_THROW((void)encode(wrong_team), InvalidInput);
}

}  // namespace
}  // namespace mrtt
