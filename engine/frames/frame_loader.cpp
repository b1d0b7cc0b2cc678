#include "engine/frames/frame_loader.hpp"

#include <yaml-cpp/exceptions.h>

#include <algorithm>
#include <cstdlib>
#include <string_view>
#include <unordered_set>

#include "engine/core/input_file.hpp"
#include "engine/core/utf8.hpp"
#include "engine/frames/detail/yaml_tree.hpp"
#include "engine/frames/limits.hpp"
#include "engine/frames/suggest.hpp"

namespace apo::frames {

// Gives the loader access to Frame's private members.
struct FrameBuilder {
  static std::unique_ptr<Frame> make() { return std::unique_ptr<Frame>(new Frame()); }
  static std::string& name(Frame& f) { return f.name_; }
  static SourceLocation& where(Frame& f) { return f.where_; }
  static std::string& doc(Frame& f) { return f.doc_; }
  static bool& abstract(Frame& f) { return f.abstract_; }
  static std::vector<std::string>& parent_names(Frame& f) { return f.parent_names_; }
  static std::vector<SourceLocation>& parent_where(Frame& f) { return f.parent_where_; }
  static std::vector<SlotDefinition>& own_slots(Frame& f) { return f.own_slots_; }
};

namespace detail {
namespace {

SourceLocation place(const std::string& file, int line, int column) {
  if (line < 0) return {file};
  return {file, line + 1, column + 1};
}

SourceLocation place(const std::string& file, const YamlNode& node) {
  return place(file, node.line(), node.column());
}

class Parser {
 public:
  Parser(const std::string& file, std::vector<Diagnostic>& diagnostics)
      : file_(file), diagnostics_(diagnostics) {}

  void error(const YamlNode& node, std::string message) {
    diagnostics_.push_back({Diagnostic::Severity::kError, place(file_, node), std::move(message)});
  }

  Value to_value(const YamlNode& node) { return yaml_to_value(node); }

  std::optional<DemonCall> demon_call(const YamlNode& node, const std::string& facet, const std::string& slot,
                                      const std::string& frame) {
    if (!node.IsScalar() || node.Scalar().empty()) {
      error(node, "facet '" + facet + "' of slot '" + slot + "' in frame '" + frame + "' must name a demon");
      return std::nullopt;
    }
    return DemonCall{node.Scalar(), place(file_, node)};
  }

  void parse_args(const YamlNode& node, SlotDefinition& def, const std::string& frame) {
    if (!node.IsMap()) {
      error(node,
            "'args' of slot '" + def.name + "' in frame '" + frame + "' must be a map NAME: SLOT-OR-VALUE");
      return;
    }
    std::unordered_set<std::string_view> seen;  // Views of the tree's keys.
    for (const auto& [key, value] : node.pairs()) {
      DemonArgumentBinding b;
      b.name = key->Scalar();
      b.where = place(file_, *value);
      if (!seen.insert(key->Scalar()).second) {
        error(*key,
              "argument '" + b.name + "' bound twice in slot '" + def.name + "' of frame '" + frame + "'");
        continue;
      }
      // A string names a slot; {value: X} or any other value is a constant.
      if (value->IsScalar() && to_value(*value).is_string()) {
        b.is_slot = true;
        b.slot = value->Scalar();
      } else if (value->IsMap() && value->size() == 1 && value->find("value") != nullptr) {
        b.constant = to_value(*value->find("value"));
      } else {
        b.constant = to_value(*value);
      }
      def.args.push_back(std::move(b));
    }
  }

  SlotDefinition parse_slot(const YamlNode& key, const YamlNode& node, const std::string& frame) {
    SlotDefinition def;
    def.name = key.Scalar();
    def.where = place(file_, key);
    // A map is a set of facets; anything else is the slot's value; nothing declares the slot only.
    if (node.IsNull()) return def;
    if (!node.IsMap()) {
      def.value = Located<Value>{to_value(node), place(file_, node)};
      return def;
    }
    for (const auto& [facet_key, facet_value] : node.pairs()) {
      const YamlNode& fv = *facet_value;
      const std::string facet = facet_key->IsScalar() ? facet_key->Scalar() : std::string("?");
      const SourceLocation at = place(file_, fv);
      if (facet == "value") {
        def.value = Located<Value>{to_value(fv), at};
      } else if (facet == "default") {
        def.default_value = Located<Value>{to_value(fv), at};
      } else if (facet == "if-needed") {
        def.if_needed = demon_call(fv, facet, def.name, frame);
      } else if (facet == "if-added") {
        def.if_added = demon_call(fv, facet, def.name, frame);
      } else if (facet == "type" || facet == "doc" || facet == "units") {
        if (!fv.IsScalar()) {
          error(fv,
                "facet '" + facet + "' of slot '" + def.name + "' in frame '" + frame + "' must be a string");
          continue;
        }
        (facet == "type"  ? def.type
         : facet == "doc" ? def.doc
                          : def.units) = Located<std::string>{fv.Scalar(), at};
      } else if (facet == "required") {
        const Value flag = fv.IsScalar() ? to_value(fv) : Value();
        if (!flag.is_boolean()) {
          error(fv, "facet 'required' of slot '" + def.name + "' in frame '" + frame +
                        "' must be true or false, got " + short_text(to_value(fv)));
          continue;
        }
        def.required = Located<bool>{flag.get<bool>(), at};
      } else if (facet == "args") {
        parse_args(fv, def, frame);
      } else {
        std::string hint = did_you_mean(facet, facet_names());
        if (hint.empty()) hint = "; write a map value as {value: {...}}";
        error(*facet_key, "unknown facet '" + facet + "' in slot '" + def.name + "' of frame '" + frame +
                              "' (facets: value, default, if-needed, if-added, type, doc, required, units, "
                              "args)" +
                              hint);
      }
    }
    return def;
  }

  std::unique_ptr<Frame> parse_document(const YamlNode& doc) {
    if (!doc.IsMap()) {
      error(doc, "a frame document must be a map with keys frame, is-a, doc, slots");
      return nullptr;
    }
    const YamlNode* name_node = doc.find("frame");
    if (name_node == nullptr || !name_node->IsScalar() || name_node->Scalar().empty()) {
      error(name_node != nullptr ? *name_node : doc, "a frame document needs 'frame: NAME'");
      return nullptr;
    }
    const YamlNode& name = *name_node;
    auto frame = FrameBuilder::make();
    const std::string& frame_name = name.Scalar();
    FrameBuilder::name(*frame) = frame_name;
    FrameBuilder::where(*frame) = place(file_, name);
    if (frame_name.find('#') != std::string::npos || frame_name.find_first_of(" \t") != std::string::npos) {
      error(name, "frame name '" + frame_name + "' must not contain '#' or spaces");
    }
    for (const auto& [key_node, value_node] : doc.pairs()) {
      const std::string key = key_node->IsScalar() ? key_node->Scalar() : std::string("?");
      const YamlNode& v = *value_node;
      if (key == "frame") continue;
      if (key == "is-a") {
        // A name or a list of names.
        std::vector<const YamlNode*> items;
        if (v.IsScalar()) {
          items.push_back(&v);
        } else if (v.IsSequence()) {
          items = v.items();
        } else if (!v.IsNull()) {
          error(v, "'is-a' of frame '" + frame_name + "' must be a frame name or a list of names");
        }
        std::unordered_set<std::string_view> seen;  // Views of the tree's scalars.
        for (const YamlNode* item_node : items) {
          const YamlNode& item = *item_node;
          if (!item.IsScalar() || item.Scalar().empty()) {
            error(item, "'is-a' of frame '" + frame_name + "' must list frame names");
            continue;
          }
          auto& names = FrameBuilder::parent_names(*frame);
          if (!seen.insert(item.Scalar()).second) {
            error(item, "frame '" + frame_name + "' lists parent '" + item.Scalar() + "' twice");
            continue;
          }
          names.push_back(item.Scalar());
          FrameBuilder::parent_where(*frame).push_back(place(file_, item));
        }
      } else if (key == "doc") {
        if (v.IsScalar()) {
          FrameBuilder::doc(*frame) = v.Scalar();
        } else {
          error(v, "'doc' of frame '" + frame_name + "' must be a string");
        }
      } else if (key == "abstract") {
        const Value flag = v.IsScalar() ? to_value(v) : Value();
        if (flag.is_boolean()) {
          FrameBuilder::abstract(*frame) = flag.get<bool>();
        } else {
          error(v, "'abstract' of frame '" + frame_name + "' must be true or false");
        }
      } else if (key == "slots") {
        if (v.IsNull()) continue;
        if (!v.IsMap()) {
          error(v, "'slots' of frame '" + frame_name + "' must be a map SLOT: VALUE-OR-FACETS");
          continue;
        }
        if (v.size() > kMaxSlotsPerFrame) {
          error(v, "frame '" + frame_name + "' writes " + std::to_string(v.size()) +
                       " slots, more than the limit of " + std::to_string(kMaxSlotsPerFrame));
          continue;
        }
        auto& slots = FrameBuilder::own_slots(*frame);
        slots.reserve(v.size());
        std::unordered_set<std::string_view> seen;  // Views of the tree's keys, which outlive the loop.
        seen.reserve(v.size());
        for (const auto& [slot_key, slot_value] : v.pairs()) {
          if (!slot_key->IsScalar() || slot_key->Scalar().empty()) {
            error(*slot_key, "a slot name in frame '" + frame_name + "' must be a string");
            continue;
          }
          const std::string& slot = slot_key->Scalar();
          if (!seen.insert(slot).second) {
            error(*slot_key, "duplicate slot '" + slot + "' in frame '" + frame_name + "'");
            continue;
          }
          slots.push_back(parse_slot(*slot_key, *slot_value, frame_name));
          slots.back().frame = frame.get();
        }
      } else {
        static const std::vector<std::string> keys{"frame", "is-a", "doc", "abstract", "slots"};
        error(*key_node, "unknown key '" + key + "' in frame '" + frame_name +
                             "' (keys: frame, is-a, doc, abstract, slots)" + did_you_mean(key, keys));
      }
    }
    return frame;
  }

 private:
  const std::string& file_;
  std::vector<Diagnostic>& diagnostics_;
};

}  // namespace

namespace {

// The plain scalars read as numbers: [-+]?[0-9]+ (integer) and
// [-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)? (real), matched by hand: std::regex made loading
// a large knowledge base twice as slow.
std::size_t skip_digits(std::string_view s, std::size_t i) {
  while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
  return i;
}

std::size_t skip_sign(std::string_view s, std::size_t i) {
  return i < s.size() && (s[i] == '-' || s[i] == '+') ? i + 1 : i;
}

bool is_integer_text(std::string_view s) {
  const std::size_t start = skip_sign(s, 0);
  const std::size_t end = skip_digits(s, start);
  return end > start && end == s.size();
}

bool is_real_text(std::string_view s) {
  std::size_t i = skip_sign(s, 0);
  // Mantissa: digits with an optional fraction, or a fraction alone.
  const std::size_t integer_end = skip_digits(s, i);
  bool digits = integer_end > i;
  i = integer_end;
  if (i < s.size() && s[i] == '.') {
    const std::size_t fraction_end = skip_digits(s, i + 1);
    if (!digits && fraction_end == i + 1) return false;
    digits = true;
    i = fraction_end;
  }
  if (!digits) return false;
  // Exponent.
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    const std::size_t exponent_start = skip_sign(s, i + 1);
    const std::size_t exponent_end = skip_digits(s, exponent_start);
    if (exponent_end == exponent_start) return false;
    i = exponent_end;
  }
  return i == s.size();
}

}  // namespace

// A YAML node as a Value: plain scalars are typed (null, bool, integer, float), quoted ones are strings.
Value yaml_to_value(const YamlNode& node) {
  switch (node.kind()) {
    case YamlNode::Kind::kNull:
      return nullptr;
    case YamlNode::Kind::kSequence: {
      Value list = Value::array();
      for (const YamlNode* item : node.items()) list.push_back(yaml_to_value(*item));
      return list;
    }
    case YamlNode::Kind::kMap: {
      Value map = Value::object();
      for (const auto& [key, value] : node.pairs()) map[key->Scalar()] = yaml_to_value(*value);
      return map;
    }
    case YamlNode::Kind::kScalar:
      break;
  }
  const std::string& s = node.Scalar();
  if (node.Tag() == "!") return s;  // Quoted.
  if (s == "~" || s == "null" || s == "Null" || s == "NULL") return nullptr;
  if (s == "true" || s == "True" || s == "TRUE") return true;
  if (s == "false" || s == "False" || s == "FALSE") return false;
  if (is_integer_text(s)) {
    errno = 0;
    const long long v = std::strtoll(s.c_str(), nullptr, 10);
    if (errno == 0) return v;
    return std::strtod(s.c_str(), nullptr);
  }
  if (is_real_text(s)) return std::strtod(s.c_str(), nullptr);
  return s;
}

const std::vector<std::string>& facet_names() {
  static const std::vector<std::string> names{"value", "default",  "if-needed", "if-added", "type",
                                              "doc",   "required", "units",     "args"};
  return names;
}

std::vector<std::unique_ptr<Frame>> parse_frames(std::string_view text, const std::string& file,
                                                 std::vector<Diagnostic>& diagnostics) {
  if (text.size() > kMaxFrameFileBytes) {
    diagnostics.push_back({Diagnostic::Severity::kError,
                           {file},
                           "the frame file is " + std::to_string(text.size()) +
                               " bytes, more than the limit of " + std::to_string(kMaxFrameFileBytes)});
    return {};
  }
  try {
    core::require_text(text, file);
  } catch (const InputError& e) {
    diagnostics.push_back({Diagnostic::Severity::kError, e.where(), e.message()});
    return {};
  }
  Parser parser(file, diagnostics);
  std::vector<std::unique_ptr<Frame>> frames;
  try {
    YamlTree::for_each_document(text, [&](const YamlNode& doc) {
      if (doc.IsNull()) return;  // An empty document (a file of comments, a trailing ---).
      if (auto frame = parser.parse_document(doc)) frames.push_back(std::move(frame));
    });
  } catch (const YamlLimitError& e) {
    diagnostics.push_back({Diagnostic::Severity::kError, place(file, e.mark.line, e.mark.column), e.msg});
    return {};
  } catch (const YAML::Exception& e) {
    diagnostics.push_back({Diagnostic::Severity::kError, place(file, e.mark.line, e.mark.column),
                           "YAML syntax error: " + e.msg});
    return {};
  }
  return frames;
}

}  // namespace detail
}  // namespace apo::frames

namespace apo::frames {

SourceLocation locate_within(const SourceLocation& value_at, const std::vector<std::string>& path, bool key) {
  using detail::YamlNode;
  if (value_at.file.empty() || value_at.line < 1) return value_at;
  std::string text;
  detail::YamlTree tree;
  try {
    text = core::read_input_file(value_at.file, "frame file", kMaxFrameFileBytes);
    tree = detail::YamlTree::parse(text);
  } catch (const std::exception&) {
    return value_at;
  }
  // The node written at value_at, depth first through every document.
  const YamlNode* node = nullptr;
  std::vector<const YamlNode*> stack(tree.documents().rbegin(), tree.documents().rend());
  while (!stack.empty() && node == nullptr) {
    const YamlNode* n = stack.back();
    stack.pop_back();
    if (n->line() + 1 == value_at.line && n->column() + 1 == value_at.column) {
      node = n;
    } else if (n->IsMap()) {
      for (const auto& [k, v] : n->pairs()) stack.push_back(v);
    } else if (n->IsSequence()) {
      for (const YamlNode* item : n->items()) stack.push_back(item);
    }
  }
  if (node == nullptr) return value_at;
  // Down the path, keeping the place of the deepest part found.
  const YamlNode* at = node;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const bool last = i + 1 == path.size();
    const YamlNode* next = nullptr;
    const YamlNode* place = nullptr;
    if (node->IsMap()) {
      for (const auto& [k, v] : node->pairs()) {
        if (k->IsScalar() && k->Scalar() == path[i]) {
          next = v;
          place = key && last ? k : v;
          break;
        }
      }
    } else if (node->IsSequence() && !path[i].empty() &&
               path[i].find_first_not_of("0123456789") == std::string::npos) {
      const std::size_t index = std::stoul(path[i]);
      if (index < node->items().size()) next = place = node->items()[index];
    }
    if (next == nullptr) break;
    node = next;
    at = place;
  }
  return SourceLocation{value_at.file, at->line() + 1, at->column() + 1};
}

}  // namespace apo::frames
