// The `mrtt` executable end to end: exit codes, messages and round trips.
#include <gtest/gtest.h>

#include "test_support.hpp"
#include <sys/wait.h>
#include <unistd.h>

#include <charconv>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <map>
#include <regex>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mrtt/solve/solve.hpp"
#include "mrtt/format/instance_json.hpp"
#include "mrtt/format/scan_json.hpp"
#include "mrtt/problem/random_instance.hpp"
#include "mrtt/vector_isa.hpp"

namespace mrtt {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct CommandResult {
  int exit_code;
  std::string out, err;
};


class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    // The process id keeps two builds' runs of one test (two checkouts, two configurations) apart.
    dir_ = fs::temp_directory_path() / ("mrtt-cli-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                                        "-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Runs `mrtt arguments`, in `working_directory` when one is given.
  CommandResult mrtt(const std::string& arguments, const fs::path& working_directory = {}) const {
    const fs::path out = dir_ / "stdout", err = dir_ / "stderr";
    std::string command = std::string(MRTT_CLI) + " " + arguments + " >" + out.string() + " 2>" + err.string();
    if (!working_directory.empty()) command = "cd '" + working_directory.string() + "' && " + command;
    const int status = std::system(command.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, test::slurp(out), test::slurp(err)};
  }
  fs::path write(const std::string& name, const std::string& contents) const {
    std::ofstream(dir_ / name) << contents;
    return dir_ / name;
  }

  fs::path dir_;
};

TEST_F(Cli, VersionAndHelp) {
  const CommandResult version = mrtt("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.out.find("mrtt 0."), std::string::npos);
  EXPECT_NE(version.out.find("(quality kernels: " + std::string(to_string(vector_isa())) + ")"), std::string::npos);
  EXPECT_EQ(mrtt("").exit_code, 2);
  EXPECT_EQ(mrtt("solve --no-such-option x.json").exit_code, 2);
  EXPECT_EQ(mrtt("solve --algorithm magic x.json").exit_code, 2);
}

/// The options a command's --help lists, in order: "--threads", "--out", ...
std::vector<std::string> listed_options(const std::string& help) {
  std::vector<std::string> options;
  static const std::regex option(R"(^\s+(?:-\w,)?(--[a-z0-9-]+))", std::regex::multiline);
  for (std::sregex_iterator m(help.begin(), help.end(), option), end; m != end; ++m) options.push_back((*m)[1]);
  return options;
}

// Every command's help lists each of its options once; an option dropped, renamed or added
// without its help changes the list. --threads has one range everywhere (max_threads).
TEST_F(Cli, HelpListsEveryOptionOfEveryCommand) {
  const std::map<std::string, std::vector<std::string>> expected{
      {"solve", {"--help", "--algorithm", "--format", "--threads", "--time-limit", "--max-combinations", "--seed", "--attacks",
                 "--max-evaluations", "--max-removal-sets", "--max-memory", "--max-input-size", "--comm-range", "--drop",
                 "--hops", "--max-rounds", "--quality-table"}},
      {"random-instance", {"--help", "--robots", "--targets", "--team-size", "--sensor", "--seed", "--world", "--density",
                           "--max-range", "--output", "--force"}},
      {"compare", {"--help", "--preset", "--team-size", "--targets", "--trials", "--algorithms", "--sensor", "--seed",
                   "--threads", "--shard", "--max-combinations", "--max-evaluations", "--max-removal-sets", "--time-limit",
                   "--out", "--max-memory", "--force", "--comm-range", "--drop", "--hops", "--attacks", "--spare-robots"}},
      {"compare-merge", {"--help", "--out", "--force", "--max-input-size"}},
      {"simulate", {"--help", "--out", "--algorithm", "--association", "--seed", "--steps", "--trials", "--shard",
                    "--threads", "--max-memory", "--max-evaluations", "--max-input-size", "--force"}},
      {"simulate-merge", {"--help", "--out", "--force", "--max-input-size"}}};
  for (const auto& [command, options] : expected) {
    const CommandResult help = mrtt(command + " --help");
    EXPECT_EQ(help.exit_code, 0) << command;
    EXPECT_EQ(listed_options(help.out), options) << command << " --help:\n" << help.out;
    if (std::ranges::find(options, "--threads") != options.end()) {
      EXPECT_NE(help.out.find("--threads INT:in [1, " + std::to_string(max_threads) + "]"), std::string::npos) << command;
    }
  }
}

TEST_F(Cli, RandomInstanceThenSolveForTeamSizes1To3) {
  for (int n = 1; n <= 3; ++n) {
    const fs::path instance_path = dir_ / ("instance" + std::to_string(n) + ".json");
    const std::string args = "--robots " + std::to_string(3 * n + 1) + " --targets 3 --team-size " + std::to_string(n) +
                             " --seed " + std::to_string(10 + n);
    ASSERT_EQ(mrtt("random-instance " + args + " -o " + instance_path.string()).exit_code, 0);
    const CommandResult solved = mrtt("solve --format json --threads 2 " + instance_path.string());
    ASSERT_EQ(solved.exit_code, 0) << solved.err;
    const json result = json::parse(solved.out);
    EXPECT_EQ(result["algorithm"], "greedy");
    EXPECT_EQ(result["team_size"], n);
    ASSERT_EQ(result["assignments"].size(), 3u);
    double sum = 0;
    for (const json& team : result["assignments"]) {
      EXPECT_EQ(team["robots"].size(), static_cast<std::size_t>(n));
      sum += team["quality"].get<double>();
    }
    EXPECT_NEAR(result["value"].get<double>(), sum, 1e-12);
    EXPECT_EQ(result["idle_robots"].size(), 1u);
    // The same instance through the library gives the same value.
    const Assignment direct = solve(read_instance_json(instance_path)).assignment;
    EXPECT_DOUBLE_EQ(result["value"].get<double>(), direct.value);

    const CommandResult text = mrtt("solve " + instance_path.string());
    EXPECT_EQ(text.exit_code, 0);
    EXPECT_NE(text.out.find("total "), std::string::npos);
    EXPECT_NE(text.out.find("idle robots: "), std::string::npos);
  }
}

TEST_F(Cli, StdinAndStdoutPipe) {
  const CommandResult generated = mrtt("random-instance --robots 4 --targets 2 --team-size 2 --seed 3");
  ASSERT_EQ(generated.exit_code, 0);
  const CommandResult piped = mrtt("solve --format json - < " + write("in.json", generated.out).string());
  EXPECT_EQ(piped.exit_code, 0) << piped.err;
  EXPECT_EQ(json::parse(piped.out)["assignments"].size(), 2u);
}

TEST_F(Cli, GreedyValueOfAReferenceInstance) {
  std::ifstream file(MRTT_REFERENCE_DIR "/expected.json");
  if (!file) GTEST_SKIP() << "no reference data";
  const json expected = json::parse(file)[0];
  const CommandResult run = mrtt("solve --format json " MRTT_REFERENCE_DIR "/" + expected["instance"].get<std::string>());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NEAR(json::parse(run.out)["value"].get<double>(), expected["expected"]["greedy"].get<double>(), 1e-9);
}

TEST_F(Cli, AFileThatCannotBeReadExitsWithCode4) {
  const CommandResult missing = mrtt("solve " + (dir_ / "missing.json").string());
  EXPECT_EQ(missing.exit_code, 4);
  EXPECT_NE(missing.err.find("missing.json: no such file"), std::string::npos) << missing.err;
}

TEST_F(Cli, BadInputExitsWithCode2AndNamesTheField) {
  const fs::path bad = write("bad.json", R"({"robots": [{"pose": [0, 0, 0]}],
    "targets": [{"mean": [1, 1], "covariance": [[1, 2], [2, 1]]}]})");
  const CommandResult rejected = mrtt("solve " + bad.string());
  EXPECT_EQ(rejected.exit_code, 2);
  EXPECT_NE(rejected.err.find("bad.json: targets[0].covariance: not positive definite"), std::string::npos) << rejected.err;
  EXPECT_TRUE(rejected.out.empty());

  const CommandResult garbage = mrtt("solve " + write("garbage.json", "{ not json").string());
  EXPECT_EQ(garbage.exit_code, 2);
  EXPECT_NE(garbage.err.find("invalid JSON at line 1"), std::string::npos) << garbage.err;

  EXPECT_EQ(mrtt("random-instance --robots 1 --targets 1 --team-size 2").exit_code, 2);

  const CommandResult certain = mrtt("solve " + write("p_edge.json", R"({"sensing": {"p_edge": 0.5},
    "robots": [{"pose": [0, 0, 0]}], "targets": [{"mean": [1, 1], "covariance": [[1, 0], [0, 1]]}]})").string());
  EXPECT_EQ(certain.exit_code, 2);
  EXPECT_NE(certain.err.find("p_edge.json: sensing.p_edge: needs a finite max_range"), std::string::npos) << certain.err;
  const CommandResult never = mrtt("solve " + write("p0.json", R"({"sensing": {"detection_probability": 0},
    "robots": [{"pose": [0, 0, 0]}], "targets": [{"mean": [1, 1], "covariance": [[1, 0], [0, 1]]}]})").string());
  EXPECT_EQ(never.exit_code, 2);
  EXPECT_NE(never.err.find("p0.json: sensing.detection_probability: must be in (0, 1], got 0"), std::string::npos) << never.err;
}

TEST_F(Cli, ATargetOutOfEveryRobotsReachIsUncoveredWithTheReason) {
  // Robot 0 sees 6 m; robot 1 (its own limits) 2 m ahead within a 0.5 rad field of view; target 1
  // is 50 m away from both, target 0 near robot 0.
  const fs::path step = write("limited.json", R"({"team_size": 1, "sensing": {"max_range": 6},
    "robots": [{"pose": [0, 0, 0], "sensor": "range"},
               {"pose": [10, 0, 0], "sensor": "bearing", "max_range": 2, "fov": 0.5}],
    "targets": [{"mean": [1, 1], "covariance": [[1, 0], [0, 1]]},
                {"mean": [60, 0], "covariance": [[1, 0], [0, 1]]}]})");
  for (const char* algorithm : {"greedy", "optimal", "exhaustive", "random"}) {
    const CommandResult text = mrtt(std::string("solve --algorithm ") + algorithm + " " + step.string());
    ASSERT_EQ(text.exit_code, 0) << text.err;
    EXPECT_NE(text.out.find("  target 1: nothing in reach\n"), std::string::npos) << text.out;
    const CommandResult result = mrtt(std::string("solve --format json --algorithm ") + algorithm + " " + step.string());
    ASSERT_EQ(result.exit_code, 0) << result.err;
    const json j = json::parse(result.out);
    EXPECT_EQ(j["uncovered_reasons"], json::parse(R"({"1": "nothing in reach"})")) << algorithm;
    if (std::string(algorithm) == "random") continue;  // its teams are random: target 0 may go uncovered too
    EXPECT_NE(text.out.find("uncovered targets: 1\n"), std::string::npos) << text.out;
    EXPECT_EQ(j["uncovered_targets"], json::parse("[1]")) << algorithm;
    EXPECT_EQ(j["idle_robots"], json::parse("[1]")) << algorithm;  // robot 1 sees neither target
  }
  // Unlimited sensors: every target is covered and no reason is written.
  const CommandResult plain = mrtt("solve --format json " + write("plain.json", R"({"team_size": 1,
    "robots": [{"pose": [0, 0, 0]}, {"pose": [10, 0, 0]}],
    "targets": [{"mean": [1, 1], "covariance": [[1, 0], [0, 1]]}, {"mean": [60, 0], "covariance": [[1, 0], [0, 1]]}]})").string());
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_FALSE(json::parse(plain.out).contains("uncovered_reasons"));
}

TEST_F(Cli, AllAlgorithmsForTeamSizes1To3) {
  for (int n = 1; n <= 3; ++n) {
    const fs::path instance = dir_ / "all.json";
    ASSERT_EQ(mrtt("random-instance --force --robots " + std::to_string(2 * n + 2) + " --targets 2 --team-size " +
                   std::to_string(n) + " -o " + instance.string())
                  .exit_code,
              0);
    const CommandResult text = mrtt("solve --algorithm all " + instance.string());
    ASSERT_EQ(text.exit_code, 0) << text.err;
    for (const std::string name : {"greedy", "optimal", "exhaustive", "relaxed-hungarian", "lp-bound", "random"})
      EXPECT_NE(text.out.find(name), std::string::npos) << name;
    EXPECT_NE(text.out.find("proven optimal"), std::string::npos);
    EXPECT_NE(text.out.find("upper bound"), std::string::npos);

    const CommandResult json_run = mrtt("solve --algorithm all --format json " + instance.string());
    ASSERT_EQ(json_run.exit_code, 0);
    std::map<std::string, json> by_name;
    for (const json& result : json::parse(json_run.out)) by_name[result["algorithm"]] = result;
    ASSERT_EQ(by_name.size(), 6u);
    const double best = by_name["optimal"]["value"];
    EXPECT_NEAR(by_name["exhaustive"]["value"].get<double>(), best, 1e-9);
    EXPECT_EQ(by_name["optimal"]["proven_optimal"], true);
    EXPECT_EQ(by_name["lp-bound"]["relaxed"], true);
    EXPECT_GE(by_name["relaxed-hungarian"]["value"].get<double>(), best - 1e-9);
    EXPECT_LE(by_name["greedy"]["value"].get<double>(), best + 1e-9);
  }
}

TEST_F(Cli, DensityAndRangeInstancesSolveOnTheSparseTable) {
  const std::string generate = "random-instance --robots 40 --targets 20 --team-size 2 --density 0.00625 --max-range 15 --seed 2";
  const CommandResult generated = mrtt(generate + " -o " + (dir_ / "step.json").string());
  ASSERT_EQ(generated.exit_code, 0) << generated.err;
  const json instance = json::parse(test::slurp(dir_ / "step.json"));
  EXPECT_EQ(instance["sensing"]["max_range"], 15.0);
  double largest = 0.0;  // the side is √(40 / 0.00625) = 80 m
  for (const auto& robot : instance["robots"]) largest = std::max({largest, robot["pose"][0].get<double>(), robot["pose"][1].get<double>()});
  EXPECT_GT(largest, 60.0);
  EXPECT_LE(largest, 80.0);
  const CommandResult sparse = mrtt("solve --format json " + (dir_ / "step.json").string());
  const CommandResult dense = mrtt("solve --format json --quality-table dense " + (dir_ / "step.json").string());
  ASSERT_EQ(sparse.exit_code, 0) << sparse.err;
  ASSERT_EQ(dense.exit_code, 0) << dense.err;
  EXPECT_EQ(json::parse(sparse.out)["quality_table"], "sparse");
  EXPECT_FALSE(json::parse(dense.out).contains("quality_table"));
  EXPECT_EQ(json::parse(sparse.out)["value"], json::parse(dense.out)["value"]);
  EXPECT_NE(mrtt("solve " + (dir_ / "step.json").string()).out.find("quality table: sparse"), std::string::npos);
  const CommandResult all = mrtt("solve --algorithm all --format json --quality-table sparse " + (dir_ / "step.json").string());
  ASSERT_EQ(all.exit_code, 0) << all.err;
  for (const auto& run : json::parse(all.out))
    EXPECT_EQ(run.value("quality_table", "dense"), run["algorithm"] == "greedy" || run["algorithm"] == "optimal" || run["algorithm"] == "lp-bound" ||
                                                           run["algorithm"] == "relaxed-hungarian"
                                                       ? "sparse"
                                                       : "dense")
        << run["algorithm"];
  const CommandResult refused = mrtt("solve --algorithm random --quality-table sparse " + (dir_ / "step.json").string());
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("quality_table"), std::string::npos) << refused.err;
  EXPECT_EQ(mrtt("random-instance --robots 4 --targets 2 --team-size 1 --density 0").exit_code, 2);
  EXPECT_EQ(mrtt("random-instance --robots 0 --targets 2 --team-size 1 --density 0.01").exit_code, 2);
  EXPECT_EQ(mrtt("random-instance --robots 4 --targets 2 --team-size 1 --density 1 --world 5").exit_code, 2);
}

TEST_F(Cli, DecentralizedSolveReportsTheNetworkAndFlagsOverrideTheFile) {
  const fs::path instance = dir_ / "step.json";
  ASSERT_EQ(mrtt("random-instance --robots 6 --targets 3 --team-size 2 -o " + instance.string()).exit_code, 0);
  const CommandResult greedy = mrtt("solve --format json " + instance.string());
  ASSERT_EQ(greedy.exit_code, 0) << greedy.err;
  EXPECT_FALSE(json::parse(greedy.out).contains("network"));

  // The file's radio loses every delivery; --drop 0 overrides it, and gather is then exact.
  json with_radio = json::parse(test::slurp(instance));
  with_radio["communication"] = {{"drop_probability", 1.0}, {"seed", 3}};
  const fs::path lossy = write("lossy.json", with_radio.dump());
  const CommandResult silent = mrtt("solve --algorithm gather --format json " + lossy.string());
  ASSERT_EQ(silent.exit_code, 0) << silent.err;
  EXPECT_EQ(json::parse(silent.out)["network"]["deliveries"], 0);
  const CommandResult heard = mrtt("solve --algorithm gather --format json --drop 0 " + lossy.string());
  ASSERT_EQ(heard.exit_code, 0) << heard.err;
  const json network = json::parse(heard.out)["network"];
  EXPECT_EQ(network["deliveries"], network["broadcasts"].get<int>() * 5);  // all-to-all: 5 neighbours each
  EXPECT_EQ(network["diameter"], 1);
  EXPECT_EQ(json::parse(heard.out)["assignments"], json::parse(greedy.out)["assignments"]);
  for (const char* field : {"rounds", "bytes", "evaluations_max", "evaluations_total", "duplicated_robots", "undecided_robots", "unmatched_robots"})
    EXPECT_TRUE(network.contains(field)) << field;

  const CommandResult text = mrtt("solve --algorithm gather --comm-range 3.5 --hops 2 --max-rounds 40 " + instance.string());
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("network: "), std::string::npos) << text.out;
  EXPECT_NE(text.out.find(" rounds (graph diameter "), std::string::npos) << text.out;
  EXPECT_NE(text.out.find(" bytes ("), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("evaluations: "), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("undecided robots: "), std::string::npos) << text.out;
  EXPECT_EQ(mrtt("solve " + instance.string()).out.find("network: "), std::string::npos);
}

TEST_F(Cli, BadRadioValuesAreExit2NamingTheFlagOrField) {
  const fs::path instance = dir_ / "step.json";
  ASSERT_EQ(mrtt("random-instance --robots 4 --targets 2 --team-size 1 -o " + instance.string()).exit_code, 0);
  for (const auto& [flags, message] : std::vector<std::pair<std::string, std::string>>{
           {"--comm-range -1", "--comm-range: must be >= 0"},
           {"--drop 1.5", "--drop: must be a probability in [0, 1]"},
           {"--hops 0", "--hops: must be >= 1"},
           {"--max-rounds 0", "--max-rounds: must be >= 1"}}) {
    const CommandResult refused = mrtt("solve --algorithm gather " + flags + " " + instance.string());
    EXPECT_EQ(refused.exit_code, 2) << flags;
    EXPECT_NE(refused.err.find(message), std::string::npos) << refused.err;
  }
  json bad = json::parse(test::slurp(instance));
  bad["communication"] = {{"links", {{0, 9}}}};
  const CommandResult refused = mrtt("solve --algorithm gather " + write("bad.json", bad.dump()).string());
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("bad.json: communication.links[0][1]: no robot 9"), std::string::npos) << refused.err;
}

TEST_F(Cli, ExhaustiveRefusesOversizedInstances) {
  const fs::path instance = dir_ / "big.json";
  ASSERT_EQ(mrtt("random-instance --robots 13 --targets 13 --team-size 1 -o " + instance.string()).exit_code, 0);
  const CommandResult refused = mrtt("solve --algorithm exhaustive " + instance.string());
  EXPECT_EQ(refused.exit_code, 3);
  EXPECT_NE(refused.err.find("6.23e+09 feasible assignments, above the limit of 1e+09; raise the limit with "
                             "--max-combinations, or use --algorithm optimal"),
            std::string::npos)
      << refused.err;
  EXPECT_EQ(mrtt("solve --algorithm exhaustive --max-combinations 100 " + instance.string()).exit_code, 3);
  const CommandResult all = mrtt("solve --algorithm all --max-combinations 100 " + instance.string());
  EXPECT_EQ(all.exit_code, 0);
  EXPECT_NE(all.out.find("skipped"), std::string::npos);
}

TEST_F(Cli, AttacksReportTheWorstCaseAndTheResilientAlgorithmsListBackups) {
  const fs::path instance = dir_ / "step.json";
  ASSERT_EQ(mrtt("random-instance --robots 8 --targets 3 --team-size 2 --seed 1 -o " + instance.string()).exit_code, 0);
  const CommandResult resilient = mrtt("solve --algorithm resilient-greedy --attacks 2 --format json " + instance.string());
  ASSERT_EQ(resilient.exit_code, 0) << resilient.err;
  const json result = json::parse(resilient.out);
  EXPECT_EQ(result["backups"].size(), 2u);  // N − n·M spares
  EXPECT_EQ(result["attack"].size(), 2u);
  EXPECT_EQ(result["attack_exact"], true);
  EXPECT_LE(result["robust_value"].get<double>(), result["value_no_failure"].get<double>());
  EXPECT_EQ(result["value_no_failure"], result["value"]);
  const json greedy = json::parse(mrtt("solve --attacks 1 --format json " + instance.string()).out);
  EXPECT_FALSE(greedy.contains("backups"));  // greedy leaves the spares idle
  EXPECT_EQ(greedy["attack"].size(), 1u);
  EXPECT_FALSE(json::parse(mrtt("solve --format json " + instance.string()).out).contains("robust_value"));
  const CommandResult text = mrtt("solve --algorithm backup-greedy --attacks 2 " + instance.string());
  EXPECT_NE(text.out.find("backup: robot "), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("attacks 2: robust value "), std::string::npos) << text.out;

  for (const std::string flags : {"--attacks -1", "--attacks two", "--max-evaluations 0"})
    EXPECT_EQ(mrtt("solve " + flags + " " + instance.string()).exit_code, 2) << flags;
  const CommandResult refused = mrtt("solve --algorithm robust-optimal --attacks 1 --max-evaluations 100 " + instance.string());
  EXPECT_EQ(refused.exit_code, 3);
  EXPECT_NE(refused.err.find("evaluations, above the limit of 100; raise the limit with --max-evaluations"), std::string::npos)
      << refused.err;
}

TEST_F(Cli, CompareShardsAndMerge) {
  const std::string base = "compare --preset paper-sufficient-small --trials 2 --targets 1:3 --algorithms greedy,optimal ";
  ASSERT_EQ(mrtt(base + "--out " + (dir_ / "single").string()).exit_code, 0);
  for (int k = 0; k < 2; ++k)
    ASSERT_EQ(mrtt(base + "--shard " + std::to_string(k) + "/2 --out " + (dir_ / ("s" + std::to_string(k))).string()).exit_code, 0);
  const CommandResult merged =
      mrtt("compare-merge " + (dir_ / "s0").string() + " " + (dir_ / "s1").string() + " --out " + (dir_ / "merged").string());
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  for (const std::string file : {"results.csv", "summary.md", "comparison.svg", "comparison.json"})
    EXPECT_TRUE(fs::exists(dir_ / "merged" / file)) << file;
  EXPECT_EQ(test::slurp(dir_ / "merged" / "comparison.svg"), test::slurp(dir_ / "single" / "comparison.svg"));

  EXPECT_EQ(mrtt(base + "--out " + (dir_ / "single").string()).exit_code, 4);  // exists, no --force
  for (const std::string bad : {"--shard 2/2", "--shard x", "--targets 5:1", "--targets a,b", "--algorithms greedy,magic",
                                "--preset nope"}) {
    const CommandResult r = mrtt("compare " + bad + " --out " + (dir_ / "bad").string());
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_FALSE(r.err.empty()) << bad;
  }
  EXPECT_EQ(mrtt("compare-merge " + (dir_ / "s0").string() + " --out " + (dir_ / "m2").string()).exit_code, 2);
}

TEST_F(Cli, CompareSweepsTheFailures) {
  const std::string base = "compare --preset resilient-small --trials 1 --targets 1 --algorithms greedy,backup-greedy ";
  const CommandResult run = mrtt(base + "--attacks 0,2 --out " + (dir_ / "attacks").string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string csv = test::slurp(dir_ / "attacks" / "results.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "targets,trial,algorithm,value,seconds,status,attacks,robust_value,attack_exact,attack,note");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5) << "each algorithm once per α:\n" << csv;
  const std::string summary = test::slurp(dir_ / "attacks" / "summary.md");
  EXPECT_NE(summary.find("N = 2·M + 2 robots"), std::string::npos) << "the preset's spare robots:\n" << summary;
  EXPECT_NE(summary.find("| 2 | backup-greedy |"), std::string::npos) << summary;
  for (const std::string bad : {"--attacks -1", "--attacks 1,x", "--attacks ,", "--spare-robots -1"}) {
    const CommandResult r = mrtt(base + bad + " --out " + (dir_ / "bad").string());
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_FALSE(r.err.empty()) << bad;
  }
}

TEST_F(Cli, MaxMemoryRefusesBeforeAllocatingAndGivesTheEstimate) {
  const fs::path instance = dir_ / "big.json";
  ASSERT_EQ(mrtt("random-instance --robots 40 --targets 10 --team-size 3 -o " + instance.string()).exit_code, 0);
  const CommandResult refused = mrtt("solve --max-memory 1M " + instance.string());
  EXPECT_EQ(refused.exit_code, 3);
  EXPECT_NE(refused.err.find("needs 2 MiB, above the limit of 1 MiB; raise the limit with --max-memory"),
            std::string::npos)
      << refused.err;
  EXPECT_EQ(mrtt("solve --max-memory 8M " + instance.string()).exit_code, 0);
  const CommandResult bad = mrtt("simulate --max-memory lots --out " + (dir_ / "never").string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--max-memory: expected a size"), std::string::npos) << bad.err;
  const CommandResult simulate = mrtt("simulate large --steps 100000000 --out " + (dir_ / "never").string());
  EXPECT_EQ(simulate.exit_code, 3);
  EXPECT_NE(simulate.err.find("need about"), std::string::npos) << simulate.err;
  EXPECT_FALSE(fs::exists(dir_ / "never"));
  const CommandResult compare = mrtt("compare --team-size 3 --targets 4 --trials 1 --max-memory 1K --out " + (dir_ / "cmp").string());
  EXPECT_EQ(compare.exit_code, 3);
  EXPECT_NE(compare.err.find("needs 19.8 KiB, above the limit of 1 KiB"), std::string::npos) << compare.err;
  EXPECT_FALSE(fs::exists(dir_ / "cmp" / "results.csv"));
}

TEST_F(Cli, TimeLimitIsPositiveSecondsOrLeftOut) {
  const fs::path instance = dir_ / "pairs.json";
  ASSERT_EQ(mrtt("random-instance --robots 6 --targets 3 --team-size 2 -o " + instance.string()).exit_code, 0);
  for (const std::string seconds : {"0", "-1"}) {
    const CommandResult refused = mrtt("solve --algorithm optimal --time-limit " + seconds + " " + instance.string());
    EXPECT_EQ(refused.exit_code, 2) << seconds;
    EXPECT_NE(refused.err.find("--time-limit: must be positive seconds"), std::string::npos) << refused.err;
    EXPECT_EQ(mrtt("compare --trials 1 --targets 1 --time-limit " + seconds + " --out " + (dir_ / "never").string())
                  .exit_code,
              2);
  }
  EXPECT_FALSE(fs::exists(dir_ / "never"));
  const CommandResult limited = mrtt("solve --algorithm optimal --format json --time-limit 60 " + instance.string());
  const CommandResult unlimited = mrtt("solve --algorithm optimal --format json " + instance.string());
  ASSERT_EQ(limited.exit_code, 0) << limited.err;
  ASSERT_EQ(unlimited.exit_code, 0) << unlimited.err;
  EXPECT_EQ(json::parse(limited.out)["value"], json::parse(unlimited.out)["value"]);
}

TEST_F(Cli, NeverOverwritesWithoutForce) {
  const fs::path existing = write("mine.json", "precious");
  const CommandResult refused = mrtt("random-instance --robots 2 --targets 1 --team-size 1 -o " + existing.string());
  EXPECT_EQ(refused.exit_code, 4);
  EXPECT_NE(refused.err.find("mine.json: file exists (use --force to overwrite)"), std::string::npos) << refused.err;
  EXPECT_EQ(test::slurp(existing), "precious");
  EXPECT_EQ(mrtt("random-instance --robots 2 --targets 1 --team-size 1 --force -o " + existing.string()).exit_code, 0);
  EXPECT_NO_THROW(read_instance_json(existing));
}

TEST_F(Cli, SimulateWithoutArgumentsRunsThePaperScenarioIntoOut) {
  const CommandResult run = mrtt("simulate --steps 20", dir_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const fs::path out = dir_ / "out" / "simulate" / "paper-sufficient";
  EXPECT_NE(run.out.find(out.lexically_relative(dir_).string()), std::string::npos) << "says where the outputs are:\n" << run.out;
  for (const char* file : {"steps.csv", "robots.csv", "summary.json", "snapshots.svg", "tracking.svg", "replay.html"})
    EXPECT_TRUE(fs::is_regular_file(out / file)) << file;
  const json summary = json::parse(test::slurp(out / "summary.json"));
  EXPECT_EQ(summary["steps"], 20);
  EXPECT_EQ(summary["scenario"]["robots"].size(), 4U);

  // A second run refuses the now non-empty directory, and replaces the outputs with --force.
  const std::string steps = test::slurp(out / "steps.csv");
  const CommandResult again = mrtt("simulate --steps 20 --seed 5 --out " + out.string());
  EXPECT_EQ(again.exit_code, 4);
  EXPECT_NE(again.err.find("--force"), std::string::npos) << again.err;
  EXPECT_EQ(test::slurp(out / "steps.csv"), steps);
  ASSERT_EQ(mrtt("simulate --steps 20 --seed 5 --force --out " + out.string()).exit_code, 0);
  EXPECT_NE(test::slurp(out / "steps.csv"), steps);
}

TEST_F(Cli, SimulateAScenarioFileWithOverrides) {
  const fs::path scenario = write("pair.yaml", R"(name: pair
robots: {count: 4, sensor: range}
targets:
  - {motion: circular, center: [10, 10], turn_rate: 0.2, speed: 1.2, phase: 0}
  - {motion: random_walk, position: [5, 5]}
tracker: {team_size: 2}
)");
  const CommandResult run = mrtt("simulate " + scenario.string() + " --algorithm random --steps 7 --threads 2 --out " +
                                 (dir_ / "run").string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json summary = json::parse(test::slurp(dir_ / "run" / "summary.json"));
  EXPECT_EQ(summary["scenario_name"], "pair");
  EXPECT_EQ(summary["algorithm"], "random");
  EXPECT_EQ(summary["steps"], 7);
}

// `simulate --trials K`: trials.csv against K single runs (the oracle, bit for bit), thread counts,
// shards merged by simulate-merge, and the refusals.
class CliTrials : public Cli {
 protected:
  void SetUp() override {
    Cli::SetUp();
    scenario_ = write("pair.yaml", R"(name: pair
robots: {count: 4, sensor: range}
targets:
  - {motion: circular, center: [10, 10], turn_rate: 0.2, speed: 1.2, phase: 0}
  - {motion: random_walk, position: [5, 5]}
tracker: {team_size: 2}
)");
  }
  /// `simulate pair.yaml --steps 12 --seed 3 extra --out dir/name`, which must succeed.
  void run(const std::string& extra, const std::string& name) const {
    const CommandResult r = mrtt("simulate " + scenario_.string() + " --steps 12 --seed 3 " + extra + " --out " + (dir_ / name).string());
    ASSERT_EQ(r.exit_code, 0) << extra << "\n" << r.err;
  }
  fs::path scenario_;
};

TEST_F(CliTrials, EachRowIsASingleRunsSummaryWithItsSeed) {
  run("--trials 3 --algorithm greedy,random", "trials");
  const std::string csv = test::slurp(dir_ / "trials" / "trials.csv");
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line,
            "trial,seed,algorithm,association,mean_trace,final_trace,mean_error,final_error,mean_gospa,track_switches,"
            "mean_delay,never_confirmed,undiscovered,discovered,mean_time_to_first_detection");
  int rows = 0;
  for (; std::getline(lines, line); ++rows) {
    std::vector<std::string> field;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) field.push_back(cell);
    ASSERT_TRUE(field.size() == 14u || field.size() == 15u) << line;  // an empty time to first detection ends the line
    EXPECT_EQ(field[10], "") << "no mean_delay: no target appears after the start";
    EXPECT_EQ(field[0], std::to_string(rows / 2));
    EXPECT_EQ(field[1], std::to_string(3 + rows / 2)) << "trial t runs seed + t";
    EXPECT_EQ(field[2], rows % 2 ? "random" : "greedy");
    EXPECT_EQ(field[3], "known") << "the scenario's own association";
    // The oracle: a single run of that seed and algorithm (its robots placed with that seed).
    const std::string single = "single-" + std::to_string(rows);
    const CommandResult r = mrtt("simulate " + scenario_.string() + " --steps 12 --seed " + field[1] + " --algorithm " + field[2] +
                                 " --out " + (dir_ / single).string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json summary = json::parse(test::slurp(dir_ / single / "summary.json"));
    const char* keys[] = {"mean_covariance_trace", "final_covariance_trace", "mean_estimation_error", "final_estimation_error"};
    for (int k = 0; k < 4; ++k) {
      double value = 0.0;
      const std::string& text = field[static_cast<std::size_t>(4 + k)];
      ASSERT_EQ(std::from_chars(text.data(), text.data() + text.size(), value).ec, std::errc{}) << text;
      EXPECT_EQ(value, summary[keys[k]].get<double>()) << keys[k] << ", bit for bit: " << line;
    }
  }
  EXPECT_EQ(rows, 6);
  const std::string md = test::slurp(dir_ / "trials" / "summary.md");
  EXPECT_NE(md.find("| greedy, known | 3 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| random, known | 3 |"), std::string::npos) << md;
  EXPECT_EQ(test::svg_tags(test::slurp(dir_ / "trials" / "trials.svg"), "<use class=\"marker\"").size(), 6u);
  // Without --algorithm, the scenario's own: the rows name it.
  run("--trials 1", "own");
  EXPECT_NE(test::slurp(dir_ / "own" / "trials.csv").find("\n0,3,greedy,known,"), std::string::npos);
}

TEST_F(CliTrials, EachAssociationRunsOnEveryTrialWithItsGospa) {
  run("--trials 2 --association gnn,known,jpda", "tracking");
  const std::string csv = test::slurp(dir_ / "tracking" / "trials.csv");
  for (const std::string association : {"gnn", "known", "jpda"})
    for (const std::string trial : {"0,3,", "1,4,"})
      EXPECT_NE(csv.find("\n" + trial + "greedy," + association + ","), std::string::npos) << association << "\n" << csv;
  // The gnn row's mean GOSPA is a single run's (summary.json's detections block), bit for bit.
  const CommandResult r = mrtt("simulate " + scenario_.string() + " --steps 12 --seed 4 --association gnn --out " +
                               (dir_ / "single").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double gospa = json::parse(test::slurp(dir_ / "single" / "summary.json"))["detections"]["mean_gospa"].get<double>();
  const std::size_t row = csv.find("\n1,4,greedy,gnn,");
  std::vector<std::string> field;
  std::stringstream cells(csv.substr(row + 1, csv.find('\n', row + 1) - row - 1));
  for (std::string cell; std::getline(cells, cell, ',');) field.push_back(cell);
  ASSERT_GE(field.size(), 9u);
  double value = 0.0;
  ASSERT_EQ(std::from_chars(field[8].data(), field[8].data() + field[8].size(), value).ec, std::errc{}) << field[8];
  EXPECT_EQ(value, gospa) << "bit for bit";
  const std::string md = test::slurp(dir_ / "tracking" / "summary.md");
  EXPECT_NE(md.find("| greedy, jpda | 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("track switches"), std::string::npos) << md;
}

TEST_F(CliTrials, ThreadCountAndShardsChangeNoByte) {
  run("--trials 5 --algorithm greedy,random --threads 1", "one");
  run("--trials 5 --algorithm greedy,random --threads 2", "two");
  std::string shards;
  for (int k = 0; k < 3; ++k) {
    run("--trials 5 --algorithm greedy,random --threads 2 --shard " + std::to_string(k) + "/3", "s" + std::to_string(k));
    shards += " " + (dir_ / ("s" + std::to_string(k))).string();
  }
  const CommandResult merged = mrtt("simulate-merge" + shards + " --out " + (dir_ / "merged").string());
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  for (const std::string file : {"trials.csv", "summary.md", "trials.svg", "trials.json"}) {
    EXPECT_EQ(test::slurp(dir_ / "two" / file), test::slurp(dir_ / "one" / file)) << file;
    EXPECT_EQ(test::slurp(dir_ / "merged" / file), test::slurp(dir_ / "one" / file)) << file;
  }
  EXPECT_EQ(test::count(test::slurp(dir_ / "s1" / "trials.csv"), "\n"), 1u + 2 * 2) << "trials 1 and 4, each twice";
  // A shard missing, given twice, or of another run.
  EXPECT_EQ(mrtt("simulate-merge " + (dir_ / "s0").string() + " " + (dir_ / "s1").string() + " --out " + (dir_ / "m2").string()).exit_code, 2);
  run("--trials 4 --algorithm greedy,random --shard 2/3", "other");
  const CommandResult other = mrtt("simulate-merge " + (dir_ / "s0").string() + " " + (dir_ / "s1").string() + " " +
                                   (dir_ / "other").string() + " --out " + (dir_ / "m3").string());
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.err.find("are of different runs"), std::string::npos) << other.err;
  EXPECT_FALSE(fs::exists(dir_ / "m2"));
  EXPECT_FALSE(fs::exists(dir_ / "m3"));
}

TEST_F(CliTrials, BadTrialsAndShardValuesExit2NamingTheOption) {
  const std::map<std::string, std::string> cases = {
      {"--trials 0", "--trials"},           {"--trials 100001", "--trials"},     {"--trials -1", "--trials"},
      {"--trials nan", "--trials"},         {"--trials 1.5", "--trials"},        {"--trials x", "--trials"},
      {"--trials 3 --shard nan/3", "--shard"}, {"--trials 3 --shard -1/3", "--shard"}, {"--trials 3 --shard 3/3", "--shard"},
      {"--trials 3 --shard 1/0", "--shard"},   {"--trials 3 --shard x", "--shard"},    {"--trials 3 --shard 1/3x", "--shard"},
      {"--trials 3 --shard 1/-3", "--shard"},  {"--trials 3 --shard /3", "--shard"},   {"--trials 3 --shard 1/99999999999", "--shard"},
      {"--shard 0/2", "--shard"},              {"--algorithm greedy,random", "--algorithm"},
      {"--trials 2 --algorithm greedy,magic", "--algorithm"}, {"--trials 2 --algorithm greedy,", "--algorithm"},
      {"--association gnn,jpda", "--association"},          {"--trials 2 --association gnn,magic", "--association"},
      {"--trials 2 --association gnn,", "--association"},   {"--trials 2 --association ,", "--association"},
  };
  for (const auto& [flags, option] : cases) {
    const CommandResult r = mrtt("simulate " + scenario_.string() + " --steps 2 " + flags + " --out " + (dir_ / "never").string());
    EXPECT_EQ(r.exit_code, 2) << flags;
    EXPECT_NE(r.err.find(option), std::string::npos) << flags << "\n" << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "never")) << flags;
  }
  // An algorithm the scenario cannot run (a bound) is refused before any trial, naming the scenario file.
  const CommandResult bound =
      mrtt("simulate " + scenario_.string() + " --trials 2 --algorithm greedy,relaxed-hungarian --out " + (dir_ / "never").string());
  EXPECT_EQ(bound.exit_code, 2);
  EXPECT_NE(bound.err.find("pair.yaml"), std::string::npos) << bound.err;
  EXPECT_FALSE(fs::exists(dir_ / "never"));
}

TEST_F(Cli, SimulateBadScenariosExitWithCode2AndSayWhere) {
  const std::map<std::string, std::string> cases = {
      {"robots: [{pose: [1, 2, 0]}]\ntargets: [{motion: random_walk, position: [5, 5]}]\ndt: fast\n", "bad.yaml:3"},
      {"robots: [{pose: [1, 2, 0]}]\ntargets: [{motion: random_walk, position: [5, 5]}]\nspeed: 3\n", "speed"},
      {"robots: [{pose: [1, 2, 0]}]\ntargets: [{motion: orbit, position: [5, 5]}]\n", "orbit"},
      {"robots: [{pose: [1, 2]}]\ntargets: [{motion: random_walk, position: [5, 5]}]\n", "pose"},
      {"robots: [{pose: [1, 2, 0]}]\ntargets: [{motion: random_walk, position: [5, 5]}\n", "bad.yaml:"},
      // Detections (DESIGN.md §9): each bad setting named with its line.
      {"world: {width: 9, height: 9, detection_probability: 0}\nrobots: [{pose: [1, 2, 0]}]\n"
       "targets: [{motion: random_walk, position: [5, 5]}]\ntracker: {association: gnn}\n",
       "bad.yaml:1: world.detection_probability"},
      {"world: {width: 9, height: 9, detection_probability: 1.5}\nrobots: [{pose: [1, 2, 0]}]\n"
       "targets: [{motion: random_walk, position: [5, 5]}]\ntracker: {association: gnn}\n",
       "world.detection_probability"},
      {"world: {width: 9, height: 9, clutter_rate: -1}\nrobots: [{pose: [1, 2, 0]}]\n"
       "targets: [{motion: random_walk, position: [5, 5]}]\ntracker: {association: gnn}\n",
       "world.clutter_rate"},
      {"robots: [{pose: [1, 2, 0]}]\ntargets: [{motion: random_walk, position: [5, 5]}]\n"
       "tracker: {association: gnn, confirm: [3, 2]}\n",
       "tracker.confirm"},
      {"robots: [{pose: [1, 2, 0]}]\ntargets: [{motion: random_walk, position: [5, 5]}]\ntracker: {association: psychic}\n",
       "psychic"},
  };
  for (const auto& [yaml, expected] : cases) {
    const fs::path scenario = write("bad.yaml", yaml);
    const CommandResult run = mrtt("simulate " + scenario.string() + " --out " + (dir_ / "never").string());
    EXPECT_EQ(run.exit_code, 2) << yaml;
    EXPECT_NE(run.err.find(expected), std::string::npos) << yaml << "\n" << run.err;
    EXPECT_FALSE(fs::exists(dir_ / "never")) << "nothing written for a bad scenario";
  }
  const CommandResult unknown = mrtt("simulate no-such-scenario");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("paper-limited"), std::string::npos) << "lists the shipped scenarios:\n" << unknown.err;
  EXPECT_EQ(mrtt("simulate --algorithm magic").exit_code, 2);
}

/// tracks.csv's rows, each split at its commas.
std::vector<std::vector<std::string>> csv_rows(const std::string& csv) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);  // the header
  while (std::getline(lines, line)) {
    std::vector<std::string> fields;
    std::istringstream cells(line + ",");
    for (std::string cell; std::getline(cells, cell, ',');) fields.push_back(cell);
    rows.push_back(fields);
  }
  return rows;
}

TEST_F(Cli, TrackGivesTheTracksOfTheLibraryCalledDirectly) {
  // The oracle: Tracker::step on the recorded scans in memory, with the settings set in code.
  AssociationSettings settings;
  settings.detection.probability = 0.9;
  settings.clutter_rate = 1.0;
  settings.noise = {{0.0025, 0.0}, {0.0025, 0.0}};
  settings.dt = 0.5;
  settings.birth_model.process_noise = 0.1 * Eigen::Matrix2d::Identity();
  settings.confirm_hits = 2;
  settings.confirm_steps = 3;
  settings.miss_limit = 3;
  const KnownTarget known{{{10.0, 10.0}, Eigen::Matrix2d::Identity()}, {RandomWalk{}, 0.1 * Eigen::Matrix2d::Identity()}};
  const fs::path tracker_file = write("tracker.json", R"({"detection_probability": 0.9, "clutter_rate": 1,
      "sensor_noise": {"range": {"base": 0.0025, "per_meter": 0}, "bearing": {"base": 0.0025, "per_meter": 0}}, "dt": 0.5,
      "birth_model": {"process_noise": [[0.1, 0], [0, 0.1]]}, "confirm": [2, 3], "miss_limit": 3,
      "targets": [{"mean": [10, 10], "covariance": [[1, 0], [0, 1]], "process_noise": [[0.1, 0], [0, 0.1]]}]})");
  std::mt19937_64 rng(23);
  const std::vector<ScanStep> steps = test::random_recorded_scans(rng, 12, 4, 5, 0.5);
  const fs::path scans_file = write("scans.jsonl", scans_to_jsonl(steps));
  for (const Association association : {Association::gnn, Association::jpda}) {
    const std::string name(to_string(association));
    const CommandResult run = mrtt("track " + scans_file.string() + " --tracker " + tracker_file.string() +
                                   " --association " + name + " --out " + (dir_ / name).string());
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_NE(run.out.find("48 scans in 12 steps"), std::string::npos) << run.out;
    const auto rows = csv_rows(test::slurp(dir_ / name / "tracks.csv"));

    settings.association = association;
    Tracker tracker(settings, {known});
    std::size_t row = 0;
    int confirmed = 0;
    for (std::size_t k = 0; k < steps.size(); ++k) {
      const TrackerStepReport report = tracker.step(steps[k].stamp, steps[k].scans);
      std::vector<Track> expected = tracker.tracks();
      expected.insert(expected.end(), report.deleted.begin(), report.deleted.end());
      std::sort(expected.begin(), expected.end(), [](const Track& a, const Track& b) { return a.id < b.id; });
      for (const Track& track : expected) {
        ASSERT_LT(row, rows.size()) << name;
        const std::vector<std::string>& r = rows[row++];
        ASSERT_EQ(r.size(), 10u);
        EXPECT_EQ(r[0], std::to_string(k));
        EXPECT_EQ(std::strtod(r[1].c_str(), nullptr), steps[k].stamp);
        EXPECT_EQ(r[2], std::to_string(track.id));
        EXPECT_EQ(r[3], to_string(track.status));
        EXPECT_EQ(std::strtod(r[4].c_str(), nullptr), track.estimate.mean.x()) << name << " step " << k;
        EXPECT_EQ(std::strtod(r[5].c_str(), nullptr), track.estimate.mean.y());
        EXPECT_EQ(std::strtod(r[6].c_str(), nullptr), track.estimate.covariance(0, 0));
        EXPECT_EQ(std::strtod(r[7].c_str(), nullptr), track.estimate.covariance(0, 1));
        EXPECT_EQ(std::strtod(r[8].c_str(), nullptr), track.estimate.covariance(1, 1));
        EXPECT_EQ(r[9], "") << "no truth, no paired target";
        confirmed += track.status == TrackStatus::confirmed && track.id > 0;
      }
    }
    EXPECT_EQ(row, rows.size()) << name;
    EXPECT_GT(confirmed, 0) << name << ": tracks were found, not only the known target";
  }
}

TEST_F(Cli, TrackRefusesBadInputWithCode2AndSaysWhere) {
  const std::string good = R"({"stamp": 1, "pose": [0, 0, 0], "sensor": {"kind": "bearing"}, "detections": [[0.5]]})";
  write("tracker.json", R"({"confirm": [3, 2]})");
  const struct {
    std::string scans, flags, error;
  } cases[] = {
      {good + "\n" + R"({"stamp": 1, "pose": [0, 0, 0], "sensor": {"kind": "bearing"}, "detections": [[0.5, 1]]})",
       "", "scans.jsonl:2: detections[0]: a bearing sensor measures 1 values, got 2"},
      {good + "\n" + R"({"stamp": 0, "pose": [0, 0, 0], "sensor": {"kind": "bearing"}, "detections": []})", "",
       "scans.jsonl:2: stamp: before the previous line's 1, got 0"},
      {good + "\n" + R"({"stamp": 2, "pose": [0, 0, 0], "sensor": {"kind": "bearing"}, "detections": [], "seen": 1})", "",
       "scans.jsonl:2: seen: unknown key"},
      {good, "--tracker " + (dir_ / "tracker.json").string(), "tracker.json: confirm: must be [M, N] with 1 <= M <= N, got [3, 2]"},
      {good, "--clutter-rate -1", "--clutter-rate: must be finite and >= 0"},
      {good, "--clutter-rate nan", "--clutter-rate: must be finite and >= 0"},
      {good, "--detection-probability 1.5", "--detection-probability: must be in (0, 1], got 1.5"},
      {good, "--detection-probability 0", "--detection-probability: must be > 0, got 0"},
      {good, "--association known", "--association: unknown association \"known\" (expected gnn or jpda)"},
  };
  for (const auto& c : cases) {
    const fs::path scans = write("scans.jsonl", c.scans + "\n");
    const CommandResult run = mrtt("track " + scans.string() + " " + c.flags + " --out " + (dir_ / "never").string());
    EXPECT_EQ(run.exit_code, 2) << c.error;
    EXPECT_NE(run.err.find(c.error), std::string::npos) << c.error << "\n" << run.err;
    EXPECT_FALSE(fs::exists(dir_ / "never")) << "nothing written for bad input";
  }
  EXPECT_EQ(mrtt("track " + (dir_ / "missing.jsonl").string() + " --out " + (dir_ / "never").string()).exit_code, 4);
}

TEST_F(Cli, TrackNeverOverwritesTracksWithoutForce) {
  const fs::path scans =
      write("scans.jsonl", R"({"stamp": 0, "pose": [0, 0, 0], "sensor": {"kind": "range_bearing"}, "detections": [[3, 0.5]]})");
  fs::create_directories(dir_ / "out");
  write("out/tracks.csv", "precious");
  const CommandResult refused = mrtt("track " + scans.string() + " --out " + (dir_ / "out").string());
  EXPECT_EQ(refused.exit_code, 4);
  EXPECT_NE(refused.err.find("tracks.csv: file exists (use --force to overwrite)"), std::string::npos) << refused.err;
  EXPECT_EQ(test::slurp(dir_ / "out/tracks.csv"), "precious");
  ASSERT_EQ(mrtt("track " + scans.string() + " --force --out " + (dir_ / "out").string()).exit_code, 0);
  EXPECT_EQ(csv_rows(test::slurp(dir_ / "out/tracks.csv")).size(), 1u);
  // Without --out: out/track/<the scans file's name> in the working directory.
  ASSERT_EQ(mrtt("track " + scans.string(), dir_).exit_code, 0);
  EXPECT_TRUE(fs::exists(dir_ / "out/track/scans/tracks.csv"));
}

TEST_F(Cli, SimulateTakesAFileOfAShippedScenariosNameOverTheShippedOne) {
  write("failures", "name: mine\nrobots: {count: 2}\ntargets: [{motion: random_walk, position: [5, 5]}]\n");
  const CommandResult run = mrtt("simulate failures --steps 2 --out " + (dir_ / "run").string(), dir_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(json::parse(test::slurp(dir_ / "run" / "summary.json"))["scenario_name"], "mine");
}

/// Shell lines that wait until process $pid is mrtt (not the shell's child before its exec, which
/// may hold signals blocked for a moment) and blocks SIGINT and SIGTERM (0x4002 in its SigBlk
/// mask: the CLI's InterruptWatcher is on), or has ended. A signal sent earlier kills it
/// unannounced, so a test that signals after a fixed sleep passes or fails by how fast it started.
const std::string wait_until_watching =
    "until m=$(sed -n \"s/^SigBlk:[[:space:]]*//p\" /proc/$pid/status 2>/dev/null); "
    "[ \"$(cat /proc/$pid/comm 2>/dev/null)\" = mrtt ] && [ -n \"$m\" ] && [ $((0x$m & 16386)) -eq 16386 ] || "
    "! kill -0 $pid 2>/dev/null; do sleep 0.05; done; ";

TEST_F(Cli, SimulateStopsCleanlyOnSigintAndKeepsTheStepsDone) {
  // A run far too long to finish; SIGINT once it watches for it, then after a second. The shell
  // waits for it and reports its status.
  const fs::path out = dir_ / "run";
  const std::string command = "sh -c '" + std::string(MRTT_CLI) + " simulate large --steps 1000000 --max-memory 1T --out " +
                              out.string() + " 2>" + (dir_ / "stderr").string() + " & pid=$!; " + wait_until_watching +
                              "sleep 1; kill -INT $pid; wait $pid'";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130) << test::slurp(dir_ / "stderr");
  const std::string err = test::slurp(dir_ / "stderr");
  EXPECT_NE(err.find("SIGINT: stopped after step"), std::string::npos) << err;
  const json summary = json::parse(test::slurp(out / "summary.json"));
  const int completed = summary["steps_completed"];
  EXPECT_GE(completed, 0);  // how many steps a second holds is the scheduler's; the rows must match it
  EXPECT_LT(completed, 1000000);
  EXPECT_EQ(summary["steps"], 1000000);
  const std::string steps = test::slurp(out / "steps.csv");
  EXPECT_EQ(std::count(steps.begin(), steps.end(), '\n'), 1 + (completed + 1) * 25) << "complete rows for steps 0..k";
  for (const char* file : {"robots.csv", "snapshots.svg", "tracking.svg", "replay.html"})
    EXPECT_TRUE(fs::is_regular_file(out / file)) << file;
}

TEST_F(Cli, CompareWritesNothingWhenInterrupted) {
  const fs::path out = dir_ / "cmp";
  const std::string command = "sh -c '" + std::string(MRTT_CLI) + " compare --team-size 2 --targets 20:25 --trials 1000 " +
                              "--algorithms greedy --out " + out.string() + " 2>" + (dir_ / "stderr").string() +
                              " & pid=$!; " + wait_until_watching + "kill -TERM $pid; wait $pid'";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 143) << test::slurp(dir_ / "stderr");
  EXPECT_NE(test::slurp(dir_ / "stderr").find("SIGTERM: stopped after"), std::string::npos) << test::slurp(dir_ / "stderr");
  EXPECT_FALSE(fs::exists(out / "results.csv"));
}

// Issue 30: SIGTERM waited for the trial under way (here an exhaustive search of 8·10¹⁰
// assignments, hours). The protocol: the trial gives up at its next check and the command exits
// 143 having written nothing, as no trial finished; a watchdog turns a hang into exit 137.
TEST_F(Cli, CompareStopsTheTrialUnderWayOnSigterm) {
  const fs::path out = dir_ / "cmp";
  const std::string command = "sh -c '" + std::string(MRTT_CLI) + " compare --algorithms exhaustive --team-size 2 --targets 8 " +
                              "--trials 1 --max-combinations 1e300 --out " + out.string() + " 2>" + (dir_ / "stderr").string() +
                              " & pid=$!; (sleep 300; kill -KILL $pid) >/dev/null 2>&1 </dev/null & watchdog=$!; " + wait_until_watching + "kill -TERM $pid; wait $pid; " +
                              "code=$?; kill $watchdog; exit $code'";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  const std::string err = test::slurp(dir_ / "stderr");
  EXPECT_EQ(WEXITSTATUS(status), 143) << err;
  EXPECT_NE(err.find("SIGTERM: stopped after 0 of 1 trials; nothing written"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out / "results.csv"));
}

// Issue 30: the exact attack's default limit let C(40, 10) removal sets run for 110 s. The
// default (10⁶ sets) falls back to the greedy attack and says so; --max-removal-sets raises it.
TEST_F(Cli, TheAttackSaysWhenItFellBackToTheGreedyAttack) {
  const fs::path instance = dir_ / "step.json";
  ASSERT_EQ(mrtt("random-instance --robots 50 --targets 50 --team-size 1 --seed 4 -o " + instance.string()).exit_code, 0);
  const CommandResult text = mrtt("solve --attacks 5 " + instance.string());  // C(50, 5) = 2.1·10⁶ sets
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("(greedy attack, an upper bound)"), std::string::npos) << text.out;
  EXPECT_EQ(json::parse(mrtt("solve --attacks 5 --format json " + instance.string()).out)["attack_exact"], false);
  EXPECT_EQ(json::parse(mrtt("solve --attacks 5 --max-removal-sets 1e7 --format json " + instance.string()).out)["attack_exact"],
            true);
  for (const std::string flag : {"--max-removal-sets", "--max-combinations", "--max-evaluations"}) {
    const CommandResult nan = mrtt("solve --attacks 1 " + flag + " nan " + instance.string());
    EXPECT_EQ(nan.exit_code, 2) << flag;
    EXPECT_NE(nan.err.find(flag + ": must be > 0, got nan"), std::string::npos) << nan.err;
  }
}

/// A row of the table "What a careless user tries" in docs/robustness.md.
struct TableRow {
  std::string command, message;
  int exit_code;
};

/// The table's rows, read from the document so that it and the test cannot drift apart.
std::vector<TableRow> robustness_table() {
  std::ifstream doc(MRTT_SOURCE_DIR "/docs/robustness.md");
  const auto unquote = [](std::string cell) {
    cell.erase(0, cell.find_first_not_of(' '));
    cell.erase(cell.find_last_not_of(' ') + 1);
    return cell.size() >= 2 && cell.front() == '`' && cell.back() == '`' ? cell.substr(1, cell.size() - 2) : cell;
  };
  std::vector<TableRow> rows;
  bool in_table = false;
  for (std::string line; std::getline(doc, line);) {
    if (line.starts_with("## ")) in_table = line == "## What a careless user tries";
    if (!in_table || !line.starts_with("| ")) continue;
    std::vector<std::string> cells{""};
    for (std::size_t k = 1; k < line.size(); ++k) {
      if (line.compare(k, 2, "\\|") == 0) {
        cells.back() += '|';  // a pipe inside a command
        ++k;
      } else if (line[k] == '|') {
        cells.emplace_back();
      } else {
        cells.back() += line[k];
      }
    }
    if (line.starts_with("| what was tried |") || line.starts_with("|---")) continue;  // the header and its rule
    // Any other line is a row: one that does not parse is kept, with an exit code no command has,
    // so that its test fails instead of the row going untested.
    const bool parses = cells.size() == 5 && unquote(cells[1]).size() < cells[1].size() &&
                        cells[3].find_first_not_of(" 0123456789") == std::string::npos && cells[3].find_first_of("0123456789") != std::string::npos;
    rows.push_back(parses ? TableRow{unquote(cells[1]), unquote(cells[2]), std::stoi(cells[3])} : TableRow{line, "a malformed row", -1});
  }
  return rows;
}

class RobustnessTable : public ::testing::TestWithParam<TableRow> {};

TEST_P(RobustnessTable, SaysWhatIsWrongWithTheRightExitCode) {
  const TableRow& row = GetParam();
  const fs::path dir = fs::temp_directory_path() / ("mrtt-robustness-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "adir");
  std::ofstream(dir / "afile") << "a file, not a directory\n";
  std::ofstream(dir / "empty.json");
  std::ofstream(dir / "empty.yaml");
  RandomInstanceOptions step;
  step.targets = 2;
  std::ofstream(dir / "step.json") << instance_to_json(random_instance(step));
  std::ofstream(dir / "scenario.yaml") << "robots: {count: 2}\ntargets: [{motion: random_walk, position: [5, 5]}]\n";
  std::ofstream(dir / "run.sh") << "set -o pipefail\nPATH=" << fs::path(MRTT_CLI).parent_path().string()
                                << ":$PATH\ncd " << dir.string() << "\n" << row.command << "\n";
  const int status = std::system(("bash " + (dir / "run.sh").string() + " 2>" + (dir / "stderr").string()).c_str());
  const std::string err = test::slurp(dir / "stderr");
  fs::remove_all(dir);
  ASSERT_TRUE(WIFEXITED(status)) << row.command;
  EXPECT_EQ(WEXITSTATUS(status), row.exit_code) << row.command << "\n" << err;
  if (row.message.empty())
    EXPECT_EQ(err, "") << row.command;
  else
    EXPECT_NE(err.find(row.message), std::string::npos) << row.command << "\nsays: " << err;
}

INSTANTIATE_TEST_SUITE_P(Cli, RobustnessTable, ::testing::ValuesIn(robustness_table()),
                         [](const ::testing::TestParamInfo<TableRow>& info) { return "row" + std::to_string(info.index + 1); });

// Every line of the table is a row that runs: as many rows as the section has table lines after
// its header and rule, each with a command and an exit code.
TEST(RobustnessTableDocument, HasItsRows) {
  std::ifstream doc(MRTT_SOURCE_DIR "/docs/robustness.md");
  std::size_t table_lines = 0;
  bool in_table = false;
  for (std::string line; std::getline(doc, line);) {
    if (line.starts_with("## ")) in_table = line == "## What a careless user tries";
    if (in_table && line.starts_with("|")) ++table_lines;
  }
  const std::vector<TableRow> rows = robustness_table();
  ASSERT_GE(table_lines, 2u);
  EXPECT_EQ(rows.size(), table_lines - 2);
  for (const TableRow& row : rows) {
    EXPECT_FALSE(row.command.empty());
    EXPECT_TRUE(row.exit_code >= 0 && row.exit_code <= 255) << row.command;
  }
}

}  // namespace
}  // namespace mrtt
