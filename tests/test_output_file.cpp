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

}  // namespace
}  // namespace mrtt
