#include "engine/frames/frame_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdlib>
#include <regex>

namespace apo::frames {

// Gives the loader access to Frame's private members.
struct FrameBuilder {
  static std::unique_ptr<Frame> make() { return std::unique_ptr<Frame>(new Frame()); }
  static std::string& name(Frame& f) { return f.name_; }
  static SourceLocation& where(Frame& f) { return f.where_; }
  static std::string& doc(Frame& f) { return f.doc_; }
  static std::vector<std::string>& parent_names(Frame& f) { return f.parent_names_; }
  static std::vector<SourceLocation>& parent_where(Frame& f) { return f.parent_where_; }
  static std::vector<SlotDefinition>& own_slots(Frame& f) { return f.own_slots_; }
};

namespace detail {
namespace {

SourceLocation place(const std::string& file, const YAML::Mark& mark) {
  if (mark.line < 0) return {file};
  return {file, mark.line + 1, mark.column + 1};
}

class Parser {
 public:
  Parser(const std::string& file, std::vector<Diagnostic>& diagnostics)
      : file_(file), diagnostics_(diagnostics) {}

  void error(const YAML::Node& node, std::string message) {
    diagnostics_.push_back({Diagnostic::Severity::kError, place(file_, node.Mark()), std::move(message)});
  }

  Value to_value(const YAML::Node& node) { return yaml_to_value(node); }

  std::optional<DemonCall> demon_call(const YAML::Node& node, const std::string& facet,
                                      const std::string& slot, const std::string& frame) {
    if (!node.IsScalar() || node.Scalar().empty()) {
      error(node, "facet '" + facet + "' of slot '" + slot + "' in frame '" + frame + "' must name a demon");
      return std::nullopt;
    }
    return DemonCall{node.Scalar(), place(file_, node.Mark())};
  }

  void parse_args(const YAML::Node& node, SlotDefinition& def, const std::string& frame) {
    if (!node.IsMap()) {
      error(node,
            "'args' of slot '" + def.name + "' in frame '" + frame + "' must be a map NAME: SLOT-OR-VALUE");
      return;
    }
    for (const auto& kv : node) {
      DemonArgumentBinding b;
      b.name = kv.first.Scalar();
      b.where = place(file_, kv.second.Mark());
      if (def.arg(b.name) != nullptr) {
        error(kv.first,
              "argument '" + b.name + "' bound twice in slot '" + def.name + "' of frame '" + frame + "'");
        continue;
      }
      // A string names a slot; {value: X} or any other value is a constant.
      if (kv.second.IsScalar() && to_value(kv.second).is_string()) {
        b.is_slot = true;
        b.slot = kv.second.Scalar();
      } else if (kv.second.IsMap() && kv.second.size() == 1 && kv.second["value"]) {
        b.constant = to_value(kv.second["value"]);
      } else {
        b.constant = to_value(kv.second);
      }
      def.args.push_back(std::move(b));
    }
  }

  SlotDefinition parse_slot(const YAML::Node& key, const YAML::Node& node, const std::string& frame) {
    SlotDefinition def;
    def.name = key.Scalar();
    def.where = place(file_, key.Mark());
    // A map is a set of facets; anything else is the slot's value; nothing declares the slot only.
    if (node.IsNull()) return def;
    if (!node.IsMap()) {
      def.value = Located<Value>{to_value(node), place(file_, node.Mark())};
      return def;
    }
    for (const auto& kv : node) {
      const std::string facet = kv.first.IsScalar() ? kv.first.Scalar() : std::string("?");
      const SourceLocation at = place(file_, kv.second.Mark());
      if (facet == "value") {
        def.value = Located<Value>{to_value(kv.second), at};
      } else if (facet == "default") {
        def.default_value = Located<Value>{to_value(kv.second), at};
      } else if (facet == "if-needed") {
        def.if_needed = demon_call(kv.second, facet, def.name, frame);
      } else if (facet == "if-added") {
        def.if_added = demon_call(kv.second, facet, def.name, frame);
      } else if (facet == "type" || facet == "doc") {
        if (!kv.second.IsScalar()) {
          error(kv.second,
                "facet '" + facet + "' of slot '" + def.name + "' in frame '" + frame + "' must be a string");
          continue;
        }
        (facet == "type" ? def.type : def.doc) = Located<std::string>{kv.second.Scalar(), at};
      } else if (facet == "args") {
        parse_args(kv.second, def, frame);
      } else {
        error(kv.first,
              "unknown facet '" + facet + "' in slot '" + def.name + "' of frame '" + frame +
                  "' (facets: value, default, if-needed, if-added, type, doc, args; write a map value "
                  "as {value: {...}})");
      }
    }
    return def;
  }

  std::unique_ptr<Frame> parse_document(const YAML::Node& doc) {
    if (!doc.IsMap()) {
      error(doc, "a frame document must be a map with keys frame, is-a, doc, slots");
      return nullptr;
    }
    const YAML::Node name = doc["frame"];
    if (!name || !name.IsScalar() || name.Scalar().empty()) {
      error(name ? name : doc, "a frame document needs 'frame: NAME'");
      return nullptr;
    }
    auto frame = FrameBuilder::make();
    const std::string& frame_name = name.Scalar();
    FrameBuilder::name(*frame) = frame_name;
    FrameBuilder::where(*frame) = place(file_, name.Mark());
    if (frame_name.find('#') != std::string::npos || frame_name.find_first_of(" \t") != std::string::npos) {
      error(name, "frame name '" + frame_name + "' must not contain '#' or spaces");
    }
    for (const auto& kv : doc) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("?");
      const YAML::Node& v = kv.second;
      if (key == "frame") continue;
      if (key == "is-a") {
        // A name or a list of names.
        std::vector<YAML::Node> items;
        if (v.IsScalar()) {
          items.push_back(v);
        } else if (v.IsSequence()) {
          for (const auto& item : v) items.push_back(item);
        } else if (!v.IsNull()) {
          error(v, "'is-a' of frame '" + frame_name + "' must be a frame name or a list of names");
        }
        for (const auto& item : items) {
          if (!item.IsScalar() || item.Scalar().empty()) {
            error(item, "'is-a' of frame '" + frame_name + "' must list frame names");
            continue;
          }
          auto& names = FrameBuilder::parent_names(*frame);
          if (std::find(names.begin(), names.end(), item.Scalar()) != names.end()) {
            error(item, "frame '" + frame_name + "' lists parent '" + item.Scalar() + "' twice");
            continue;
          }
          names.push_back(item.Scalar());
          FrameBuilder::parent_where(*frame).push_back(place(file_, item.Mark()));
        }
      } else if (key == "doc") {
        if (v.IsScalar()) {
          FrameBuilder::doc(*frame) = v.Scalar();
        } else {
          error(v, "'doc' of frame '" + frame_name + "' must be a string");
        }
      } else if (key == "slots") {
        if (v.IsNull()) continue;
        if (!v.IsMap()) {
          error(v, "'slots' of frame '" + frame_name + "' must be a map SLOT: VALUE-OR-FACETS");
          continue;
        }
        auto& slots = FrameBuilder::own_slots(*frame);
        for (const auto& skv : v) {
          if (!skv.first.IsScalar() || skv.first.Scalar().empty()) {
            error(skv.first, "a slot name in frame '" + frame_name + "' must be a string");
            continue;
          }
          const std::string& slot = skv.first.Scalar();
          if (std::any_of(slots.begin(), slots.end(),
                          [&](const SlotDefinition& s) { return s.name == slot; })) {
            error(skv.first, "duplicate slot '" + slot + "' in frame '" + frame_name + "'");
            continue;
          }
          slots.push_back(parse_slot(skv.first, skv.second, frame_name));
          slots.back().frame = frame.get();
        }
      } else {
        error(kv.first,
              "unknown key '" + key + "' in frame '" + frame_name + "' (keys: frame, is-a, doc, slots)");
      }
    }
    return frame;
  }

 private:
  const std::string& file_;
  std::vector<Diagnostic>& diagnostics_;
};

}  // namespace

// A YAML node as a Value: plain scalars are typed (null, bool, integer, float), quoted ones are strings.
Value yaml_to_value(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      return nullptr;
    case YAML::NodeType::Sequence: {
      Value list = Value::array();
      for (const auto& item : node) list.push_back(yaml_to_value(item));
      return list;
    }
    case YAML::NodeType::Map: {
      Value map = Value::object();
      for (const auto& kv : node) map[kv.first.Scalar()] = yaml_to_value(kv.second);
      return map;
    }
    case YAML::NodeType::Scalar:
      break;
  }
  const std::string& s = node.Scalar();
  if (node.Tag() == "!") return s;  // Quoted.
  if (s == "~" || s == "null" || s == "Null" || s == "NULL") return nullptr;
  if (s == "true" || s == "True" || s == "TRUE") return true;
  if (s == "false" || s == "False" || s == "FALSE") return false;
  static const std::regex integer(R"([-+]?[0-9]+)");
  static const std::regex real(R"([-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?)");
  if (std::regex_match(s, integer)) {
    errno = 0;
    const long long v = std::strtoll(s.c_str(), nullptr, 10);
    if (errno == 0) return v;
    return std::strtod(s.c_str(), nullptr);
  }
  if (std::regex_match(s, real)) return std::strtod(s.c_str(), nullptr);
  return s;
}

const std::vector<std::string>& facet_names() {
  static const std::vector<std::string> names{"value", "default", "if-needed", "if-added",
                                              "type",  "doc",     "args"};
  return names;
}

std::vector<std::unique_ptr<Frame>> parse_frames(std::string_view text, const std::string& file,
                                                 std::vector<Diagnostic>& diagnostics) {
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(std::string(text));
  } catch (const YAML::Exception& e) {
    diagnostics.push_back({Diagnostic::Severity::kError, place(file, e.mark), "YAML syntax error: " + e.msg});
    return {};
  }
  Parser parser(file, diagnostics);
  std::vector<std::unique_ptr<Frame>> frames;
  for (const auto& doc : documents) {
    if (doc.IsNull()) continue;  // An empty document (a file of comments, a trailing ---).
    if (auto frame = parser.parse_document(doc)) frames.push_back(std::move(frame));
  }
  return frames;
}

}  // namespace detail
}  // namespace apo::frames
