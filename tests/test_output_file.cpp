#include "mrtt/format/output_file.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"

#include <fstream>
#include <sstream>

#include "mrtt/error.hpp"

namespace mrtt {
namespace {


TEST(OutputFile, WritesAndNeverClobbersWithoutPermission) {
  const auto dir = std::filesystem::temp_directory_path() / ("mrtt-output-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto path = dir / "result.json";
  write_output_file(path, "first", false);
  EXPECT_EQ(test::slurp(path), "first");
  try {
    write_output_file(path, "second", false);
    ADD_FAILURE() << "replaced an existing file";
  } catch (const IoError& error) {
    EXPECT_EQ(error.path(), path.string());
    EXPECT_EQ(error.code(), std::errc::file_exists);
  }
  EXPECT_EQ(test::slurp(path), "first");
  write_output_file(path, "second", true);
  EXPECT_EQ(test::slurp(path), "second");
  try {
    write_output_file(dir / "missing" / "x.json", "x", false);
    ADD_FAILURE() << "wrote into a missing directory";
  } catch (const IoError& error) {
    EXPECT_EQ(error.code(), std::errc::no_such_file_or_directory) << error.what();
  }
  // No temporary file is left behind.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator{}), 1);
  std::filesystem::remove_all(dir);
}

// Issue 30, item 17: a dangling link was replaced without --force; a directory where an output
// goes failed only after the files before it were replaced; a failed write gave no reason.
TEST(OutputFile, ADanglingLinkCountsAsAFileAndADirectoryIsRefusedBeforeAnythingIsWritten) {
  namespace fs = std::filesystem;
  const auto dir = fs::temp_directory_path() / ("mrtt-output-set-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::remove_all(dir);
  fs::create_directories(dir / "replay.html");
  fs::create_symlink(dir / "nowhere", dir / "link.json");
  try {
    write_output_file(dir / "link.json", "x", false);
    ADD_FAILURE() << "replaced a dangling link without permission";
  } catch (const IoError& error) {
    EXPECT_EQ(error.code(), std::errc::file_exists);
  }
  EXPECT_TRUE(fs::is_symlink(dir / "link.json"));
  write_output_file(dir / "link.json", "x", true);  // with permission the link itself is replaced
  EXPECT_FALSE(fs::is_symlink(dir / "link.json"));
  EXPECT_FALSE(fs::exists(dir / "nowhere"));

  std::ofstream(dir / "a.csv") << "old";
  try {
    write_output_files({{dir / "a.csv", "new"}, {dir / "replay.html", "page"}}, true);
    ADD_FAILURE() << "wrote over a directory";
  } catch (const IoError& error) {
    EXPECT_EQ(error.code(), std::errc::is_a_directory);
    EXPECT_EQ(error.path(), (dir / "replay.html").string());
  }
  EXPECT_EQ(test::slurp(dir / "a.csv"), "old");
  // A write that fails (here: no such directory) names the reason and changes none of the set.
  try {
    write_output_files({{dir / "a.csv", "new"}, {dir / "missing" / "b.csv", "b"}}, true);
    ADD_FAILURE() << "wrote into a missing directory";
  } catch (const IoError& error) {
    EXPECT_NE(std::string(error.what()).find("No such file or directory"), std::string::npos) << error.what();
  }
  EXPECT_EQ(test::slurp(dir / "a.csv"), "old");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 3);  // no temporary left
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mrtt
