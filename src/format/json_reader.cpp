#include "format/json_reader.hpp"

#include <algorithm>

#include "format/input_file.hpp"

namespace mrtt::detail {

namespace {

/// Line and column (1-based) of a byte offset, for parse errors; only the column in a line of
/// JSON Lines, whose source names the line already.
std::string position(std::string_view text, std::size_t byte, JsonText kind) {
  byte = std::min(byte, text.size());
  if (kind == JsonText::line) return "column " + std::to_string(std::max<std::size_t>(byte, 1));
  std::size_t line = 1, column = 1;
  for (std::size_t k = 0; k + 1 < byte; ++k) {
    if (text[k] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

/// nlohmann's message without its "[json.exception.kind.id] " tag and repeated position.
std::string without_prefix(const std::string& what) {
  std::string message = what.substr(what.find(']') == std::string::npos ? 0 : what.find(']') + 2);
  const auto detail = message.find(": ");
  return message.rfind("parse error", 0) == 0 && detail != std::string::npos ? message.substr(detail + 2) : message;
}

}  // namespace

nlohmann::json parse_json(std::string_view text, const std::string& source, JsonText kind) {
  check_json_nesting(text, source);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InvalidInput(source, "invalid JSON at " + position(text, e.byte, kind) + ": " + without_prefix(e.what()));
  } catch (const nlohmann::json::exception& e) {  // e.g. a number too large for a double
    throw InvalidInput(source, std::string("invalid JSON: ") + without_prefix(e.what()));
  }
}

}  // namespace mrtt::detail
