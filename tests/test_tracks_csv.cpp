// tracks.csv: one row per track and step, numbers that read back exactly, the target column.
#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>

#include "mrtt/error.hpp"
#include "mrtt/report/tracks_csv.hpp"

namespace mrtt {
namespace {

std::vector<Track> two_tracks() {
  Track a;
  a.id = 3;
  a.status = TrackStatus::confirmed;
  a.estimate.mean = {0.1, -2.0 / 3.0};
  a.estimate.covariance << 1.0 / 3.0, 1e-17, 1e-17, 7.5;
  Track b = a;
  b.id = 8;
  b.status = TrackStatus::deleted;
  return {a, b};
}

TEST(TracksCsv, WritesOneRowPerTrackWithNumbersThatReadBackExactly) {
  std::string csv = tracks_csv_header();
  const std::vector<Track> tracks = two_tracks();
  append_tracks_csv(csv, 4, 2.5, tracks);
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "step,stamp,track,status,x,y,cov_xx,cov_xy,cov_yy,target");
  for (const Track& track : tracks) {
    ASSERT_TRUE(std::getline(lines, line));
    std::vector<std::string> fields;
    std::istringstream cells(line + ",");  // the last, empty, field too
    for (std::string cell; std::getline(cells, cell, ',');) fields.push_back(cell);
    ASSERT_EQ(fields.size(), 10u) << line;
    EXPECT_EQ(fields[0], "4");
    EXPECT_EQ(fields[1], "2.5");
    EXPECT_EQ(fields[2], std::to_string(track.id));
    EXPECT_EQ(fields[3], to_string(track.status));
    EXPECT_EQ(std::strtod(fields[4].c_str(), nullptr), track.estimate.mean.x());
    EXPECT_EQ(std::strtod(fields[5].c_str(), nullptr), track.estimate.mean.y());
    EXPECT_EQ(std::strtod(fields[6].c_str(), nullptr), track.estimate.covariance(0, 0));
    EXPECT_EQ(std::strtod(fields[7].c_str(), nullptr), track.estimate.covariance(0, 1));
    EXPECT_EQ(std::strtod(fields[8].c_str(), nullptr), track.estimate.covariance(1, 1));
    EXPECT_EQ(fields[9], "");
  }
  EXPECT_FALSE(std::getline(lines, line));
}

TEST(TracksCsv, NamesThePairedTargetOrLeavesItEmpty) {
  std::string csv;
  const std::vector<Track> tracks = two_tracks();
  append_tracks_csv(csv, 0, 0.0, tracks, std::vector<int>{5, -1});
  EXPECT_EQ(csv.substr(0, csv.find('\n')).substr(csv.find('\n') - 2), ",5");
  EXPECT_EQ(csv[csv.size() - 2], ',');  // the second track paired with none: empty
  EXPECT_THROW(append_tracks_csv(csv, 0, 0.0, tracks, std::vector<int>{5}), InvalidInput);
}

}  // namespace
}  // namespace mrtt
