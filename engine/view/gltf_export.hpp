// World models as binary glTF 2.0 (.glb) through tinygltf, for Blender and any glTF viewer: under one
// root node that turns apo's z-up into glTF's y-up, one node per object named as in the world, its
// translation and rotation the object's pose X_WB, its mesh the polyhedron's triangles in the object's body
// frame B (metres; objects of one model share one mesh). A sequence of worlds (a demonstration's
// observations) adds one animation with a key frame per world, so that the last key frame holds the last
// world's poses; a robot program's motion (program_motion.hpp) adds a second, one key frame per program
// key frame (docs/pictures.md).
#pragma once

#include <string>
#include <vector>

#include "engine/view/program_motion.hpp"
#include "engine/world/world.hpp"

namespace apo::view {

/// The name of the one node of the scene, parent of the objects' nodes: a quarter turn about x that
/// stands apo's z-up world upright in glTF's y-up frame (its rotation maps apo's +z to glTF's +y).
inline constexpr const char* kRootNodeName = "apo-world-z-up";

/// The world as the bytes of a .glb file: the nodes hold the objects' poses, no animation.
std::string world_glb(const world::World& world);

/// The worlds (at least one) as the bytes of a .glb file with one node per object of any of them, in
/// order of first appearance, its own transform its pose in the last world where it appears, and one
/// animation "observations" whose key frame k, at k seconds, holds the pose of every object that moves
/// in worlds[k]. An object absent from worlds[k] is at its pose in `waiting` (the warehouse; may be
/// null) when it is there, else at its pose in the first world that holds it. Objects of one name are
/// expected to have one model in every world (the first world's mesh is drawn).
std::string worlds_glb(const std::vector<world::World>& worlds, const world::World* waiting);

/// The names of the two animations of a demonstration's .glb.
inline constexpr const char* kObservationsAnimation = "observations";
inline constexpr const char* kProgramAnimation = "program";

/// worlds_glb() with a second animation, "program": the program's motion from the scene `start` (which
/// holds every object of the worlds and every task's object), key frame g at g seconds the g-th key
/// frame of the program counting every task's keys in order, holding every moving object's pose then
/// (the current task's part at its key, the others where the tasks before left them). The objects of
/// `start` that are in none of the worlds get no node.
std::string worlds_glb(const std::vector<world::World>& worlds, const world::World* waiting,
                       const world::World& start, const std::vector<TimelineTask>& program);

}  // namespace apo::view
