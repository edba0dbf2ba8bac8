#pragma once
// JSON text read through a PathReader, so that every error names the file, then the field:
// `a.json: targets[3].covariance: expected a number`. Shared by the instance, comparison store and
// scan readers. Private to src/format.

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <utility>

#include "format/path_reader.hpp"
#include "mrtt/error.hpp"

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

/// A whole JSON document, or one line of JSON Lines (scans.jsonl), whose errors the caller
/// locates by line.
enum class JsonText { document, line };

/// `text` parsed, refused (InvalidInput naming `source`, with the line and column of a syntax
/// error) when it is not JSON or nests deeper than max_input_nesting. The caller checks its size.
nlohmann::json parse_json(std::string_view text, const std::string& source, JsonText kind = JsonText::document);

/// `read` of the parsed `text` at `path`; every error names `source` first, then the JSON path.
template <typename Read>
auto read_json(std::string_view text, const std::string& source, const std::string& path, Read read,
               JsonText kind = JsonText::document) {
  const nlohmann::json root = parse_json(text, source, kind);
  try {
    JsonTree tree;
    return read(JsonTree::Reader(tree, &root, path));
  } catch (const InvalidInput& e) {  // the file goes in front of the JSON path, as error.hpp says
    const std::string where = source.empty() || e.where().empty() ? source + e.where() : source + ": " + e.where();
    throw InvalidInput(where, e.problem());
  }
}

}  // namespace mrtt::detail
