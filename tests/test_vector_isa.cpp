#include "mrtt/vector_isa.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <optional>
#include <set>
#include <sstream>
#include <string>

#include "mrtt/assign/bounds.hpp"
#include "mrtt/error.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

/// Restores the process-wide choice when a test ends.
struct IsaGuard {
  VectorIsa saved = vector_isa();
  ~IsaGuard() { set_vector_isa(saved); }
};

/// The processor's feature flags as the kernel reports them (the first "flags" line of
/// /proc/cpuinfo): a second opinion on what the CPUID checks in supported() find.
std::optional<std::set<std::string>> cpu_flags() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);)
    if (line.starts_with("flags")) {
      std::istringstream words(line.substr(line.find(':') + 1));
      return std::set<std::string>{std::istream_iterator<std::string>(words), std::istream_iterator<std::string>()};
    }
  return std::nullopt;
}

TEST(VectorIsa, StartsWithTheWidestTheProcessorReportsAndRefusesWhatItLacks) {
  EXPECT_TRUE(supported(VectorIsa::portable));
  const std::optional<std::set<std::string>> flags = cpu_flags();
  if (!flags) GTEST_SKIP() << "no /proc/cpuinfo flags to compare with";
  const bool avx2 = flags->contains("avx2"), avx512 = flags->contains("avx512f");
  EXPECT_EQ(supported(VectorIsa::avx2), avx2);
  EXPECT_EQ(supported(VectorIsa::avx512), avx512);
  EXPECT_EQ(vector_isa(), avx512 ? VectorIsa::avx512 : avx2 ? VectorIsa::avx2 : VectorIsa::portable);
  EXPECT_EQ(to_string(VectorIsa::portable), "portable");
  EXPECT_EQ(to_string(VectorIsa::avx2), "avx2");
  EXPECT_EQ(to_string(VectorIsa::avx512), "avx512");
  const IsaGuard guard;
  set_vector_isa(VectorIsa::portable);
  EXPECT_EQ(vector_isa(), VectorIsa::portable);
  for (VectorIsa isa : {VectorIsa::avx2, VectorIsa::avx512})
    if (!supported(isa)) {
      EXPECT_THROW(set_vector_isa(isa), Unsupported);
    }
}

TEST(VectorIsa, EveryInstructionSetGivesBitwiseIdenticalResults) {
  const IsaGuard guard;
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 1 + trial % 3, targets = 1 + trial % 20;
    const Instance instance =
        test::random_test_instance(rng, n + 4, targets, n, static_cast<Metric>(trial / 3 % 3));
    set_vector_isa(VectorIsa::portable);
    const QualityTable portable = build_quality_table(instance);
    const Assignment portable_bound = relaxed_hungarian(instance);
    for (VectorIsa isa : {VectorIsa::avx2, VectorIsa::avx512}) {
      if (!supported(isa)) continue;
      set_vector_isa(isa);
      const QualityTable wide = build_quality_table(instance);
      ASSERT_EQ(portable.quality, wide.quality) << to_string(isa) << ", trial " << trial;
      ASSERT_EQ(portable.best_actions, wide.best_actions) << to_string(isa) << ", trial " << trial;
      EXPECT_EQ(portable_bound.value, relaxed_hungarian(instance).value) << to_string(isa) << ", trial " << trial;
    }
  }
}

}  // namespace
}  // namespace mrtt
