#include "mrtt/quality/vector_isa.hpp"

#include <gtest/gtest.h>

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

TEST(VectorIsa, StartsWithTheWidestSupportedAndRefusesWhatTheProcessorLacks) {
  EXPECT_TRUE(supported(VectorIsa::portable));
  const VectorIsa widest = supported(VectorIsa::avx512) ? VectorIsa::avx512
                           : supported(VectorIsa::avx2)   ? VectorIsa::avx2
                                                          : VectorIsa::portable;
  EXPECT_EQ(vector_isa(), widest);
  EXPECT_EQ(to_string(VectorIsa::portable), "portable");
  EXPECT_EQ(to_string(VectorIsa::avx2), "avx2");
  EXPECT_EQ(to_string(VectorIsa::avx512), "avx512");
  const IsaGuard guard;
  set_vector_isa(VectorIsa::portable);
  EXPECT_EQ(vector_isa(), VectorIsa::portable);
  for (VectorIsa isa : {VectorIsa::avx2, VectorIsa::avx512})
    if (!supported(isa)) {
      EXPECT_THROW(set_vector_isa(isa), InvalidInput);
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
