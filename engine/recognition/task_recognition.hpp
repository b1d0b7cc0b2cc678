// The task recognition module (section IV of Ikeuchi & Suehiro 1994). From the world models before and
// after one observed task it finds
//   - the manipulated object (manipulated_object.hpp): the one that appeared or moved;
//   - its assembly relation with the environment before and after (contacts and classification of
//     engine/geometry);
//   - the path of assembly task models from the relation before to the one after, through the procedure
//     graph of the knowledge base (procedure_graph.hpp), chosen by the disassembly sweep of the post world
//     where several paths exist (disassembly_path.hpp), with the object's configuration at each relation
//     of the path: the goal of each task. A moved object's path starts at its relation before; when no
//     path starts there but one starts in free space, the object was lifted (detached) first, and the path
//     runs from S;
//   - for each task of the path, the task model among those that cover its transition: the most
//     specific one whose applies-when holds for the object, what it touches at the goal and the observed
//     relations (task_model_choice.hpp), with why each other one was not chosen (`choices`, and notes).
// This is the one recognition of the project: `apo recognize`, and `apo plan` through
// demons::observe_task(), both call recognize().
// An expected non-answer (nothing or several objects changed, a disassembly, interpenetrating objects, a
// transition no task model achieves or none applies to) is a status with a sentence, never an exception;
// two equally specific applicable task models are the knowledge base's fault: apo::InputError.
//
// Poses X_WB of the manipulated object (body B) in the world W, unit directions in W, metres and radians.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "engine/frames/knowledge_base.hpp"
#include "engine/geometry/contact.hpp"
#include "engine/geometry/relation.hpp"
#include "engine/recognition/disassembly_path.hpp"
#include "engine/recognition/manipulated_object.hpp"
#include "engine/recognition/parameters.hpp"
#include "engine/recognition/procedure_graph.hpp"
#include "engine/recognition/task_model_choice.hpp"
#include "engine/world/world.hpp"

namespace apo::recognition {

/// Tolerances of recognition.
struct RecognitionOptions {
  geometry::ContactTolerances contact;
  PoseChangeTolerance pose;
  DisassemblyOptions sweep;  ///< Its `contact` is replaced by `contact` above.

  /// The tolerances of the parameters frame, as read by Parameters::from_knowledge_base (parameters.hpp).
  static RecognitionOptions from_parameters(const Parameters& parameters);
};

enum class RecognitionStatus {
  kRecognized,  ///< `tasks` holds the path of task models.
  kNoManipulatedObject,
  kSeveralManipulatedObjects,
  kObjectRemoved,     ///< An object disappeared: a disassembly.
  kInterpenetrating,  ///< The manipulated object interpenetrates the environment (before or after).
  kNoTaskModel,       ///< No chain of task models achieves the observed transition.
};

/// The name of a status as the JSON output spells it ("recognized", "no-manipulated-object", ...).
const char* status_name(RecognitionStatus status);

/// One task of the recognised path, in assembly order.
struct RecognizedTask {
  std::string task_model;  ///< The frame name, e.g. "S-to-E".
  geometry::Relation start = geometry::Relation::S;
  geometry::Relation end = geometry::Relation::S;
  std::string action;  ///< The motion macro.
  /// The object where the task's end relation holds: the post-world pose for the last task, else the
  /// configuration the disassembly sweep found.
  Eigen::Isometry3d X_WB_goal = Eigen::Isometry3d::Identity();
  /// The unit direction along which the sweep moved the object out of the end relation: the task's
  /// approach comes along its opposite (the contact normal, or the insertion axis pointing out).
  Eigen::Vector3d d_W = Eigen::Vector3d::Zero();
  /// How far the sweep moved the object along d_W to the task's start relation (m).
  double distance = 0.0;
  /// The contact directions (one per group) at the goal.
  std::vector<Eigen::Vector3d> contact_directions_W;
  /// Why the sweep chose d_W.
  std::string reason;
};

/// The answer for one pair of world models.
struct Recognition {
  RecognitionStatus status = RecognitionStatus::kRecognized;
  std::string explanation;  ///< A sentence: the path found, or why there is none.
  ManipulatedObject manipulated;
  geometry::Relation before = geometry::Relation::S;
  geometry::Relation after = geometry::Relation::S;
  geometry::Classification after_classification;
  /// The relation before as classified (S with no directions for a new object): what a picture shows.
  geometry::Classification before_classification;
  std::vector<geometry::ContactPair> contacts_after;  ///< `environment` indexes `contact_with`.
  std::vector<std::string> contact_with;              ///< The environment objects' names.
  std::vector<RecognizedTask> tasks;                  ///< Assembly order.
  /// Per task (same order as `tasks`): the task model chosen among those of its transition, and why
  /// the others were not.
  std::vector<TaskModelChoice> choices;
  /// The path as the sweep found it (stages[0] is the post configuration): what the demons read.
  DisassemblyPath path;
  /// True when the object moved, no path starts at its relation before, and `tasks` start from S: it was
  /// detached (lifted) first.
  bool lifted = false;
  /// The manipulated object's pose in the pre world (when it moved) and in the post world.
  Eigen::Isometry3d X_WB_pre = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_WB_post = Eigen::Isometry3d::Identity();
  /// The reasoning, line by line (for --trace).
  std::vector<std::string> notes;
};

/// Recognises the task that turned `pre` into `post`. The objects' polyhedra must be loaded. Object
/// frames for applies-when conditions come from `graph.knowledge_base()` (none: objects have no frame).
/// Throws apo::InputError when two applicable task models of one task are equally specific.
Recognition recognize(const world::World& pre, const world::World& post, const ProcedureGraph& graph,
                      const RecognitionOptions& options);

}  // namespace apo::recognition
