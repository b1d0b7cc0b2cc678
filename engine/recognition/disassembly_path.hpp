// The path of task models into an observed relation, chosen by the geometry (section IV.D): starting
// from the manipulated object's configuration in the post world, it is moved back out of its relation,
// one relation at a time, as Table I selects the disassembly transitions:
//   - dropping one contact group (A to S, C to A, D to B, F to C, G to D, H to E): the direction that
//     keeps every other group (N_k . d = 0) and leaves the dropped one (N_j . d > 0); by criterion 3 the
//     group dropped is the one with the fewest face pairs, then the smallest contact area;
//   - a lateral motion (B to S or A, E to S, A, B, C or D): a maintaining direction of the relation
//     (the insertion axis of E, directions of the great circle of B), followed until the disassembly
//     sweep (engine/geometry/sweep.hpp) shows the contacts change; the shortest way out is chosen.
// Each candidate motion is checked against every environment object (no interpenetration beyond the
// contact tolerance along the way), and the relation where it ends is classified from the real contacts
// there; it must be a start relation of an arc of the procedure graph into the current relation. The
// result is a chain of arcs of the graph from S (or a given start relation) to the observed relation,
// with the object's configuration at each intermediate relation: the goals of the earlier tasks.
//
// Poses X_WB of the manipulated object (body B) in the world W; directions unit vectors in W; metres.
#pragma once

#include <Eigen/Geometry>
#include <span>
#include <string>
#include <vector>

#include "engine/geometry/contact.hpp"
#include "engine/geometry/relation.hpp"
#include "engine/recognition/procedure_graph.hpp"

namespace apo::recognition {

/// Parameters of the backward search.
struct DisassemblyOptions {
  geometry::ContactTolerances contact;
  /// Spacing (m) of the interpenetration checks along a candidate motion.
  double step = 0.004;
  /// How far (m) the object is moved past the displacement where its contacts change, so that the new
  /// relation is classified away from touching faces (at most half the way to the next change).
  double clearance = 0.002;
  /// Most relations passed through (a guard; the graph is acyclic so this is never reached on a sound KB).
  int max_stages = 12;
  /// The contact directions (one per group, as classified with `contact`) the object has where it rests
  /// in the pre world; empty for an object new to the world. At every stage the motion whose resulting
  /// relation keeps the most of them is taken, before criterion 3 (which only guesses a history the pre
  /// world shows): a cube on the table pushed into a wall is slid along the table, not set down from
  /// above against the wall, whatever the areas. Among motions that keep as many, criterion 3 decides.
  std::vector<Eigen::Vector3d> pre_contact_directions_W;
};

/// The manipulated object at one relation of the path.
struct DisassemblyStage {
  geometry::Relation relation = geometry::Relation::S;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  ///< Where the relation holds.
  std::vector<geometry::ContactPair> contacts;             ///< The contact pairs there.
  geometry::Classification classification;
  /// The unit direction along which the object was moved out of this relation (zero for the last stage).
  Eigen::Vector3d d_W = Eigen::Vector3d::Zero();
  /// How far (m) it was moved along d_W to the next stage.
  double distance = 0.0;
  /// Why that direction: "dropping the contact with castle1 (1 pair, 0.0016 m^2)" or "lateral, ...".
  std::string reason;
};

enum class DisassemblyStatus {
  kFound,             ///< `stages` runs from the observed relation to the start relation.
  kNoTaskModel,       ///< No arc of the graph leads into a relation of the way (I, or S itself).
  kNoMotion,          ///< No disassembly motion leads out of a relation without collision.
  kInterpenetrating,  ///< The object interpenetrates an environment object at the observed pose.
  kMissedStart,       ///< The way reaches S without passing the required start relation.
};

struct DisassemblyPath {
  DisassemblyStatus status = DisassemblyStatus::kFound;
  /// stages[0] is the observed configuration; the last is the start relation (S unless asked otherwise).
  std::vector<DisassemblyStage> stages;
  /// The arcs in assembly order: arcs[i] goes from stages[n-1-i] to stages[n-2-i] (n = stages.size()).
  std::vector<const TaskArc*> arcs;
  /// Every candidate motion tried and the verdict, for --trace.
  std::vector<std::string> notes;
  /// A sentence for the statuses other than kFound (and a summary for kFound).
  std::string explanation;
};

/// Searches the path into the relation of `manipulated` with `environment` (both placed in W).
/// `environment_names` (same length as `environment`, or empty) names the objects in notes. The search
/// stops at `start` (S: the object came from free space). Throws std::invalid_argument for a null
/// polyhedron.
DisassemblyPath find_disassembly_path(const geometry::PlacedPolyhedron& manipulated,
                                      std::span<const geometry::PlacedPolyhedron> environment,
                                      std::span<const std::string> environment_names,
                                      const ProcedureGraph& graph,
                                      geometry::Relation start = geometry::Relation::S,
                                      const DisassemblyOptions& options = {});

}  // namespace apo::recognition
