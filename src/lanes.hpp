#pragma once
/// Lanes<w>: w doubles computed together, for the kernels that evaluate several targets at once
/// (GCC/clang vector extension), and the run-time choice of w.

#include <cmath>
#include <cstddef>
#include <cstring>
#include <type_traits>

#include "mrtt/vector_isa.hpp"

namespace mrtt::detail {

template <std::size_t width>
struct LaneVector;
template <>
struct LaneVector<2> {
  typedef double type __attribute__((vector_size(2 * sizeof(double))));
};
template <>
struct LaneVector<4> {
  typedef double type __attribute__((vector_size(4 * sizeof(double))));
};
template <>
struct LaneVector<8> {
  typedef double type __attribute__((vector_size(8 * sizeof(double))));
};
template <std::size_t width>
using Lanes = typename LaneVector<width>::type;

/// Rows the kernels read are padded to a multiple of the widest lanes.
inline constexpr std::size_t max_lane_count = 8;
inline std::size_t padded_to_lanes(std::size_t count) {
  return (count + max_lane_count - 1) / max_lane_count * max_lane_count;
}

template <class L>
inline constexpr std::size_t lane_count = sizeof(L) / sizeof(double);

template <class L>
L load_lanes(const double* p) {
  L v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
template <class L>
void store_lanes(double* p, const L& v) {
  std::memcpy(p, &v, sizeof v);
}
template <class L>
L broadcast(double x) {
  return L{} + x;
}

/// Elementwise square root, also for plain doubles (so scores are written once for both).
inline double square_root(double x) { return std::sqrt(x); }
template <class L, class = std::enable_if_t<!std::is_arithmetic_v<L>>>
L square_root(L x) {
  for (std::size_t i = 0; i < lane_count<L>; ++i) x[i] = std::sqrt(x[i]);
  return x;
}

template <std::size_t width>
using LaneWidth = std::integral_constant<std::size_t, width>;

#if defined(__x86_64__)
// flatten inlines the whole kernel into these functions, so all of it is compiled for AVX2 or
// AVX-512 while the out-of-line copies of what it calls stay portable.
template <class Kernel>
[[gnu::flatten, gnu::target("avx2")]] void run_avx2(Kernel& kernel) {
  kernel(LaneWidth<4>{});
}
template <class Kernel>
[[gnu::flatten, gnu::target("avx512f")]] void run_avx512(Kernel& kernel) {
  kernel(LaneWidth<8>{});
}
#endif

/// Calls kernel(LaneWidth<w>{}) with the lane count of the current `vector_isa()`.
template <class Kernel>
void with_vector_lanes(Kernel&& kernel) {
#if defined(__x86_64__)
  switch (vector_isa()) {
    case VectorIsa::avx512: return run_avx512(kernel);
    case VectorIsa::avx2: return run_avx2(kernel);
    case VectorIsa::portable: break;
  }
#endif
  kernel(LaneWidth<2>{});
}

}  // namespace mrtt::detail
