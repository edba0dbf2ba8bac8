// The planning envelope: its encoding round trips, its decoder names the first wrong field, and
// the digest of a track list is the FNV-1a of the documented bytes and sees every field.

#include "mrtt/tracking/planning_envelope.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <functional>

#include "test_support.hpp"

namespace mrtt {
namespace {

using Bytes = std::vector<std::uint8_t>;

Track some_track(int id) {
  Track track;
  track.id = id;
  track.status = TrackStatus::confirmed;
  track.hits = 4, track.misses = 1, track.age = 7, track.birth_time = 0.5;
  track.estimate.mean = Eigen::Vector2d(1.25, -3.5);
  track.estimate.covariance << 0.5, 0.125, 0.125, 0.75;
  return track;
}

/// The digest written out from the documentation, byte by byte.
std::uint64_t fnv1a_of_documented_bytes(const std::vector<Track>& tracks) {
  Bytes bytes;
  const auto put = [&](std::uint64_t value, int size) {
    for (int k = 0; k < size; ++k) bytes.push_back(static_cast<std::uint8_t>(value >> (8 * k)));
  };
  put(static_cast<std::uint32_t>(tracks.size()), 4);
  for (const Track& t : tracks) {
    for (const int v : {t.id, static_cast<int>(t.status), t.hits, t.misses, t.age}) put(static_cast<std::uint32_t>(v), 4);
    for (const double v : {t.estimate.mean.x(), t.estimate.mean.y(), t.estimate.covariance(0, 0), t.estimate.covariance(0, 1),
                           t.estimate.covariance(1, 0), t.estimate.covariance(1, 1)})
      put(std::bit_cast<std::uint64_t>(v), 8);
  }
  std::uint64_t hash = 0xcbf29ce484222325ull;
  for (const std::uint8_t b : bytes) hash = (hash ^ b) * 0x100000001b3ull;
  return hash;
}

TEST(PlanningEnvelope, TheDigestIsTheDocumentedHashAndSeesEveryField) {
  const std::vector<Track> tracks{some_track(0), some_track(3)};
  EXPECT_EQ(track_digest(tracks), fnv1a_of_documented_bytes(tracks));
  EXPECT_EQ(track_digest({}), fnv1a_of_documented_bytes({}));
  EXPECT_EQ(track_digest(tracks), track_digest(std::vector<Track>(tracks))) << "a function of the tracks alone";
  const std::vector<std::function<void(Track&)>> changes{
      [](Track& t) { t.id = 1; },
      [](Track& t) { t.status = TrackStatus::tentative; },
      [](Track& t) { ++t.hits; },
      [](Track& t) { ++t.misses; },
      [](Track& t) { ++t.age; },
      [](Track& t) { t.estimate.mean.x() = std::nextafter(t.estimate.mean.x(), 2.0); },
      [](Track& t) { t.estimate.mean.y() = std::nextafter(t.estimate.mean.y(), 0.0); },
      [](Track& t) { t.estimate.covariance(0, 0) += 1e-12; },
      [](Track& t) { t.estimate.covariance(0, 1) += 1e-12; },
      [](Track& t) { t.estimate.covariance(1, 0) += 1e-12; },
      [](Track& t) { t.estimate.covariance(1, 1) += 1e-12; },
  };
  for (std::size_t c = 0; c < changes.size(); ++c) {
    std::vector<Track> changed = tracks;
    changes[c](changed[1]);
    EXPECT_NE(track_digest(changed), track_digest(tracks)) << "change " << c;
  }
  std::vector<Track> born = tracks;
  born[1].birth_time = 9.0;
  EXPECT_EQ(track_digest(born), track_digest(tracks)) << "the birth time is not part of the belief's digest";
  EXPECT_NE(track_digest(std::vector<Track>{tracks[1], tracks[0]}), track_digest(tracks)) << "the order counts";
  EXPECT_NE(track_digest(std::vector<Track>{tracks[0]}), track_digest(tracks));
}

Message some_message() {
  Message message;
  message.sender = 2, message.phase = 1, message.team_size = 1;
  message.heard = {true, false, true};
  return message;
}

TEST(PlanningEnvelope, RoundTripsAndItsDecoderNamesTheWrongField) {
  const PlanningEnvelope envelope{0x0123456789abcdefull, 2, some_message()};
  const Bytes bytes = encode(envelope);
  const Bytes message = encode(envelope.message);
  ASSERT_EQ(bytes.size(), 12 + message.size());
  EXPECT_EQ(bytes[0], 0xef) << "little-endian";
  EXPECT_EQ(bytes[8], 2);
  EXPECT_TRUE(std::equal(message.begin(), message.end(), bytes.begin() + 12)) << "the planner message's own encoding";
  const PlanningEnvelope back = decode_envelope(bytes);
  EXPECT_EQ(back.digest, envelope.digest);
  EXPECT_EQ(back.phase, 2);
  EXPECT_EQ(encode(back.message), message);

  const auto where = [](const Bytes& b) { return test::where_refused([&] { decode_envelope(b); }); };
  EXPECT_EQ(where(Bytes(bytes.begin(), bytes.begin() + 7)), "envelope.digest") << "truncated";
  EXPECT_EQ(where(Bytes(bytes.begin(), bytes.begin() + 10)), "envelope.phase") << "truncated";
  for (const std::uint8_t phase : {0, 3, 255}) {
    Bytes wrong = bytes;
    wrong[8] = phase;
    EXPECT_EQ(where(wrong), "envelope.phase") << int{phase};
  }
  EXPECT_EQ(where(Bytes(bytes.begin(), bytes.begin() + 12)).rfind("message", 0), 0u) << "no message";
  Bytes longer = bytes;
  longer.push_back(0);
  EXPECT_EQ(where(longer).rfind("message", 0), 0u) << "a byte past the message";
  EXPECT_EQ(test::where_refused([&] { encode(PlanningEnvelope{1, 3, some_message()}); }), "envelope.phase");
}

}  // namespace
}  // namespace mrtt
