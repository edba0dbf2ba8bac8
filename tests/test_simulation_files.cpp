// What `mrtt simulate` writes: tables that read back to the run, the summary, and a directory
// policy that never loses a user's file.
#include "mrtt/format/scenario_yaml.hpp"
#include "mrtt/report/simulation_files.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mrtt/error.hpp"

namespace mrtt {
namespace {

namespace fs = std::filesystem;

SimulationResult short_run(int steps = 8) {
  return simulate(parse_scenario(*builtin_scenario("failures"), "failures", {.steps = steps}));
}

std::vector<std::vector<std::string>> parse_csv(const std::string& csv) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream lines(csv);
  for (std::string line; std::getline(lines, line);) {
    std::vector<std::string> cells;
    std::size_t start = 0;
    for (std::size_t comma; (comma = line.find(',', start)) != std::string::npos; start = comma + 1)
      cells.push_back(line.substr(start, comma - start));
    cells.push_back(line.substr(start));
    rows.push_back(cells);
  }
  return rows;
}

std::string read(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("mrtt_simfiles_" + std::to_string(::getpid()) + "_" +
                                               ::testing::UnitTest::GetInstance()->current_test_info()->name());
  TempDir() { fs::remove_all(path); }
  ~TempDir() { fs::remove_all(path); }
};

TEST(StepsCsv, OneRowPerStepAndTargetThatReadsBackToTheRecord) {
  const SimulationResult result = short_run();
  const auto rows = parse_csv(steps_csv(result));
  const std::size_t targets = result.scenario.world.targets.size();
  ASSERT_EQ(rows.size(), 1 + result.steps.size() * targets);
  const std::vector<std::string>& header = rows[0];
  ASSERT_EQ(header.size(), 15U);
  EXPECT_EQ(header[0], "step");
  EXPECT_EQ(header[12], "robots");
  EXPECT_EQ(header[14], "measured");
  for (std::size_t r = 1; r < rows.size(); ++r) {
    ASSERT_EQ(rows[r].size(), header.size()) << "row " << r;
    const StepRecord& step = result.steps[(r - 1) / targets];
    const TargetRecord& target = step.targets[(r - 1) % targets];
    EXPECT_EQ(std::stoi(rows[r][0]), step.step);
    EXPECT_EQ(std::stod(rows[r][3]), target.truth.x()) << "shortest round-trip text";
    EXPECT_EQ(std::stod(rows[r][6]), target.estimate.mean.y());
    EXPECT_EQ(std::stod(rows[r][8]), target.estimate.covariance(0, 1));
    EXPECT_NEAR(std::stod(rows[r][10]), target.estimate.covariance.trace(), 1e-15);
    EXPECT_NEAR(std::stod(rows[r][11]), (target.estimate.mean - target.truth).norm(), 1e-15);
    std::string team;
    for (const int robot : target.robots) {
      if (!team.empty()) team += ';';
      team += std::to_string(robot);
    }
    EXPECT_EQ(rows[r][12], team);
    const std::size_t members = team.empty() ? 0 : static_cast<std::size_t>(std::count(team.begin(), team.end(), ';') + 1);
    const std::string& actions = rows[r][13];
    EXPECT_EQ(actions.empty() ? 0 : static_cast<std::size_t>(std::count(actions.begin(), actions.end(), ';') + 1), members);
    EXPECT_EQ(rows[r][14], target.measured ? "1" : "0");
  }
}

TEST(RobotsCsv, OneRowPerStepAndRobotWithStatusAndExecutedAction) {
  SimulationResult result = short_run();
  result.steps.back().robots[1].status = RobotStatus::failed;  // as if it had failed
  result.steps.back().robots[1].action = -1;
  const auto rows = parse_csv(robots_csv(result));
  const std::size_t robots = result.scenario.fleet.robots.size();
  ASSERT_EQ(rows.size(), 1 + result.steps.size() * robots);
  ASSERT_EQ(rows[0].size(), 11U);
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const StepRecord& step = result.steps[(r - 1) / robots];
    const RobotRecord& robot = step.robots[(r - 1) % robots];
    EXPECT_EQ(std::stod(rows[r][3]), robot.pose.x);
    EXPECT_EQ(std::stoi(rows[r][7]), robot.action);
    EXPECT_EQ(std::stoi(rows[r][10]), robot.target);
    if (robot.action >= 0) {
      const Action& a = result.scenario.fleet.actions[static_cast<std::size_t>(robot.action)];
      EXPECT_EQ(std::stod(rows[r][8]), a.v);
      EXPECT_EQ(std::stod(rows[r][9]), a.omega);
    }
  }
  const auto& last_failed = rows[rows.size() - robots + 1];
  EXPECT_EQ(last_failed[6], "failed");
  EXPECT_EQ(last_failed[7], "-1");
}

TEST(SummaryJson, HoldsTheSummaryAndTheResolvedScenario) {
  const SimulationResult result = short_run();
  const auto json = nlohmann::json::parse(summary_json(result));
  const SimulationSummary summary = summarize(result);
  EXPECT_EQ(json.at("scenario_name"), "failures");
  EXPECT_EQ(json.at("algorithm"), "greedy");
  EXPECT_EQ(json.at("steps"), 8);
  EXPECT_EQ(json.at("mean_covariance_trace").get<double>(), summary.mean_trace);
  EXPECT_EQ(json.at("mean_estimation_error").get<double>(), summary.mean_error);
  EXPECT_EQ(json.at("final_estimation_error").get<double>(), summary.final_error);
  EXPECT_EQ(json.at("planning_seconds").at("max").get<double>(), summary.max_planning_seconds);
  // The resolved scenario reads back as a scenario file and gives the same run.
  const Scenario again = parse_scenario(json.at("scenario").dump(), "summary.json");
  EXPECT_EQ(steps_csv(simulate(again)), steps_csv(result));
}

TEST(SimulationFiles, WritesAllSixFilesIntoANewDirectory) {
  const TempDir dir;
  const SimulationResult result = short_run();
  const auto written = write_simulation_files(result, dir.path / "nested" / "run", false);
  ASSERT_EQ(written.size(), 6U);
  for (const auto& file : written) {
    EXPECT_TRUE(fs::is_regular_file(file)) << file;
    EXPECT_GT(fs::file_size(file), 0U) << file;
  }
  EXPECT_EQ(read(dir.path / "nested" / "run" / "steps.csv"), steps_csv(result));
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir.path / "nested" / "run")) ++entries;
  EXPECT_EQ(entries, 6U) << "no temporary files left behind";
}

TEST(SimulationFiles, RefusesANonEmptyDirectoryAndWithOverwriteReplacesOnlyItsOwnFiles) {
  const TempDir dir;
  fs::create_directories(dir.path);
  std::ofstream(dir.path / "notes.txt") << "mine";
  std::ofstream(dir.path / "steps.csv") << "old";
  const SimulationResult result = short_run(2);
  try {
    write_simulation_files(result, dir.path, false);
    ADD_FAILURE() << "wrote into a non-empty directory";
  } catch (const IoError& error) {
    EXPECT_EQ(error.code(), std::errc::file_exists) << error.what();
    EXPECT_EQ(error.path(), dir.path.string());
  }
  EXPECT_EQ(read(dir.path / "steps.csv"), "old");
  write_simulation_files(result, dir.path, true);
  EXPECT_EQ(read(dir.path / "notes.txt"), "mine");
  EXPECT_EQ(read(dir.path / "steps.csv"), steps_csv(result));
}

TEST(SimulationFiles, RefusesAFileWhereTheDirectoryShouldBe) {
  const TempDir dir;
  fs::create_directories(dir.path);
  std::ofstream(dir.path / "out") << "a file";
  EXPECT_THROW(write_simulation_files(short_run(1), dir.path / "out", true), IoError);
  EXPECT_EQ(read(dir.path / "out"), "a file");
}

TEST(StepsCsv, TheDecentralizedLoopAddsItsRadioAndTheBeliefSpread) {
  SimulationResult result = short_run(3);
  const std::string plain = steps_csv(result);
  EXPECT_EQ(plain.substr(0, plain.find('\n')).substr(plain.find("measured")), "measured") << "other runs: as before";
  result.scenario.fleet.communication = ScenarioCommunication{};
  result.steps[2].radio = RadioRecord{.planning = {{.rounds = 7, .bytes = 1000}, {2, 5}}, .exchange_rounds = 2, .exchange_bytes = 234};
  result.steps[2].targets[1].spread = 0.25;
  const std::vector<std::vector<std::string>> rows = parse_csv(steps_csv(result));
  ASSERT_EQ(rows[0].size(), 19U);
  EXPECT_EQ((std::vector<std::string>(rows[0].end() - 4, rows[0].end())),
            (std::vector<std::string>{"rounds", "bytes", "duplicated", "spread"}));
  const std::size_t targets = result.steps[0].targets.size();
  const std::vector<std::string>& row = rows[1 + 2 * targets + 1];  // step 2, target 1
  EXPECT_EQ(row[0], "2");
  EXPECT_EQ(row[2], "1");
  EXPECT_EQ((std::vector<std::string>(row.end() - 4, row.end())), (std::vector<std::string>{"7", "1234", "2;5", "0.25"}));
  EXPECT_EQ(rows[1][15], "0") << "a step without a radio record: none of it";
}

}  // namespace
}  // namespace mrtt
