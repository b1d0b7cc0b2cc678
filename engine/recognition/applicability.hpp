// When a task model applies: the conditions of its `applies-when` slot (declared in kb/tasks/
// task-model.yaml), parsed once when the procedure graph is built and evaluated for each recognised task.
// A missing or empty `applies-when` always holds. Every key given must hold (they are ANDed):
//
//   applies-when:
//     value:
//       object-is-a: peg                      # NAME or [NAME, ...]: the manipulated object's frame is-a one
//       object-slots:                         # SLOT: {OP: BOUND, ...}; every comparison must hold
//         hole-clearance: {below: 0.0005}     # OP: below (<), above (>), at-most (<=), at-least (>=),
//         mass: {at-least: 0.2, below: 2}     #     equals (==; a number, string or boolean)
//       touches-is-a: block                   # NAME or [NAME, ...]: at the task's goal the object touches
//                                             #   an object whose frame is-a one of them
//       observed-before: [S]                  # LETTER or [LETTER, ...]: the object's relation before the
//       observed-after: [E, H]                #   observed task / after it (the whole path's ends)
//
// (written under `value:` because a bare map in a slot is read as facets.) An object given by `mesh:`
// has no frame: object-is-a and object-slots fail for it. A slot the object's frame does not have fails
// its comparisons. Bad conditions throw apo::InputError at their key or value: an unknown key, a class
// or environment name that is no frame of the knowledge base, a slot that no frame declares, an unknown
// operator, a non-numeric bound of below/above/at-most/at-least, a letter that is no relation.
#pragma once

#include <string>
#include <vector>

#include "engine/frames/knowledge_base.hpp"
#include "engine/geometry/relation.hpp"

namespace apo::recognition {

/// What a condition is evaluated against: one task of a recognised path.
struct ApplicabilityContext {
  std::string object;                           ///< The manipulated object's name in the world.
  const frames::Frame* object_frame = nullptr;  ///< Its object frame; null for an object given by mesh.
  /// The objects it touches at the task's goal, with their frames (null: given by mesh).
  std::vector<std::pair<std::string, const frames::Frame*>> touching;
  geometry::Relation observed_before = geometry::Relation::S;
  geometry::Relation observed_after = geometry::Relation::S;
};

/// One comparison of an object slot with a bound.
struct SlotComparison {
  std::string slot;
  std::string op;  ///< below, above, at-most, at-least, equals.
  frames::Value bound;
};

/// The parsed `applies-when` of one task model.
class Applicability {
 public:
  /// Parses `frame`'s applies-when (inherited like any slot). Throws apo::InputError (at the key or
  /// value at fault, in the file that writes it) for a bad condition.
  static Applicability of(const frames::Frame& frame, const frames::KnowledgeBase& kb);

  /// True when there is no condition.
  bool always() const { return atoms_.empty(); }
  /// True when every condition holds for `context`; `why` gets a sentence: what held, or the first
  /// condition that failed ("object block1 (block) is not a peg").
  bool holds(const ApplicabilityContext& context, std::string* why) const;
  /// The conditions one by one, in a canonical text ("object-slots.hole-clearance below 0.0005"),
  /// sorted: two models whose atoms are the same apply to the same tasks.
  const std::vector<std::string>& atoms() const { return atoms_; }

 private:
  std::vector<const frames::Frame*> object_is_a_;
  std::vector<SlotComparison> object_slots_;
  std::vector<const frames::Frame*> touches_is_a_;
  std::vector<geometry::Relation> observed_before_;
  std::vector<geometry::Relation> observed_after_;
  std::vector<std::string> atoms_;
};

}  // namespace apo::recognition
