#include "engine/frames/yaml_tree.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <sstream>
#include <unordered_map>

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

  void OnDocumentStart(const YAML::Mark&) override { root_ = nullptr; }
  void OnDocumentEnd() override {
    if (root_ == nullptr) root_ = &make(YamlNode::Kind::kNull, YAML::Mark::null_mark());
    tree_.documents_.push_back(root_);
  }
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    finish(make(YamlNode::Kind::kNull, mark), anchor);
  }
  void OnAlias(const YAML::Mark&, YAML::anchor_t anchor) override {
    // An alias stands for the node its anchor named (yaml-cpp reports an unknown one as a syntax error).
    const auto it = anchors_.find(anchor);
    if (it != anchors_.end()) attach(*it->second);
  }
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& value) override {
    YamlNode& node = make(YamlNode::Kind::kScalar, mark);
    node.scalar_ = value;
    node.tag_ = tag == "?" ? std::string() : tag;
    finish(node, anchor);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(make(YamlNode::Kind::kSequence, mark), tag, anchor);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(make(YamlNode::Kind::kMap, mark), tag, anchor);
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
  void finish(YamlNode& node, YAML::anchor_t anchor) {
    if (anchor != YAML::NullAnchor) anchors_[anchor] = &node;
    attach(node);
  }
  void open(YamlNode& node, const std::string& tag, YAML::anchor_t anchor) {
    node.tag_ = tag == "?" ? std::string() : tag;
    if (anchor != YAML::NullAnchor) anchors_[anchor] = &node;
    stack_.push_back({&node, nullptr});
  }
  void close() {
    const YamlNode* done = stack_.back().node;
    stack_.pop_back();
    attach(*done);
  }
  void attach(const YamlNode& node) {
    if (stack_.empty()) {
      root_ = &node;
      return;
    }
    Open& top = stack_.back();
    if (top.node->IsSequence()) {
      top.node->items_.push_back(&node);
    } else if (top.pending_key == nullptr) {
      top.pending_key = &node;
    } else {
      top.node->pairs_.emplace_back(top.pending_key, &node);
      top.pending_key = nullptr;
    }
  }

  struct Open {
    YamlNode* node;
    const YamlNode* pending_key;
  };
  YamlTree& tree_;
  std::vector<Open> stack_;
  std::unordered_map<YAML::anchor_t, const YamlNode*> anchors_;
  const YamlNode* root_ = nullptr;
};

YamlTree YamlTree::parse(std::string_view text) {
  YamlTree tree;
  std::istringstream in{std::string(text)};
  YAML::Parser parser(in);
  YamlTreeBuilder builder(tree);
  while (parser.HandleNextDocument(builder)) {
  }
  return tree;
}

}  // namespace apo::frames::detail
