// A read-only YAML document tree built from yaml-cpp's event parser, for the frame loader. yaml-cpp's own
// node graph (YAML::Load) costs two thirds of the time of loading a large knowledge base; this tree holds
// only what the loader reads: the kind, the scalar text and tag, the place, and the children.
//
// The reader bounds what a hostile file can make it do (engine/frames/limits.hpp): nesting depth, aliases
// that contain themselves or expand beyond kMaxAliasExpansion nodes, and map keys that are not scalars
// (a key read as a string would silently be ""), each refused with a YamlLimitError at its place.
#pragma once

#include <yaml-cpp/exceptions.h>

#include <cstddef>
#include <deque>
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace apo::frames::detail {

/// A YAML text that is well formed but beyond what a frame file may hold (too deep, a recursive or
/// expanding alias, a key that is not a string). A ParserException, so that callers catching yaml-cpp's
/// syntax errors catch it too; `mark` is its place (line and column from 0) and `msg` says what and why.
class YamlLimitError : public YAML::ParserException {
 public:
  YamlLimitError(const YAML::Mark& mark, const std::string& message) : YAML::ParserException(mark, message) {}
};

/// One node. Maps keep their pairs in file order (duplicate keys included).
class YamlNode {
 public:
  enum class Kind { kNull, kScalar, kSequence, kMap };

  Kind kind() const { return kind_; }
  bool IsNull() const { return kind_ == Kind::kNull; }
  bool IsScalar() const { return kind_ == Kind::kScalar; }
  bool IsSequence() const { return kind_ == Kind::kSequence; }
  bool IsMap() const { return kind_ == Kind::kMap; }
  /// The text of a scalar ("" for other kinds).
  const std::string& Scalar() const { return scalar_; }
  /// The tag: "!" for a quoted scalar, "" for a plain one, else what the file wrote.
  const std::string& Tag() const { return tag_; }
  /// Line and column from 0 (-1 when unknown), as yaml-cpp's Mark.
  int line() const { return line_; }
  int column() const { return column_; }
  /// Items of a sequence.
  const std::vector<const YamlNode*>& items() const { return items_; }
  /// Key-value pairs of a map.
  const std::vector<std::pair<const YamlNode*, const YamlNode*>>& pairs() const { return pairs_; }
  /// Number of items or pairs.
  std::size_t size() const { return IsMap() ? pairs_.size() : items_.size(); }
  /// The value of the first pair whose key is the scalar `key`, or nullptr.
  const YamlNode* find(std::string_view key) const;

  /// A scalar node (for tests and callers that hold a bare string).
  static YamlNode scalar(std::string text, std::string tag = {});

 private:
  friend class YamlTreeBuilder;
  Kind kind_ = Kind::kNull;
  std::string scalar_;
  std::string tag_;
  int line_ = -1;
  int column_ = -1;
  std::vector<const YamlNode*> items_;
  std::vector<std::pair<const YamlNode*, const YamlNode*>> pairs_;
  // Bounds of the node once expanded (aliases as copies of their nodes), for the limits: levels of
  // nesting below and including it, and the number of nodes in it.
  std::size_t height_ = 1;
  std::size_t weight_ = 1;
  bool open_ = false;  // A collection whose end the parser has not reached yet.
};

/// The documents of one YAML text. Owns its nodes; documents() point into it.
class YamlTree {
 public:
  /// Parses `text`. Throws YAML::ParserException (with its mark) on a syntax error, as YAML::LoadAll, and
  /// YamlLimitError past a limit of engine/frames/limits.hpp.
  static YamlTree parse(std::string_view text);

  /// Parses `text` one document at a time, calling `visit` with each root (an empty document is a null
  /// node) while only that document's nodes are held: a file of 10^5 frames never holds 10^5 trees.
  /// Throws as parse().
  static void for_each_document(std::string_view text, const std::function<void(const YamlNode&)>& visit);

  /// One root a document, in order; an empty document is a null node.
  const std::vector<const YamlNode*>& documents() const { return documents_; }

 private:
  friend class YamlTreeBuilder;
  // Parses the documents of `text` into `tree`, calling `after_each` (if any) after each one.
  static void read_documents(std::string_view text, YamlTree& tree, const std::function<void()>& after_each);
  std::deque<YamlNode> nodes_;  // A deque: adding nodes never moves those already made.
  std::vector<const YamlNode*> documents_;
};

}  // namespace apo::frames::detail
