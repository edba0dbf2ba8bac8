#include "mrtt/memory_limit.hpp"

#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string_view>

#include "mrtt/error.hpp"

namespace mrtt {

std::size_t default_memory_limit() {
  const long pages = sysconf(_SC_PHYS_PAGES), page_size = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page_size <= 0) return std::size_t{8} << 30;
  return static_cast<std::size_t>(pages) * static_cast<std::size_t>(page_size) / 2;
}

std::size_t memory_limit_or_default(std::size_t limit) { return limit ? limit : default_memory_limit(); }

std::string format_bytes(std::size_t bytes) {
  constexpr const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  double value = static_cast<double>(bytes);
  std::size_t unit = 0;
  while (value >= 1024.0 && unit + 1 < std::size(units)) value /= 1024.0, ++unit;
  char text[32];
  std::snprintf(text, sizeof text, unit == 0 ? "%.0f %s" : "%.3g %s", value, units[unit]);
  return text;
}

void check_memory_limit(double bytes, std::size_t limit, const std::string& request, const std::string& needs) {
  const std::size_t allowed = memory_limit_or_default(limit);
  if (bytes <= static_cast<double>(allowed)) return;
  const bool representable = bytes < 1.8e19;  // NaN and inf are not
  throw LimitExceeded(Limit::memory_bytes, bytes, static_cast<double>(allowed),
                      request + " " + needs + " " +
                          (representable ? format_bytes(static_cast<std::size_t>(bytes)) : std::string("more than 16 EiB")) +
                          ", above the limit of " + format_bytes(allowed));
}

std::size_t parse_bytes(const std::string& text, const std::string& where) {
  const auto bad = [&] { return InvalidInput(where, "expected a size such as 4G, 512M or 1048576, got \"" + text + "\""); };
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc()) throw bad();
  std::string_view unit(end, static_cast<std::size_t>(text.data() + text.size() - end));
  for (const std::string_view suffix : {"iB", "B"})  // "G", "GB" and "GiB" all mean 2^30
    if (unit.size() > suffix.size() && unit.ends_with(suffix)) {
      unit.remove_suffix(suffix.size());
      break;
    }
  int power = 0;  // of 1024
  if (!unit.empty() && unit != "B") {
    constexpr std::string_view prefixes = "kmgt";
    const std::size_t found = unit.size() == 1 ? prefixes.find(static_cast<char>(unit[0] | 0x20)) : std::string_view::npos;
    if (found == std::string_view::npos) throw bad();
    power = static_cast<int>(found) + 1;
  }
  const double bytes = std::ldexp(value, 10 * power);
  if (!(bytes >= 1.0 && bytes < 1.8e19)) throw bad();
  return static_cast<std::size_t>(bytes);
}

}  // namespace mrtt
