#pragma once
// A number with a fixed count of decimals, for the reports' tables. Private to src/report.

#include <cstdio>
#include <string>

namespace mrtt::detail {

/// `value` with `digits` decimals ("%.*f"), independent of any stream's locale.
inline std::string fixed(double value, int digits) {
  char text[400];  // "%.4f" of the largest double
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

}  // namespace mrtt::detail
