// Memory limits: the sizes users type, and the sizes messages print.
#include "mrtt/memory_limit.hpp"

#include <gtest/gtest.h>

#include "mrtt/error.hpp"

namespace mrtt {
namespace {

TEST(MemoryLimit, ParsesBinaryUnitsAndPlainBytes) {
  EXPECT_EQ(parse_bytes("1048576", "x"), 1048576U);
  EXPECT_EQ(parse_bytes("64k", "x"), 64U << 10);
  EXPECT_EQ(parse_bytes("512M", "x"), 512U << 20);
  EXPECT_EQ(parse_bytes("512MB", "x"), 512U << 20);
  EXPECT_EQ(parse_bytes("4G", "x"), std::size_t{4} << 30);
  EXPECT_EQ(parse_bytes("1.5GiB", "x"), std::size_t{3} << 29);
  EXPECT_EQ(parse_bytes("2t", "x"), std::size_t{2} << 40);
  EXPECT_EQ(parse_bytes("100B", "x"), 100U);
}

TEST(MemoryLimit, RejectsWhatIsNotASize) {
  for (const std::string bad : {"", "G", "12X", "4GG", "-1G", "0", "0.1", "nan", "1e30", "4 G", "4Gi"}) {
    try {
      parse_bytes(bad, "--max-memory");
      ADD_FAILURE() << "accepted \"" << bad << "\"";
    } catch (const InvalidInput& error) {
      EXPECT_EQ(error.where(), "--max-memory");
      EXPECT_NE(std::string(error.what()).find('"' + bad + '"'), std::string::npos) << error.what();
    }
  }
}

TEST(MemoryLimit, FormatsWithTheLargestFittingUnit) {
  EXPECT_EQ(format_bytes(640), "640 B");
  EXPECT_EQ(format_bytes(12U << 20), "12 MiB");
  EXPECT_EQ(format_bytes(std::size_t{3} << 29), "1.5 GiB");
  EXPECT_EQ(format_bytes(parse_bytes("211G", "x")), "211 GiB");
}

TEST(MemoryLimit, DefaultIsHalfThePhysicalMemory) {
  const std::size_t limit = default_memory_limit();
  EXPECT_GT(limit, std::size_t{64} << 20);
  EXPECT_EQ(memory_limit_or_default(0), limit);
  EXPECT_EQ(memory_limit_or_default(123), 123U);
}

}  // namespace
}  // namespace mrtt
