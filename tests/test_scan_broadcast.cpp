#include "mrtt/tracking/scan_broadcast.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <limits>

#include "mrtt/error.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

Detection values(std::initializer_list<double> list) {
  Detection z(static_cast<Eigen::Index>(list.size()));
  Eigen::Index v = 0;
  for (const double value : list) z[v++] = value;
  return z;
}

/// A range-and-bearing scan with two detections, aimed at track 4, with a p_D edge; and an empty
/// range-only scan with an unlimited region, aimed at nothing.
ScanBroadcast example() {
  SharedScan aimed{.scan = {.robot = 3, .pose = {1.0, -2.0, 0.25}, .sensor = SensorKind::range_bearing}, .stamp = 1.5, .hops = 0};
  aimed.scan.region = {.max_range = 10.0, .fov = 2.0, .detection = {.probability = 0.9, .edge_probability = 0.5}};
  aimed.scan.detections = {values({4.5, 0.1}), values({2.0, -0.75})};
  aimed.scan.aimed_track = 4;
  SharedScan empty{.scan = {.robot = 7, .pose = {0.5, 0.5, -3.0}, .sensor = SensorKind::range}, .stamp = 1.5, .hops = 2};
  return {.sender = 3, .scans = {aimed, empty}};
}

std::string where_decode_fails(const std::vector<std::uint8_t>& bytes) {
  return test::where_refused([&] { decode_scan_broadcast(bytes); });
}

// Offsets into example()'s encoding: the first scan's fields after sender and count.
constexpr std::size_t first = 8, first_floats = first + 24, second = first_floats + 8 * 8 + 2 * 16;

TEST(ScanBroadcast, RoundTripsAndCountsItsBytes) {
  const ScanBroadcast sent = example();
  const std::vector<std::uint8_t> bytes = encode(sent);
  // sender + count; per scan 6 int32 and 7 float64, p_edge when given, 8 bytes per value.
  EXPECT_EQ(bytes.size(), 8u + (24 + 56 + 8 + 2 * 16) + (24 + 56));
  EXPECT_EQ(broadcast_bytes(sent.scans), static_cast<std::int64_t>(bytes.size()));
  const ScanBroadcast got = decode_scan_broadcast(bytes);
  EXPECT_EQ(got.sender, 3);
  ASSERT_EQ(got.scans.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const SharedScan &a = sent.scans[k], &b = got.scans[k];
    EXPECT_EQ(b.hops, a.hops);
    EXPECT_EQ(b.stamp, a.stamp);
    EXPECT_EQ(b.scan.robot, a.scan.robot);
    EXPECT_EQ(b.scan.sensor, a.scan.sensor);
    EXPECT_EQ(b.scan.pose.x, a.scan.pose.x);
    EXPECT_EQ(b.scan.pose.y, a.scan.pose.y);
    EXPECT_EQ(b.scan.pose.theta, a.scan.pose.theta);
    EXPECT_EQ(b.scan.region.max_range, a.scan.region.max_range);
    EXPECT_EQ(b.scan.region.fov, a.scan.region.fov);
    EXPECT_EQ(b.scan.region.detection.probability, a.scan.region.detection.probability);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(b.scan.region.detection.edge_probability),
              std::bit_cast<std::uint64_t>(a.scan.region.detection.edge_probability));
    EXPECT_EQ(b.scan.aimed_track, a.scan.aimed_track);
    EXPECT_EQ(b.scan.detections, a.scan.detections);
  }
  EXPECT_TRUE(std::isinf(got.scans[1].scan.region.max_range)) << "an unlimited range travels as +inf";
  EXPECT_FALSE(got.scans[1].scan.aimed_track.has_value());
  EXPECT_EQ(encode(got), bytes) << "the encoding is canonical";
}

TEST(ScanBroadcast, IsLittleEndianInt32AndFloat64) {
  const std::vector<std::uint8_t> bytes = encode(example());
  EXPECT_EQ(bytes[0], 3);  // sender 3, little-endian
  EXPECT_EQ(bytes[1] | bytes[2] | bytes[3], 0);
  EXPECT_EQ(bytes[4], 2);  // two scans
  EXPECT_EQ(bytes[first + 12], 4) << "the first scan's aimed track";
  EXPECT_EQ(bytes[second + 12], 0xfe) << "no aim is -2";
  EXPECT_EQ(bytes[second + 13] & bytes[second + 14] & bytes[second + 15], 0xff);
  std::uint64_t stamp = 0;
  for (std::size_t k = 0; k < 8; ++k) stamp |= std::uint64_t{bytes[first_floats + k]} << (8 * k);
  EXPECT_EQ(std::bit_cast<double>(stamp), 1.5) << "the first scan's stamp follows its six int32";
}

TEST(ScanBroadcast, DecodeNamesTheFirstBadField) {
  const std::vector<std::uint8_t> good = encode(example());
  EXPECT_EQ(where_decode_fails(good), "accepted");
  EXPECT_EQ(where_decode_fails({}), "broadcast.sender");
  const auto changed = [&](std::size_t at, std::uint8_t byte) {
    std::vector<std::uint8_t> bytes = good;
    bytes[at] = byte;
    return where_decode_fails(bytes);
  };
  const auto with_number = [&](std::size_t at, double value) {
    std::vector<std::uint8_t> bytes = good;
    std::memcpy(&bytes[at], &value, 8);
    return where_decode_fails(bytes);
  };
  EXPECT_EQ(changed(3, 0x80), "broadcast.sender");
  EXPECT_EQ(changed(4, 9), "broadcast.count") << "nine scans do not fit";
  EXPECT_EQ(changed(first + 3, 0x80), "broadcast.scans[0].robot");
  EXPECT_EQ(changed(first + 7, 0x80), "broadcast.scans[0].hops");
  EXPECT_EQ(changed(first + 7, 0x40), "broadcast.scans[0].hops") << "2^30 deliveries";
  EXPECT_EQ(changed(first + 8, 3), "broadcast.scans[0].sensor");
  {
    std::vector<std::uint8_t> bytes = good;
    for (std::size_t k = 0; k < 4; ++k) bytes[first + 12 + k] = 0xfd;  // -3
    EXPECT_EQ(where_decode_fails(bytes), "broadcast.scans[0].aimed_track");
  }
  EXPECT_EQ(changed(first + 16, 2), "broadcast.scans[0].has_edge");
  EXPECT_EQ(changed(first + 20, 200), "broadcast.scans[0].detections") << "200 detections do not fit";
  EXPECT_EQ(changed(first + 23, 0x80), "broadcast.scans[0].detections");
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(with_number(first_floats, nan), "broadcast.scans[0].stamp");
  EXPECT_EQ(with_number(first_floats + 8, nan), "broadcast.scans[0].pose.x");
  EXPECT_EQ(with_number(first_floats + 16, inf), "broadcast.scans[0].pose.y");
  EXPECT_EQ(with_number(first_floats + 24, nan), "broadcast.scans[0].pose.theta");
  EXPECT_EQ(with_number(first_floats + 32, nan), "broadcast.scans[0].max_range");
  EXPECT_EQ(with_number(first_floats + 32, -1.0), "broadcast.scans[0].max_range");
  EXPECT_EQ(with_number(first_floats + 40, 7.0), "broadcast.scans[0].fov") << "more than 2 pi";
  EXPECT_EQ(with_number(first_floats + 48, 0.0), "broadcast.scans[0].detection_probability");
  EXPECT_EQ(with_number(first_floats + 56, 1.5), "broadcast.scans[0].p_edge");
  EXPECT_EQ(with_number(first_floats + 64 + 8, nan), "broadcast.scans[0].detections[0]");
  EXPECT_EQ(with_number(first_floats + 64 + 16, inf), "broadcast.scans[0].detections[1]");
  EXPECT_EQ(with_number(second + 24 + 32, inf), "accepted") << "an unlimited range is +inf";
  EXPECT_EQ(changed(second + 8, 9), "broadcast.scans[1].sensor");
  std::vector<std::uint8_t> truncated(good.begin(), good.end() - 1);
  EXPECT_EQ(where_decode_fails(truncated), "broadcast.scans[1].detection_probability");
  std::vector<std::uint8_t> longer = good;
  longer.push_back(0);
  EXPECT_EQ(where_decode_fails(longer), "broadcast");
}

TEST(ScanBroadcast, EncodeRefusesADetectionOfTheWrongSizeAndAnUnknownAim) {
  ScanBroadcast broadcast = example();
  broadcast.scans[0].scan.detections[1].resize(1);  // range_bearing needs two
  EXPECT_EQ(test::where_refused([&] { encode(broadcast); }), "broadcast.scans[0].detections[1]");
  broadcast = example();
  broadcast.scans[1].scan.aimed_track = -2;
  EXPECT_EQ(test::where_refused([&] { encode(broadcast); }), "broadcast.scans[1].aimed_track");
}

}  // namespace
}  // namespace mrtt
