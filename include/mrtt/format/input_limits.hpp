#pragma once
/// What reading a user's file may cost, checked before the file is read whole, parsed or expanded.

#include <cstddef>
#include <istream>
#include <string>

namespace mrtt {

/// The largest input read by default: 64 MiB, far above any instance, scenario or comparison
/// shard the algorithms handle in minutes (an instance of 10⁵ robots is about 20 MiB).
inline constexpr std::size_t default_max_input_bytes = std::size_t{64} << 20;

/// Inputs nested deeper than this are refused (InvalidInput): no field of any format is nested
/// more than 5 levels deep (a robot's action in a scenario's list of robots).
inline constexpr int max_input_nesting = 16;

struct InputLimits {
  /// Larger files and texts are refused (LimitExceeded, Limit::input_bytes) before they are read.
  std::size_t max_file_bytes = default_max_input_bytes;
  /// The memory a scenario may need once read, its YAML aliases expanded (LimitExceeded,
  /// Limit::memory_bytes, before expanding them); 0: half the physical memory.
  std::size_t max_memory_bytes = 0;
};

/// Reads `in` to its end, refusing (LimitExceeded, Limit::input_bytes, naming `source`) once more
/// than max_file_bytes have arrived: a stream without end (a pipe, /dev/zero) is never held whole.
std::string read_bounded(std::istream& in, const std::string& source, const InputLimits& limits = {});

}  // namespace mrtt
