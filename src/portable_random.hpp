#pragma once
/// A seeded random stream whose draws are the same on every platform and standard library
/// (std::uniform_real_distribution and std::normal_distribution are implementation-defined;
/// std::mt19937_64 is not).

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <numbers>
#include <limits>
#include <random>

namespace mrtt::detail {

class PortableRandom {
 public:
  explicit PortableRandom(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1) with 53 random bits.
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform in [low, high).
  double uniform(double low, double high) { return low + (high - low) * unit(); }
  /// Uniform integer in [0, count), count > 0 (rejection sampling, unbiased).
  std::uint64_t below(std::uint64_t count) {
    const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % count;
    std::uint64_t draw;
    do draw = engine_();
    while (draw >= limit);
    return draw % count;
  }
  /// Poisson with the given mean (>= 0): Knuth's product of uniforms, in parts of mean <= 16 so
  /// that e^-mean stays far from underflow (a sum of Poissons is Poisson). Mean 0 draws nothing.
  int poisson(double mean) {
    int count = 0;
    while (mean > 0.0) {
      const double part = mean > 16.0 ? 16.0 : mean;
      mean -= part;
      const double threshold = std::exp(-part);
      for (double product = unit(); product > threshold; product *= unit()) ++count;
    }
    return count;
  }
  /// Standard normal (Box-Muller; one draw per call, so the stream has no hidden cache).
  double normal() {
    const double radius = std::sqrt(-2.0 * std::log(1.0 - unit()));  // 1 - unit() is in (0, 1]
    return radius * std::cos(2.0 * std::numbers::pi * unit());
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace mrtt::detail

namespace mrtt::detail {

/// Uniform in [0, 1) from a key alone (splitmix64 over its parts): a draw that depends on the
/// key and nothing else, so draws can be made in any order and on any thread.
inline double keyed_unit(std::initializer_list<std::uint64_t> key) {
  std::uint64_t state = 0;
  for (std::uint64_t part : key) {
    state += 0x9e3779b97f4a7c15ull ^ part;
    state = (state ^ (state >> 30)) * 0xbf58476d1ce4e5b9ull;
    state = (state ^ (state >> 27)) * 0x94d049bb133111ebull;
    state ^= state >> 31;
  }
  return static_cast<double>(state >> 11) * 0x1.0p-53;
}

}  // namespace mrtt::detail
