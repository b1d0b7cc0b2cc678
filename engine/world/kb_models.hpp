// Object models from the knowledge base: a `model:` name of a world model is an object frame whose slot
// `mesh` is a path relative to the frame file, with optional slots `scale` (metres per mesh unit) and
// `grasps` (kept as data).
#pragma once

#include "engine/frames/knowledge_base.hpp"
#include "engine/world/world_file.hpp"

namespace apo::world {

/// A resolver reading object frames of `kb` (which must outlive it). Throws apo::InputError at the world
/// file's `model:` position for an unknown frame or one without a `mesh` slot, and at the frame's `mesh`
/// slot for a mesh file that does not exist.
ModelResolver kb_model_resolver(const frames::KnowledgeBase& kb);

}  // namespace apo::world
