#pragma once
/// The binary conventions of every message the robots exchange (DESIGN.md §6): little-endian,
/// int32 for indices and counts, float64 for numbers. Reader throws InvalidInput naming the
/// field it was reading; a field's name may be given as a callable, spelled only for an error.

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "mrtt/error.hpp"

namespace mrtt::detail {

/// Where a field sits, e.g. "message.bids[3].kind", as a string or a callable that spells it:
/// decoding names every field it reads, and a string per field read cost a tenth of a
/// planner's time, so a list element's name is spelled out only for an error.
template <class Where>
std::string spelled(const Where& where) {
  if constexpr (std::is_invocable_v<const Where&>) return where();
  else return std::string(where);
}

class Writer {
 public:
  void int32(std::int32_t value) { raw(static_cast<std::uint32_t>(value)); }
  void float64(double value) { raw(std::bit_cast<std::uint64_t>(value)); }
  void uint64(std::uint64_t value) { raw(value); }
  void byte(std::uint8_t value) { bytes_.push_back(value); }
  std::vector<std::uint8_t> take() { return std::move(bytes_); }

 private:
  template <class Unsigned>
  void raw(Unsigned value) {
    for (std::size_t k = 0; k < sizeof value; ++k) bytes_.push_back(static_cast<std::uint8_t>(value >> (8 * k)));
  }
  std::vector<std::uint8_t> bytes_;
};

class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}

  template <class Where>
  std::int32_t int32(const Where& where) {
    return static_cast<std::int32_t>(raw<std::uint32_t>(where));
  }
  template <class Where>
  double float64(const Where& where, bool may_be_infinite = false) {
    const double value = std::bit_cast<double>(raw<std::uint64_t>(where));
    if (!std::isfinite(value) && !(may_be_infinite && value == std::numeric_limits<double>::infinity()))
      throw InvalidInput(spelled(where), may_be_infinite ? "not a finite number or +inf" : "not a finite number");
    return value;
  }
  template <class Where>
  std::uint64_t uint64(const Where& where) {
    return raw<std::uint64_t>(where);
  }
  template <class Where>
  std::uint8_t byte(const Where& where) {
    return raw<std::uint8_t>(where);
  }
  /// A count of items of at least `item_bytes` each that the bytes left can hold.
  template <class Where>
  int count(const Where& where, std::size_t item_bytes) {
    const std::int32_t value = int32(where);
    if (value < 0) throw InvalidInput(spelled(where), "negative count " + std::to_string(value));
    if (static_cast<std::size_t>(value) > remaining() / item_bytes)
      throw InvalidInput(spelled(where), std::to_string(value) + " items do not fit in the " + std::to_string(remaining()) +
                                             " bytes left");
    return value;
  }
  std::size_t remaining() const { return bytes_.size() - at_; }

 private:
  template <class Unsigned, class Where>
  Unsigned raw(const Where& where) {
    if (remaining() < sizeof(Unsigned)) throw InvalidInput(spelled(where), "truncated");
    Unsigned value = 0;
    for (std::size_t k = 0; k < sizeof value; ++k) value |= static_cast<Unsigned>(Unsigned{bytes_[at_ + k]} << (8 * k));
    at_ += sizeof value;
    return value;
  }
  std::span<const std::uint8_t> bytes_;
  std::size_t at_ = 0;
};

}  // namespace mrtt::detail
