#pragma once
// The text of a double in the CSV outputs and the messages that quote one. Private to the library.

#include <array>
#include <charconv>
#include <string>

namespace mrtt::detail {

/// Shortest text that reads back to the same double, independent of the locale.
inline std::string shortest_number(double value) {
  std::array<char, 32> buffer{};
  const auto end = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value).ptr;
  return std::string(buffer.data(), end);
}

}  // namespace mrtt::detail
