#pragma once
// Reading a parsed JSON or YAML tree with the path of every value, so that each error names the
// field it is about: `robots[3].pose: expected a list of 3 numbers, got 2`. The structure (maps,
// lists, required and unknown keys, fixed-size vectors, enumerations) is read here once; a small
// tree adapter supplies the node access, the leaf conversions and the words of its format.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "mrtt/error.hpp"

namespace mrtt::detail {

/// How a format names its containers in messages ("expected an object" / "expected a mapping").
struct FormatWords {
  std::string_view mapping;  ///< "an object"
  std::string_view key;      ///< "key": in "unknown key", "missing required key"
  std::string_view list;     ///< "an array"
  std::string_view items;    ///< "elements": in "expected an array of 2 elements, got 3"
  bool names_the_kind;       ///< an unknown name is an "unknown sensor" (true) or an "unknown value"
};

/// A node of a tree read through `Tree`, with the path that leads to it ("" at the root).
///
/// `Tree` provides: `Node`; `static constexpr FormatWords words`; `void visit(const Node&,
/// const std::string& path)` (called for every value reached); `std::string where(const Node&,
/// const std::string& path)` (the InvalidInput location); `is_mapping`, `is_list`, `size`,
/// `has(node, key)`, `child(node, key)`, `element(node, i)`, `for_each_key(node, f(key,
/// key_node))`; and the leaf conversions `number`, `integer<Integer>`, `string` (and, where
/// the format has them, `boolean`), each taking the PathReader so that it can fail(). Numbers
/// are checked to be finite here, whatever the format.
template <typename Tree>
class PathReader {
 public:
  using Node = typename Tree::Node;

  PathReader(Tree& tree, Node node, std::string path) : tree_(&tree), node_(std::move(node)), path_(std::move(path)) {
    tree_->visit(node_, path_);
  }

  const Node& node() const { return node_; }
  /// The InvalidInput location of this value (file, line, path), for a check made elsewhere.
  std::string where() const { return tree_->where(node_, path_); }
  [[noreturn]] void fail(const std::string& problem) const { throw InvalidInput(where(), problem); }

  bool is_mapping() const { return tree_->is_mapping(node_); }
  bool is_list() const { return tree_->is_list(node_); }
  bool has(const std::string& key) const { return tree_->has(node_, key); }

  /// Requires a mapping whose keys are all in `allowed`.
  void mapping(std::initializer_list<std::string_view> allowed) const {
    if (!is_mapping()) fail("expected " + std::string(Tree::words.mapping));
    tree_->for_each_key(node_, [&](const std::string& key, const Node& key_node) {
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
        PathReader(*tree_, key_node, child_path(key)).fail("unknown " + std::string(Tree::words.key));
    });
  }
  PathReader operator[](const std::string& key) const { return {*tree_, tree_->child(node_, key), child_path(key)}; }
  PathReader operator[](std::size_t i) const {
    return {*tree_, tree_->element(node_, i), path_ + "[" + std::to_string(i) + "]"};
  }
  PathReader required(const std::string& key) const {
    if (!has(key)) fail("missing required " + std::string(Tree::words.key) + " \"" + key + "\"");
    return (*this)[key];
  }

  /// Requires a list, of exactly `expected_size` items when that is not 0; returns its size.
  std::size_t list(std::size_t expected_size = 0) const {
    if (!is_list()) fail("expected " + std::string(Tree::words.list));
    const std::size_t size = tree_->size(node_);
    if (expected_size && size != expected_size)
      fail("expected " + std::string(Tree::words.list) + " of " + std::to_string(expected_size) + " " +
           std::string(Tree::words.items) + ", got " + std::to_string(size));
    return size;
  }

  double number() const {
    const double value = tree_->number(*this);
    if (!std::isfinite(value)) fail("not a finite number");
    return value;
  }
  template <typename Integer>
  Integer integer() const {
    return tree_->template integer<Integer>(*this);
  }
  std::string string() const { return tree_->string(*this); }
  bool boolean() const { return tree_->boolean(*this); }

  /// A list of exactly N numbers.
  template <int N>
  Eigen::Vector<double, N> vector() const {
    list(N);
    Eigen::Vector<double, N> v;
    for (int k = 0; k < N; ++k) v[k] = (*this)[static_cast<std::size_t>(k)].number();
    return v;
  }
  /// A 2×2 matrix as a list of two rows [[a, b], [c, d]].
  Eigen::Matrix2d matrix2() const {
    list(2);
    Eigen::Matrix2d m;
    for (int r = 0; r < 2; ++r) m.row(r) = (*this)[static_cast<std::size_t>(r)].template vector<2>().transpose();
    return m;
  }
  /// A name parsed by `parse`; an unknown one fails with `unknown <kind> "name" (expected <options>)`.
  template <typename Enum>
  Enum choice(std::optional<Enum> (*parse)(std::string_view), std::string_view kind, std::string_view options) const {
    const std::string text = string();
    const auto value = parse(text);
    const std::string_view noun = Tree::words.names_the_kind ? kind : "value";
    if (!value) fail("unknown " + std::string(noun) + " \"" + text + "\" (expected " + std::string(options) + ")");
    return *value;
  }

 private:
  std::string child_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  Tree* tree_;
  Node node_;
  std::string path_;
};

}  // namespace mrtt::detail
