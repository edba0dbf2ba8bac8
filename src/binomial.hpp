#pragma once
/// C(n, k), the number of k-subsets of n items: team counts and assignment counts.

namespace mrtt::detail {

/// C(n, k) in `Number`, 0 unless 0 ≤ k ≤ n. Each partial product is C(n − k + i, i), so the
/// division is exact for integers; floating point reports counts too large for any integer.
template <class Number>
Number binomial(int n, int k) {
  if (k < 0 || n < 0 || k > n) return 0;
  Number count = 1;
  for (int i = 1; i <= k; ++i) count = count * (n - k + i) / i;
  return count;
}

}  // namespace mrtt::detail
