#include "mrtt/tracking/measurement_broadcast.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <limits>

#include "mrtt/error.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

MeasurementBroadcast example() {
  MeasurementBroadcast broadcast{.sender = 3};
  TargetObservation range{.stamp = 1.5, .target = 2, .robot = 3, .observation = {SensorKind::range, {1.0, -2.0, 0.25}, {}}};
  range.observation.value.resize(1);
  range.observation.value << 4.5;
  TargetObservation both{.stamp = 1.5, .target = 0, .robot = 7, .observation = {SensorKind::range_bearing, {0.5, 0.5, -3.0}, {}}};
  both.observation.value.resize(2);
  both.observation.value << 2.0, -0.75;
  broadcast.observations = {{range, 0}, {both, 2}};
  return broadcast;
}

std::string where_decode_fails(const std::vector<std::uint8_t>& bytes) {
  return test::where_refused([&] { decode_broadcast(bytes); });
}

TEST(MeasurementBroadcast, RoundTripsAndCountsItsBytes) {
  const MeasurementBroadcast sent = example();
  const std::vector<std::uint8_t> bytes = encode(sent);
  // sender + count, then 4 int32 + 4 float64 per measurement and 8 bytes per value.
  EXPECT_EQ(bytes.size(), 8u + (16 + 32 + 8) + (16 + 32 + 16));
  EXPECT_EQ(broadcast_bytes(sent.observations), static_cast<std::int64_t>(bytes.size()));
  const MeasurementBroadcast got = decode_broadcast(bytes);
  EXPECT_EQ(got.sender, 3);
  ASSERT_EQ(got.observations.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const TargetObservation &a = sent.observations[k].observation, &b = got.observations[k].observation;
    EXPECT_EQ(got.observations[k].hops, sent.observations[k].hops);
    EXPECT_EQ(b.stamp, a.stamp);
    EXPECT_EQ(b.target, a.target);
    EXPECT_EQ(b.robot, a.robot);
    EXPECT_EQ(b.observation.sensor, a.observation.sensor);
    EXPECT_EQ(b.observation.pose.x, a.observation.pose.x);
    EXPECT_EQ(b.observation.pose.y, a.observation.pose.y);
    EXPECT_EQ(b.observation.pose.theta, a.observation.pose.theta);
    EXPECT_EQ(b.observation.value, a.observation.value);
  }
}

TEST(MeasurementBroadcast, IsLittleEndianInt32AndFloat64) {
  const std::vector<std::uint8_t> bytes = encode(example());
  EXPECT_EQ(bytes[0], 3);  // sender 3, little-endian
  EXPECT_EQ(bytes[1] | bytes[2] | bytes[3], 0);
  EXPECT_EQ(bytes[4], 2);  // two measurements
  std::uint64_t stamp = 0;
  for (int k = 0; k < 8; ++k) stamp |= std::uint64_t{bytes[static_cast<std::size_t>(8 + 16 + k)]} << (8 * k);
  EXPECT_EQ(std::bit_cast<double>(stamp), 1.5) << "the first measurement's stamp follows its four int32";
}

TEST(MeasurementBroadcast, DecodeNamesTheFirstBadField) {
  const std::vector<std::uint8_t> good = encode(example());
  EXPECT_EQ(where_decode_fails(good), "accepted");
  EXPECT_EQ(where_decode_fails({}), "broadcast.sender");
  std::vector<std::uint8_t> truncated(good.begin(), good.end() - 1);
  EXPECT_EQ(where_decode_fails(truncated), "broadcast.observations[1].value");
  std::vector<std::uint8_t> longer = good;
  longer.push_back(0);
  EXPECT_EQ(where_decode_fails(longer), "broadcast");
  std::vector<std::uint8_t> sensor = good;
  sensor[8 + 12] = 9;  // the first measurement's sensor
  EXPECT_EQ(where_decode_fails(sensor), "broadcast.observations[0].sensor");
  std::vector<std::uint8_t> negative = good;
  negative[8 + 4 + 3] = 0x80;  // the first target's sign bit
  EXPECT_EQ(where_decode_fails(negative), "broadcast.observations[0].target");
  std::vector<std::uint8_t> far = good;
  far[8 + 8 + 3] = 0x40;  // the first measurement's hops: 2^30
  EXPECT_EQ(where_decode_fails(far), "broadcast.observations[0].hops");
  std::vector<std::uint8_t> not_finite = good;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::memcpy(&not_finite[8 + 16 + 8], &nan, 8);  // its pose.x
  EXPECT_EQ(where_decode_fails(not_finite), "broadcast.observations[0].pose.x");
}

TEST(MeasurementBroadcast, EncodeRefusesAValueOfTheWrongSize) {
  MeasurementBroadcast broadcast = example();
  broadcast.observations[1].observation.observation.value.resize(1);  // range_bearing needs two
  try {
    encode(broadcast);
    FAIL() << "encoded";
  } catch (const InvalidInput& error) {
    EXPECT_EQ(error.where(), "broadcast.observations[1].value");
  }
}

}  // namespace
}  // namespace mrtt
