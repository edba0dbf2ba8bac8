// Golden values from shared/reference, computed by an independent implementation.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "mrtt/assign/bounds.hpp"
#include "mrtt/assign/greedy.hpp"
#include "mrtt/assign/optimal.hpp"
#include "mrtt/format/instance_json.hpp"
#include "mrtt/quality/team_quality.hpp"

namespace mrtt {
namespace {

nlohmann::json expected_values() {
  std::ifstream file(MRTT_REFERENCE_DIR "/expected.json");
  return nlohmann::json::parse(file);
}

double relative_tolerance(double value) { return 1e-9 * std::max(1.0, std::abs(value)); }

// Every instance file in the directory has its expectations, each listed instance exists and
// parses, and each entry carries every value the tests below compare, so that none of them can
// pass by skipping an instance.
TEST(Reference, EveryInstanceFileHasEveryExpectedValue) {
  std::set<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(MRTT_REFERENCE_DIR)) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() == ".json" && name != "expected.json" && name != "models.json") files.insert(name);
  }
  std::set<std::string> listed;
  for (const auto& entry : expected_values()) {
    const std::string name = entry.at("instance").get<std::string>();
    EXPECT_TRUE(listed.insert(name).second) << name << " listed twice";
    EXPECT_NO_THROW(read_instance_json(std::string(MRTT_REFERENCE_DIR "/") + name)) << name;
    for (const char* value : {"greedy", "optimal", "lp-bound"})
      EXPECT_TRUE(entry.at("expected").contains(value)) << name << " has no " << value;
    EXPECT_FALSE(entry.at("probes").empty()) << name;
  }
  EXPECT_EQ(listed, files);
  EXPECT_GE(files.size(), 10u);
}

TEST(Reference, ProbeQualities) {
  for (const auto& entry : expected_values()) {
    const Instance instance = read_instance_json(std::string(MRTT_REFERENCE_DIR "/") + entry["instance"].get<std::string>());
    ASSERT_FALSE(entry["probes"].empty());
    for (const auto& probe : entry["probes"]) {
      const auto robots = probe["robots"].get<std::vector<int>>();
      const auto actions = probe["actions"].get<std::vector<int>>();
      const double expected = probe["quality"];
      EXPECT_NEAR(team_quality(instance, probe["target"], robots, actions), expected, relative_tolerance(expected))
          << entry["instance"] << " " << probe.dump();
    }
  }
}

TEST(Reference, GreedyValues) {
  for (const auto& entry : expected_values()) {
    const Instance instance = read_instance_json(std::string(MRTT_REFERENCE_DIR "/") + entry["instance"].get<std::string>());
    const double expected = entry["expected"]["greedy"];
    const Assignment a = greedy(build_quality_table(instance));
    EXPECT_NEAR(a.value, expected, relative_tolerance(expected)) << entry["instance"];
    EXPECT_LE(a.value, entry["expected"]["optimal"].get<double>() + 1e-9) << entry["instance"];
  }
}

TEST(Reference, OptimalAndBounds) {
  int relaxed_checked = 0;
  for (const auto& entry : expected_values()) {
    const Instance instance = read_instance_json(std::string(MRTT_REFERENCE_DIR "/") + entry["instance"].get<std::string>());
    const auto& expected = entry["expected"];
    const QualityTable table = build_quality_table(instance);
    const double best = expected["optimal"];
    const Assignment exact = optimal(table);
    EXPECT_NEAR(exact.value, best, relative_tolerance(best)) << entry["instance"];
    EXPECT_EQ(exact.status, AssignmentStatus::proven_optimal);
    const double lp = expected["lp-bound"];
    EXPECT_NEAR(lp_bound(table).value, lp, 1e-7 * std::max(1.0, lp)) << entry["instance"];  // simplex tolerance
    if (expected.contains("relaxed-hungarian")) {
      const double relaxed = expected["relaxed-hungarian"];
      EXPECT_NEAR(relaxed_hungarian(instance).value, relaxed, relative_tolerance(relaxed)) << entry["instance"];
      ++relaxed_checked;
    }
  }
  EXPECT_GT(relaxed_checked, 0);
}

}  // namespace
}  // namespace mrtt
