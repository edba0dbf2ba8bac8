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
  EXPECT_EQ(vector_isa(), supported(VectorIsa::avx2) ? VectorIsa::avx2 : VectorIsa::portable);
  EXPECT_EQ(to_string(VectorIsa::portable), "portable");
  EXPECT_EQ(to_string(VectorIsa::avx2), "avx2");
  const IsaGuard guard;
  set_vector_isa(VectorIsa::portable);
  EXPECT_EQ(vector_isa(), VectorIsa::portable);
  if (!supported(VectorIsa::avx2)) {
    EXPECT_THROW(set_vector_isa(VectorIsa::avx2), InvalidInput);
  }
}

TEST(VectorIsa, PortableAndAvx2KernelsGiveBitwiseIdenticalResults) {
  if (!supported(VectorIsa::avx2)) GTEST_SKIP() << "this processor has no AVX2";
  const IsaGuard guard;
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 36; ++trial) {
    const int n = 1 + trial % 3, targets = 1 + trial % 12;
    const Instance instance =
        test::random_test_instance(rng, n + 4, targets, n, static_cast<Metric>(trial / 3 % 3));
    set_vector_isa(VectorIsa::portable);
    const QualityTable portable = build_quality_table(instance);
    const Assignment portable_bound = relaxed_hungarian(instance);
    set_vector_isa(VectorIsa::avx2);
    const QualityTable avx2 = build_quality_table(instance);
    const Assignment avx2_bound = relaxed_hungarian(instance);
    ASSERT_EQ(portable.quality, avx2.quality) << "trial " << trial;
    ASSERT_EQ(portable.best_actions, avx2.best_actions) << "trial " << trial;
    EXPECT_EQ(portable_bound.value, avx2_bound.value) << "trial " << trial;
  }
}

}  // namespace
}  // namespace mrtt
