#include "engine/frames/detail/yaml_tree.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <istream>
#include <streambuf>
#include <unordered_map>

#include "engine/frames/limits.hpp"

namespace apo::frames::detail {

const YamlNode* YamlNode::find(std::string_view key) const {
  for (const auto& [k, v] : pairs_) {
    if (k->IsScalar() && k->Scalar() == key) return v;
  }
  return nullptr;
}

YamlNode YamlNode::scalar(std::string text, std::string tag) {
  YamlNode node;
  node.kind_ = Kind::kScalar;
  node.scalar_ = std::move(text);
  node.tag_ = std::move(tag);
  return node;
}

// Turns parser events into nodes of a YamlTree: each finished node is attached to the open collection
// on top of the stack (a map takes its children as key, value, key, value ...), or becomes the root.
class YamlTreeBuilder : public YAML::EventHandler {
 public:
  explicit YamlTreeBuilder(YamlTree& tree) : tree_(tree) {}

  YAML::Mark document_start = YAML::Mark::null_mark();  ///< Where the last document began.

  void OnDocumentStart(const YAML::Mark& mark) override {
    document_start = mark;
    root_ = nullptr;
    anchors_.clear();  // An alias names an anchor of its own document.
  }
  void OnDocumentEnd() override {
    if (root_ == nullptr) root_ = &make(YamlNode::Kind::kNull, YAML::Mark::null_mark());
    tree_.documents_.push_back(root_);
  }
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    finish(make(YamlNode::Kind::kNull, mark), anchor, mark);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    // An alias stands for the node its anchor named (yaml-cpp reports an unknown one as a syntax error).
    const auto it = anchors_.find(anchor);
    if (it == anchors_.end()) return;
    const YamlNode& target = *it->second;
    // Inside its own node, an alias would make the tree a cycle, read as a value without end.
    if (target.open_) {
      throw YamlLimitError(mark, "an alias inside the node its anchor names (a recursive alias)");
    }
    // Read as a value, an alias is a copy of its node: bound what the copies add up to.
    expansion_ += target.weight_;
    if (expansion_ > kMaxAliasExpansion) {
      throw YamlLimitError(mark, "aliases expand to more than " + std::to_string(kMaxAliasExpansion) +
                                     " nodes (the limit of a frame file)");
    }
    check_depth(mark, stack_.size() + target.height_);
    attach(target, mark);
  }
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& value) override {
    YamlNode& node = make(YamlNode::Kind::kScalar, mark);
    node.scalar_ = value;
    node.tag_ = tag == "?" ? std::string() : tag;
    finish(node, anchor, mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(make(YamlNode::Kind::kSequence, mark), tag, anchor, mark);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(make(YamlNode::Kind::kMap, mark), tag, anchor, mark);
  }
  void OnMapEnd() override { close(); }

 private:
  YamlNode& make(YamlNode::Kind kind, const YAML::Mark& mark) {
    YamlNode& node = tree_.nodes_.emplace_back();
    node.kind_ = kind;
    node.line_ = mark.line;
    node.column_ = mark.column;
    return node;
  }
  void finish(YamlNode& node, YAML::anchor_t anchor, const YAML::Mark& mark) {
    if (anchor != YAML::NullAnchor) anchors_[anchor] = &node;
    attach(node, mark);
  }
  void open(YamlNode& node, const std::string& tag, YAML::anchor_t anchor, const YAML::Mark& mark) {
    // Checked here, before yaml-cpp recurses into the collection: its parser recurses once per level.
    check_depth(mark, stack_.size() + 1);
    node.tag_ = tag == "?" ? std::string() : tag;
    node.open_ = true;
    if (anchor != YAML::NullAnchor) anchors_[anchor] = &node;
    stack_.push_back({&node, nullptr, mark});
  }
  void close() {
    YamlNode* done = stack_.back().node;
    const YAML::Mark mark = stack_.back().mark;
    stack_.pop_back();
    done->open_ = false;
    attach(*done, mark);
  }
  void attach(const YamlNode& node, const YAML::Mark& mark) {
    if (stack_.empty()) {
      root_ = &node;
      return;
    }
    Open& top = stack_.back();
    top.node->height_ = std::max(top.node->height_, node.height_ + 1);
    top.node->weight_ += node.weight_;
    if (top.node->IsSequence()) {
      top.node->items_.push_back(&node);
    } else if (top.pending_key == nullptr) {
      // Every reader of the tree takes a key as a string; a map, a list or a null would read as "".
      if (!node.IsScalar()) {
        static const char* const kinds[] = {"null", "a scalar", "a list", "a map"};
        throw YamlLimitError(
            mark, std::string("a map key must be a string, got ") + kinds[static_cast<int>(node.kind())]);
      }
      top.pending_key = &node;
    } else {
      top.node->pairs_.emplace_back(top.pending_key, &node);
      top.pending_key = nullptr;
    }
  }
  static void check_depth(const YAML::Mark& mark, std::size_t depth) {
    if (depth > kMaxYamlNesting) {
      throw YamlLimitError(mark, "maps and lists nested more than " + std::to_string(kMaxYamlNesting) +
                                     " deep (the limit of a frame file)");
    }
  }

  struct Open {
    YamlNode* node;
    const YamlNode* pending_key;
    YAML::Mark mark;  // Where the collection starts.
  };
  YamlTree& tree_;
  std::vector<Open> stack_;
  std::unordered_map<YAML::anchor_t, const YamlNode*> anchors_;
  const YamlNode* root_ = nullptr;
  std::size_t expansion_ = 0;  // Nodes added by aliases so far.
};

namespace {

// A read-only stream over a text held elsewhere: yaml-cpp reads an istream, and copying a large frame
// file into an istringstream would double its memory.
class ViewBuffer : public std::streambuf {
 public:
  explicit ViewBuffer(std::string_view text) {
    char* begin = const_cast<char*>(text.data());  // Only read: get area, no put area.
    setg(begin, begin, begin + text.size());
  }
};

}  // namespace

void YamlTree::read_documents(std::string_view text, YamlTree& tree,
                              const std::function<void()>& after_each) {
  // yaml-cpp reads the caller's text in place (no copy) and builds the nodes into `tree`.
  ViewBuffer buffer(text);
  std::istream in(&buffer);
  YAML::Parser parser(in);
  YamlTreeBuilder builder(tree);
  // yaml-cpp 0.7 leaves a token it cannot place at the top of a document (a ',' outside a flow
  // collection, found by frames_fuzz) unread and reports an empty document there, again and again: a
  // document that starts where the one before it started is that token.
  int previous_start = -1;
  while (parser.HandleNextDocument(builder)) {
    const int start = builder.document_start.pos;
    if (start == previous_start) {
      const char c = start >= 0 && static_cast<std::size_t>(start) < text.size() ? text[start] : '?';
      throw YAML::ParserException(builder.document_start,
                                  std::string("unexpected '") + c + "' outside a flow collection");
    }
    previous_start = start;
    if (after_each) after_each();
  }
}

YamlTree YamlTree::parse(std::string_view text) {
  YamlTree tree;
  read_documents(text, tree, nullptr);
  return tree;
}

void YamlTree::for_each_document(std::string_view text, const std::function<void(const YamlNode&)>& visit) {
  YamlTree tree;
  read_documents(text, tree, [&] {
    visit(*tree.documents_.back());
    tree.documents_.clear();
    tree.nodes_.clear();
  });
}

}  // namespace apo::frames::detail
