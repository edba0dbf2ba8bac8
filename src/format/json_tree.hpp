#pragma once
// nlohmann::json as a PathReader tree (path_reader.hpp): the adapter of every JSON reader of
// src/format. Private to src/format.

#include <algorithm>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <utility>

#include "format/path_reader.hpp"

namespace mrtt::detail {

/// nlohmann::json seen through a PathReader.
class JsonTree {
 public:
  using Node = const nlohmann::json*;
  using Reader = PathReader<JsonTree>;
  static constexpr FormatWords words{.mapping = "an object", .key = "key", .list = "an array",
                                     .items = "elements", .names_the_kind = true};

  void visit(Node, const std::string&) {}
  std::string where(Node, const std::string& path) const { return path; }

  bool is_mapping(Node node) const { return node->is_object(); }
  bool is_list(Node node) const { return node->is_array(); }
  std::size_t size(Node node) const { return node->size(); }
  bool has(Node node, const std::string& key) const { return node->contains(key); }
  Node child(Node node, const std::string& key) const { return &node->at(key); }
  Node element(Node node, std::size_t i) const { return &(*node)[i]; }
  template <typename Visit>
  void for_each_key(Node node, Visit visit) const {
    for (const auto& [key, value] : node->items()) visit(key, &value);
  }

  double number(const Reader& value) const {
    if (!value.node()->is_number()) value.fail("expected a number");
    return value.node()->get<double>();
  }
  template <typename Integer>
  Integer integer(const Reader& value) const {
    const nlohmann::json& node = *value.node();
    if (!node.is_number_integer()) value.fail("expected an integer");
    // Non-negative integers are stored unsigned: read each kind as itself, so none wraps around.
    if (node.is_number_unsigned()) return in_range<Integer>(value, node.get<std::uint64_t>());
    return in_range<Integer>(value, node.get<std::int64_t>());
  }
  std::string string(const Reader& value) const {
    if (!value.node()->is_string()) value.fail("expected a string");
    return value.node()->get<std::string>();
  }

 private:
  template <typename Integer, typename Stored>
  static Integer in_range(const Reader& value, Stored stored) {
    if (!std::in_range<Integer>(stored)) value.fail("integer out of range");
    return static_cast<Integer>(stored);
  }
};

/// Line and column (1-based) of a byte offset, for parse errors.
inline std::string position(std::string_view text, std::size_t byte) {
  byte = std::min(byte, text.size());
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
inline std::string without_prefix(const std::string& what) {
  std::string message = what.substr(what.find(']') == std::string::npos ? 0 : what.find(']') + 2);
  const auto detail = message.find(": ");
  return message.rfind("parse error", 0) == 0 && detail != std::string::npos ? message.substr(detail + 2) : message;
}

}  // namespace mrtt::detail
