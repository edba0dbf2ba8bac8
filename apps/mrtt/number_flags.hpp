#pragma once
/// How numeric flags read their values: decimal notation only (no hex, no empty text, nothing
/// after the number), `inf` where a flag documents it, and one wording for every refusal.

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

namespace mrtt::cli {

/// `text` as a decimal number (`inf` and `nan` included), or none: "", "0x10", "1e", " 1", "1,5".
inline std::optional<double> decimal_number(std::string_view text) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc{} || end != text.data() + text.size()) return std::nullopt;
  return value;
}

/// `text` as a decimal int: its value, or why not.
struct IntegerText {
  enum class Error { none, malformed, out_of_range };
  int value = 0;
  Error error = Error::none;
};
inline IntegerText decimal_integer(std::string_view text) {
  IntegerText parsed;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), parsed.value);
  if (error == std::errc::result_out_of_range)
    parsed.error = IntegerText::Error::out_of_range;
  else if (error != std::errc{} || end != text.data() + text.size())
    parsed.error = IntegerText::Error::malformed;
  return parsed;
}

/// The check of a real-valued flag: a decimal number (`inf` too when `infinite`), > 0 when
/// `positive`. Range checks that need the flag's own words (--comm-range >= 0, --drop in [0, 1])
/// stay with the command.
inline CLI::Validator number_check(bool positive, bool infinite) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        const std::optional<double> value = decimal_number(text);
        if (!value) return std::string(infinite ? "expected a number or inf" : "expected a number") + ", got \"" + text + "\"";
        if (!infinite && std::isinf(*value)) return "must be a finite number, got " + text;
        if (positive && !(*value > 0.0)) return "must be > 0, got " + text;
        return {};
      },
      std::string(positive ? "POSITIVE" : "") + (infinite ? (positive ? " or inf" : "or inf") : ""));
}

/// A number > 0, finite: --max-evaluations, --max-combinations, --world, --density.
inline const CLI::Validator positive_number = number_check(true, false);
/// A number > 0 or inf: --max-range.
inline const CLI::Validator positive_number_or_inf = number_check(true, true);
/// Any number, or inf too: --drop, --comm-range (their ranges are checked with the flag's own words).
inline const CLI::Validator real_number = number_check(false, false);
inline const CLI::Validator real_number_or_inf = number_check(false, true);

/// The check of an int flag: decimal, within [min, max] ("must be between 1 and 1024, got 0").
inline CLI::Validator integer_check(int min = std::numeric_limits<int>::min(), int max = std::numeric_limits<int>::max()) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        const IntegerText parsed = decimal_integer(text);
        if (parsed.error == IntegerText::Error::malformed) return "expected an integer, got \"" + text + "\"";
        if (parsed.error == IntegerText::Error::out_of_range || parsed.value < min || parsed.value > max)
          return "must be between " + std::to_string(min) + " and " + std::to_string(max) + ", got " + text;
        return {};
      },
      min == std::numeric_limits<int>::min() && max == std::numeric_limits<int>::max()
          ? std::string()
          : "in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
}

}  // namespace mrtt::cli
