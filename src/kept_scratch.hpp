#pragma once
/// Scratch space a thread keeps between calls, so that a repeated call allocates, and faults in,
/// nothing new; above a size it is given back, so a thread that once ran a huge call does not hold
/// its memory for good.

#include <cstddef>

namespace mrtt::detail {

/// The most a thread keeps of one kind of scratch space between calls.
inline constexpr std::size_t kept_scratch_bytes = std::size_t{64} << 20;

/// Calls scratch.trim() when the scope ends, by a return or an exception: a call that throws
/// after its scratch grew gives it back too.
template <class Scratch>
class TrimOnExit {
 public:
  explicit TrimOnExit(Scratch& scratch) : scratch_(scratch) {}
  ~TrimOnExit() { scratch_.trim(); }
  TrimOnExit(const TrimOnExit&) = delete;
  TrimOnExit& operator=(const TrimOnExit&) = delete;

 private:
  Scratch& scratch_;
};

}  // namespace mrtt::detail
