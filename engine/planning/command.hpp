// The robot commands of a program (program.hpp), typed: one struct per command with its fields, and one
// reader and one writer of their JSON form, which the program reader, the planner, the exporters and the
// replay share. Poses are object poses X_WB in the world, directions unit vectors in the world frame W.
//   move          from, via (optional list), to
//   guarded-move  from, direction, until (optional), max-distance (m)
//   align         to, comply (optional), mode (optional)
//   insert        from, direction, to, comply (optional), until (optional)
//   grasp         object, grasp (the task's grasp slot value, demons/grasp.hpp), pickup (optional: "in-place"
//                 when the object is taken where it rests on the work table, in contact, without detach
//                 and transport)
//   release       object
// and each command's motion parameters (macro_steps.hpp), every one present, positive and finite.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "engine/core/input_error.hpp"
#include "engine/frames/value.hpp"

namespace apo::planning {

/// A number as the program writes it: JSON tells 5 from 5.0, and a program is written back as it was
/// read (the golden programs compare byte for byte).
struct Number {
  double value = 0.0;
  std::optional<long long> integer;  ///< Set when written as an integer.
};

/// The compliance of an align or insert: perpendicular to the motion, or along unit directions d_W.
struct Compliance {
  bool perpendicular = false;
  std::vector<Eigen::Vector3d> directions_W;
};

struct MoveCommand {
  Eigen::Isometry3d X_WB_from = Eigen::Isometry3d::Identity();
  std::optional<std::vector<Eigen::Isometry3d>> X_WB_via;
  Eigen::Isometry3d X_WB_to = Eigen::Isometry3d::Identity();
};

struct GuardedMoveCommand {
  Eigen::Isometry3d X_WB_from = Eigen::Isometry3d::Identity();
  Eigen::Vector3d direction_W = Eigen::Vector3d::UnitZ();  ///< Of the motion.
  std::optional<std::string> until;
  Number max_distance;  ///< Metres, positive and finite.
};

struct AlignCommand {
  Eigen::Isometry3d X_WB_to = Eigen::Isometry3d::Identity();
  std::optional<Compliance> comply;
  std::optional<std::string> mode;
};

struct InsertCommand {
  Eigen::Isometry3d X_WB_from = Eigen::Isometry3d::Identity();
  Eigen::Vector3d direction_W = Eigen::Vector3d::UnitZ();  ///< Of the motion.
  Eigen::Isometry3d X_WB_to = Eigen::Isometry3d::Identity();
  std::optional<Compliance> comply;
  std::optional<std::string> until;
};

/// The value of a grasp command's `pickup` for an object grasped where it rests in contact.
inline constexpr const char* kInPlacePickup = "in-place";

struct GraspCommand {
  std::string object;
  frames::Value grasp;  ///< A grasp slot value (demons::grasp_from_value reads it), kept as written.
  /// Written `"pickup": "in-place"`: the object is grasped where it rests in contact on the work table
  /// (no detach, no transport); absent when it is picked up to be lifted (warehouse or work table).
  bool in_place = false;
};

struct ReleaseCommand {
  std::string object;
};

/// One robot command: its kind with its fields, and its motion parameters in the order of its schema.
struct Command {
  std::variant<MoveCommand, GuardedMoveCommand, AlignCommand, InsertCommand, GraspCommand, ReleaseCommand>
      motion;
  std::vector<std::pair<std::string, Number>> parameters;

  /// "move", "guarded-move", ... (the `command` of its JSON form).
  const char* name() const;

  /// The motion parameter `key` (the reader has checked every one is there).
  double parameter(std::string_view key) const;
};

/// Reads the JSON form of a command. Throws apo::InputError at `where`, its message starting with
/// `label` ("S-to-A#1 command 2"), for an unknown command (naming the known ones), a key the command does
/// not take (suggesting the nearest), a missing field or one of the wrong type (a pose, direction or
/// grasp that does not read, a name that is not a string, a max-distance that is not a positive finite
/// number), or a motion parameter that is missing, not positive or not finite.
Command command_from_value(const frames::Value& value, const std::string& label, const SourceLocation& where);

/// The JSON form of a command: what command_from_value reads, poses and directions rounded as
/// demons::pose_to_value writes them.
frames::Value command_to_value(const Command& command);

}  // namespace apo::planning
