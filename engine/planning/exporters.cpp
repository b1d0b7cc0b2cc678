#include "engine/planning/exporters.hpp"

#include <cstdio>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <variant>

#include "engine/demons/grasp.hpp"
#include "engine/demons/pose_value.hpp"
#include "engine/planning/macro_steps.hpp"

namespace apo::planning {

using frames::Value;

namespace {

std::string num(double x, const char* format = "%.4f") {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, format, x == 0.0 ? 0.0 : x);
  std::string s = buffer;
  if (s == "-0.0000" || s == "-0.000000") s = s.substr(1);
  return s;
}

std::string pose_text(const Eigen::Isometry3d& X_WB) {
  const Eigen::Vector3d p = X_WB.translation();
  const Eigen::Vector3d rpy = demons::rpy_degrees(X_WB);
  return "(" + num(p.x()) + ", " + num(p.y()) + ", " + num(p.z()) + ") m rpy (" + num(rpy.x(), "%.1f") +
         ", " + num(rpy.y(), "%.1f") + ", " + num(rpy.z(), "%.1f") + ") deg";
}

std::string vector_text(const Eigen::Vector3d& d) {
  return "(" + num(d.x(), "%.3f") + ", " + num(d.y(), "%.3f") + ", " + num(d.z(), "%.3f") + ")";
}

std::string comply_text(const std::optional<Compliance>& c) {
  if (!c) return "none";
  if (c->perpendicular) return "perpendicular";
  std::string s;
  for (const Eigen::Vector3d& d : c->directions_W) s += (s.empty() ? "" : ", ") + vector_text(d);
  return s;
}

// The motion parameters of a command, "speed 0.01 m/s, acceleration 0.1 m/s^2, ...".
std::string parameters_text(const Command& c) {
  const CommandSchema* schema = command_schema(c.name());
  std::string s;
  for (const MotionParameter& p : schema->parameters)
    s += (s.empty() ? "" : ", ") + p.key + " " + num(c.parameter(p.key), "%g") + " " + p.unit;
  return s;
}

// The text of each command after its name.
struct TextLine {
  std::ostream& out;
  void operator()(const MoveCommand& m) const {
    out << " " << pose_text(m.X_WB_from);
    if (m.X_WB_via) {
      for (const Eigen::Isometry3d& via : *m.X_WB_via) out << "\n      via " << pose_text(via);
    }
    out << "\n      to " << pose_text(m.X_WB_to);
  }
  void operator()(const GuardedMoveCommand& g) const {
    out << " from " << pose_text(g.X_WB_from) << "\n      along " << vector_text(g.direction_W) << " until "
        << g.until.value_or("contact") << ", at most " << num(g.max_distance.value, "%.3f") << " m";
  }
  void operator()(const AlignCommand& a) const {
    out << " to " << pose_text(a.X_WB_to) << "\n      comply " << comply_text(a.comply) << ", "
        << a.mode.value_or("");
  }
  void operator()(const InsertCommand& i) const {
    out << " from " << pose_text(i.X_WB_from) << "\n      along " << vector_text(i.direction_W) << " to "
        << pose_text(i.X_WB_to) << "\n      comply " << comply_text(i.comply) << " until "
        << i.until.value_or("goal");
  }
  void operator()(const GraspCommand& g) const {
    out << " " << g.object << (g.in_place ? " in place" : "") << " with "
        << g.grasp.value("name", std::string("?"));
    // A suction grasp has no width; a grasp of another gripper than the default names it.
    if (g.grasp.value("gripper-kind", std::string()) == "suction") {
      out << ", suction cup of " << g.grasp.value("gripper", std::string("?"));
      return;
    }
    out << ", width " << num(g.grasp.value("width", 0.0), "%.3f") << " m";
    if (g.grasp.contains("gripper")) out << ", gripper " << g.grasp.value("gripper", std::string("?"));
  }
  void operator()(const ReleaseCommand& r) const { out << " " << r.object; }
};

}  // namespace

std::string export_json(const Program& program) { return program_to_json(program).dump(2) + "\n"; }

std::string export_text(const Program& program) {
  std::ostringstream out;
  out << "program " << program.name << " (" << program.tasks.size() << " tasks)\n";
  for (const ProgramTask& t : program.tasks) {
    out << "\n"
        << t.instance << "  " << t.kind << " of " << t.object << ", observation " << t.observation << "\n";
    if (t.slots.contains("grasp") && t.slots["grasp"].is_object()) {
      out << "  grasp " << t.slots["grasp"].value("name", std::string("?")) << "\n";
    }
    for (const Command& c : t.commands) {
      out << "  " << c.name();
      std::visit(TextLine{out}, c.motion);
      const std::string parameters = parameters_text(c);
      if (!parameters.empty()) out << "\n      " << parameters;
      out << "\n";
    }
  }
  return out.str();
}

namespace {

// p[x, y, z, rx, ry, rz] of a tool pose.
std::string ur_pose(const Eigen::Isometry3d& X_WG) {
  const Eigen::AngleAxisd aa(X_WG.rotation());
  const Eigen::Vector3d r = aa.axis() * aa.angle();
  const Eigen::Vector3d p = X_WG.translation();
  return "p[" + num(p.x(), "%.6f") + ", " + num(p.y(), "%.6f") + ", " + num(p.z(), "%.6f") + ", " +
         num(r.x(), "%.6f") + ", " + num(r.y(), "%.6f") + ", " + num(r.z(), "%.6f") + "]";
}

// The rotation whose z axis is `z` (a task frame for force_mode), as an axis-angle pose at the origin.
std::string ur_task_frame(const Eigen::Vector3d& z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), z.normalized()).toRotationMatrix();
  return ur_pose(X);
}

// Motion parameter `key` of a command as URScript writes it.
std::string ur_parameter(const Command& c, const char* key) { return num(c.parameter(key), "%g"); }

// "a=..., v=..." of a movel.
std::string ur_av(const Command& c) {
  return "a=" + ur_parameter(c, "acceleration") + ", v=" + ur_parameter(c, "speed");
}

// A pose slot value of task `t` as X_WB (the grasp's entry configuration).
Eigen::Isometry3d slot_pose(const ProgramTask& t, const char* slot) {
  try {
    return demons::pose_from_value(t.slots.contains(slot) ? t.slots[slot] : Value(),
                                   std::string("slot ") + slot);
  } catch (const InputError& e) {
    throw InputError(t.where, "task " + t.instance + ": " + e.message());
  }
}

// The force_mode task frame and selection vector of a compliant motion along `direction_W` (the motion's,
// if it has one): compliant along the named directions, or perpendicular to the motion, position
// controlled otherwise.
std::pair<std::string, std::string> ur_compliance(const std::optional<Compliance>& comply,
                                                  const Eigen::Vector3d* direction_W) {
  if (comply && comply->perpendicular && direction_W != nullptr)
    return {ur_task_frame(*direction_W), "[1, 1, 0, 0, 0, 0]"};
  if (comply && comply->perpendicular) return {"p[0, 0, 0, 0, 0, 0]", "[1, 1, 0, 0, 0, 0]"};
  if (comply && !comply->directions_W.empty())
    return {ur_task_frame(comply->directions_W.front()), "[0, 0, 1, 0, 0, 0]"};
  return {"p[0, 0, 0, 0, 0, 0]", "[0, 0, 0, 0, 0, 0]"};
}

// The tool output that holds a part: 0 closes the parallel jaw, 1 opens the suction valve
// (docs/authoring.md).
constexpr int kJawOutput = 0;
constexpr int kSuctionOutput = 1;

// The URScript lines of each command of task `t`, whose grasp is `grasp` (X_BG).
struct UrLines {
  std::ostream& out;
  const Command& c;
  const ProgramTask& t;
  const demons::Grasp& grasp;
  const Eigen::Isometry3d& X_BG;

  bool suction() const { return grasp.kind == recognition::GripperKind::kSuction; }
  // " (gripper NAME)" for a grasp of another gripper than the default one.
  std::string which() const {
    return grasp.gripper == recognition::kDefaultGripper ? "" : " (gripper " + grasp.gripper + ")";
  }

  std::string tool(const Eigen::Isometry3d& X_WB) const { return ur_pose(X_WB * X_BG); }

  void operator()(const MoveCommand& m) const {
    if (m.X_WB_via) {
      for (const Eigen::Isometry3d& via : *m.X_WB_via)
        out << "  movel(" << tool(via) << ", " << ur_av(c) << ")\n";
    }
    out << "  movel(" << tool(m.X_WB_to) << ", " << ur_av(c) << ")\n";
  }
  void operator()(const GuardedMoveCommand& g) const {
    const double distance = g.max_distance.value;
    const Eigen::Isometry3d end = Eigen::Translation3d(g.direction_W * distance) * g.X_WB_from;
    out << "  apo_guarded_move(" << tool(end) << ", " << ur_parameter(c, "contact-force") << ", "
        << ur_parameter(c, "acceleration") << ", " << ur_parameter(c, "speed") << ", "
        << ur_parameter(c, "timeout") << ")  # at most " << num(distance, "%.3f") << " m\n";
  }
  void operator()(const AlignCommand& a) const { compliant(a.X_WB_to, a.comply, nullptr); }
  void operator()(const InsertCommand& i) const { compliant(i.X_WB_to, i.comply, &i.direction_W); }
  void operator()(const GraspCommand& g) const {
    if (g.in_place)
      out << "  # " << g.object << " is grasped in place, where it rests (no detach, no transport)\n";
    if (suction()) {
      // The jaw output stays off: the suction gripper is mounted, the valve holds the part.
      out << "  set_tool_digital_out(" << kSuctionOutput << ", False)  # suction off" << which() << "\n"
          << "  movel(" << tool(slot_pose(t, "entry-configuration")) << ", " << ur_av(c) << ")\n"
          << "  set_tool_digital_out(" << kSuctionOutput << ", True)  # suction on, the cup seals on "
          << g.object << "\n"
          << "  sleep(0.5)\n";
      return;
    }
    out << "  set_tool_digital_out(" << kJawOutput << ", False)  # open" << which() << "\n"
        << "  movel(" << tool(slot_pose(t, "entry-configuration")) << ", " << ur_av(c) << ")\n"
        << "  set_tool_digital_out(" << kJawOutput << ", True)  # close on " << g.object << ", width "
        << num(g.grasp.value("width", 0.0), "%.3f") << " m\n"
        << "  sleep(0.5)\n";
  }
  void operator()(const ReleaseCommand& r) const {
    out << "  set_tool_digital_out(" << (suction() ? kSuctionOutput : kJawOutput) << ", False)  # "
        << (suction() ? "suction off, " : "") << "release " << r.object << "\n"
        << "  sleep(0.5)\n";
  }

  // An align or insert under force mode. Its limits: the speed along the complied axes (m/s), the
  // deviation (rad) about them. UR force mode has no stiffness: the compliance gain is the replay's and
  // other controllers', written here as a comment.
  void compliant(const Eigen::Isometry3d& X_WB_to, const std::optional<Compliance>& comply,
                 const Eigen::Vector3d* direction_W) const {
    const auto [frame, selection] = ur_compliance(comply, direction_W);
    const std::string v = ur_parameter(c, "speed");
    out << "  force_mode(" << frame << ", " << selection << ", [0, 0, 0, 0, 0, 0], 2, [" << v << ", " << v
        << ", " << v << ", 0.1, 0.1, 0.1])\n"
        << "  apo_compliant_move(" << tool(X_WB_to) << ", " << ur_parameter(c, "force-limit") << ", "
        << ur_parameter(c, "acceleration") << ", " << v << ", " << ur_parameter(c, "timeout") << ")  # "
        << c.name() << ", compliance " << ur_parameter(c, "compliance-gain") << " N/m\n"
        << "  end_force_mode()\n";
  }
};

// The URScript functions every program calls: a guarded and a compliant move.
const char* ur_functions() {
  return "  global apo_moving = False\n"
         "  # A guarded move: a linear move (a m/s^2, v m/s) stopped at the first contact force above the\n"
         "  # limit (N), or when it has run for timeout (s).\n"
         "  def apo_guarded_move(target, limit, a, v, timeout):\n"
         "    thread apo_guard():\n"
         "      movel(target, a=a, v=v)\n"
         "      apo_moving = False\n"
         "    end\n"
         "    zero_ftsensor()\n"
         "    apo_moving = True\n"
         "    t = run apo_guard()\n"
         "    elapsed = 0\n"
         "    while apo_moving and force() < limit and elapsed < timeout:\n"
         "      sync()\n"
         "      elapsed = elapsed + get_steptime()\n"
         "    end\n"
         "    kill t\n"
         "    stopl(1.0)\n"
         "  end\n"
         "  # A compliant move (in force mode): a linear move that must reach its target within timeout (s)\n"
         "  # and never push harder than the limit (N); else the program stops.\n"
         "  def apo_compliant_move(target, limit, a, v, timeout):\n"
         "    thread apo_comply():\n"
         "      movel(target, a=a, v=v)\n"
         "      apo_moving = False\n"
         "    end\n"
         "    apo_moving = True\n"
         "    t = run apo_comply()\n"
         "    elapsed = 0\n"
         "    while apo_moving and force() < limit and elapsed < timeout:\n"
         "      sync()\n"
         "      elapsed = elapsed + get_steptime()\n"
         "    end\n"
         "    if apo_moving:\n"
         "      kill t\n"
         "      stopl(1.0)\n"
         "      end_force_mode()\n"
         "      popup(\"apo: a compliant motion exceeded its force limit or time-out\", error=True)\n"
         "      halt\n"
         "    end\n"
         "  end\n";
}

}  // namespace

std::string export_urscript(const Program& program) {
  std::ostringstream out;
  out << "# apo robot program " << program.name << ": tool poses in the base frame (m, axis-angle rad).\n"
      << "def apo_program():\n"
      << ur_functions();
  for (const ProgramTask& t : program.tasks) {
    out << "  # " << t.instance << ": " << t.kind << " of " << t.object << "\n";
    if (!t.slots.contains("grasp") || !t.slots["grasp"].is_object()) {
      throw InputError(t.where, "task " + t.instance + " has no grasp: URScript needs the tool pose");
    }
    demons::Grasp grasp;
    try {
      grasp = demons::grasp_from_value(t.slots["grasp"]);
    } catch (const InputError& e) {
      throw InputError(t.where, "task " + t.instance + ": " + e.message());
    }
    const Eigen::Isometry3d X_BG = grasp.X_BG();
    for (const Command& c : t.commands) std::visit(UrLines{out, c, t, grasp, X_BG}, c.motion);
  }
  out << "end\n"
      << "apo_program()\n";
  return out.str();
}

}  // namespace apo::planning
