// The disassembly sweep of Ikeuchi & Suehiro (1994), section IV.D (the stick-into-block example):
// translating the manipulated object along a direction d from its observed configuration, the sequence of
// assembly relations it passes through and the displacement at which each begins. Recognition uses it to
// choose the path into a relation (S-to-E directly, or via A, B, C or D).
//
// A contact detaches at once when d leaves its face (N . d > 0), forbids d when d runs into it
// (N . d < 0), and slides when d is parallel to it (N . d = 0, within the angle tolerance): a sliding
// contact lasts while the translated manipulated face still overlaps the environment face along d, which
// the projections of both faces' vertices on d decide.
//
// Points and directions in the world frame W, lengths in metres, angles in radians.
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "engine/geometry/relation.hpp"

namespace apo::geometry {

/// One contact face pair, as plain data.
struct SweepContact {
  /// Outward normal of the environment face, pointing towards the manipulated object (any length > 0).
  Eigen::Vector3d normal_W = Eigen::Vector3d::UnitZ();
  /// Vertices of the manipulated object's contact face (a polygon; at least one vertex).
  std::vector<Eigen::Vector3d> manipulated_face_W;
  /// Vertices of the environment object's contact face (a polygon; at least one vertex).
  std::vector<Eigen::Vector3d> environment_face_W;
};

/// A stretch of the sweep over which the set of active contacts does not change.
struct SweepStage {
  Relation relation = Relation::S;
  /// Displacement along d (m) at which the stage begins. The first stage is the configuration at rest and
  /// begins at 0; a stage that follows the contacts detaching at once also begins at 0 (meaning 0+).
  double begins_at = 0.0;
  /// Indices (into the contacts given) of the contacts held during the stage, ascending.
  std::vector<int> active_contacts;
};

/// Whether the sweep could run.
enum class SweepStatus {
  kFree,     ///< d is admissible: `stages` runs from the relation at rest to S.
  kBlocked,  ///< Some contact forbids d (N . d < 0): `blocking_contacts` names them, `stages` is empty.
};

/// The outcome of a sweep.
struct SweepResult {
  SweepStatus status = SweepStatus::kFree;
  std::vector<SweepStage> stages;
  std::vector<int> blocking_contacts;
};

/// Sweeps the manipulated object along `d_W` (any length > 0). Directions within `angle_tolerance` (rad)
/// of a face count as sliding on it (and classification groups normals within it); end displacements
/// within `distance_tolerance` (m) of each other, or of 0, are one event. Stages are emitted at every
/// change of the active contacts, so consecutive stages may share a relation (see relation_path()).
/// Throws std::invalid_argument for a zero or non-finite normal or direction, a face without vertices,
/// a non-finite vertex, or a negative tolerance.
SweepResult disassembly_sweep(std::span<const SweepContact> contacts, const Eigen::Vector3d& d_W,
                              double angle_tolerance = kDefaultAngleTolerance,
                              double distance_tolerance = 1e-6);

/// The relations of the stages in order, with consecutive repeats removed (e.g. E, C, A, S).
std::vector<Relation> relation_path(const SweepResult& result);

}  // namespace apo::geometry
