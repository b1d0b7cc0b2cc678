// Demons: C++ functions registered by name, each declaring the arguments it takes (name, required or
// not, doc, type) and what it returns (type, doc). A frame names a demon in its `if-needed` facet
// (computes a slot's value when the slot is first read) or `if-added` facet (runs when the slot gets a
// value). The registry is fixed before runs begin and only read during them; it is also the one source
// of the demons' documentation (`apo kb demons`, kb/DEMONS.md).
//
//   registry.add({"offset-along",
//                 {{"from", true, "a pose", "pose"}, {"along", true, "a unit direction", "direction"},
//                  {"distance", true, "metres", "length"}},
//                 "offset a pose along a direction",
//                 [](DemonContext& c) { ... return Value(...); },
//                 {"pose", "`from` translated by `distance` along `along`"}});
#pragma once

#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/frames/value.hpp"

namespace apo::frames {

class DemonContext;

/// An argument a demon takes. Bound in the frame by `args: {NAME: slot-or-constant}`; an argument not
/// bound there reads the slot of the same name, if the frame has one.
/// `type` is a type name as slots use it (kb check's types: number, length, pose, direction, list, a
/// frame name...), or "slot" for an argument that must name a slot (read as written, not as its value).
struct DemonArgument {
  DemonArgument(std::string name_, bool required_ = true, std::string doc_ = {},
                std::string type_ = "any")  // NOLINT: implicit from a name
      : name(std::move(name_)), required(required_), doc(std::move(doc_)), type(std::move(type_)) {}
  std::string name;
  bool required = true;
  std::string doc;
  std::string type = "any";
};

/// What a demon returns: the type of the value (as for slots) and what it is.
struct DemonResult {
  std::string type = "any";
  std::string doc;
};

/// The C++ side of a demon: reads its arguments through the context and returns the slot's value
/// (`if-needed`) or anything (`if-added`, whose result is ignored). Throws to fail: apo::InputError for
/// bad input (its location is kept), any other std::exception becomes an InputError at the facet.
using DemonFunction = std::function<Value(DemonContext&)>;

/// A registered demon.
struct Demon {
  std::string name;
  std::vector<DemonArgument> arguments;
  std::string doc;
  DemonFunction function;
  DemonResult returns = {};  // "= {}": registrations that leave it out still compile warning-free.

  /// The declared argument `name`, or nullptr.
  const DemonArgument* argument(std::string_view name) const;
};

/// Demons by name.
class DemonRegistry {
 public:
  /// Registers `demon`. Throws std::logic_error when the name is taken or the function is empty.
  void add(Demon demon);
  /// The demon named `name`, or nullptr.
  const Demon* find(std::string_view name) const;
  /// Every demon, sorted by name.
  std::vector<const Demon*> all() const;
  std::size_t size() const { return demons_.size(); }

 private:
  std::map<std::string, Demon, std::less<>> demons_;
};

}  // namespace apo::frames
