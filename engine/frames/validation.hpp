// `apo kb check`: every problem of a knowledge base in one pass, each with its place. On top of what
// loading finds (YAML syntax, unknown key or facet, duplicate frame, unknown parent, is-a cycle,
// inconsistent hierarchy) it checks what needs the demon registry and the resolved frames: unknown
// demons, `args` naming no slot or no argument of the demon, missing demon arguments, unknown types,
// values of the wrong type or outside their enumeration, slots declared nowhere (with the nearest
// declared name), required slots a concrete frame leaves unfilled, `path` values naming no file; and it
// warns where two parents give a slot different definitions and neither
// is more specific (the linearisation then picks one silently).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "engine/frames/demon_registry.hpp"
#include "engine/frames/diagnostic.hpp"
#include "engine/frames/knowledge_base.hpp"

namespace apo::frames {

/// Checks a loaded knowledge base against `demons`; returns the problems found (errors and warnings),
/// in file order.
std::vector<Diagnostic> check(const KnowledgeBase& kb, const DemonRegistry& demons);

/// Loads `dir` collecting problems and checks it: every problem, load and check, sorted by place.
std::vector<Diagnostic> check_directory(const std::filesystem::path& dir, const DemonRegistry& demons);

/// Sorts diagnostics by file, line, column (stable otherwise).
void sort_by_place(std::vector<Diagnostic>& diagnostics);

/// The frame whose descendants are enumerated types: a type frame is-a `enumeration` lists in its slot
/// `values` the values a slot of that type may take.
inline constexpr const char* kEnumerationFrame = "enumeration";

/// The allowed values of enumerated type `type` (a list; empty when the frame gives none), or nullptr
/// when `type` is no enumeration.
const Value* enumeration_values(const KnowledgeBase& kb, const std::string& type);

/// True when `value` fits type `type`: one of number, integer, string, boolean, list, map, any, frame
/// (a string naming a frame), the shapes other modules store (length: a number; path: a string; pose and
/// grasp: a map; direction: a list of three numbers), an enumeration (one of its `values`), or the name
/// of another frame F (a string naming a frame that is-a F). Null fits every type (no value yet).
bool fits_type(const KnowledgeBase& kb, const std::string& type, const Value& value);

/// True when `type` is a type name fits_type() knows.
bool known_type(const KnowledgeBase& kb, const std::string& type);

}  // namespace apo::frames
