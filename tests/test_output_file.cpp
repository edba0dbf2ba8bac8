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
  EXPECT_THROW(write_output_file(path, "second", false), InvalidInput);
  EXPECT_EQ(test::slurp(path), "first");
  write_output_file(path, "second", true);
  EXPECT_EQ(test::slurp(path), "second");
  EXPECT_THROW(write_output_file(dir / "missing" / "x.json", "x", false), InvalidInput);
  // No temporary file is left behind.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator{}), 1);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace mrtt
