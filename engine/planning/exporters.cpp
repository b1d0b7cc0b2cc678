#include "engine/planning/exporters.hpp"

#include <cstdio>
#include <sstream>
#include <stdexcept>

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

std::string pose_text(const Value& v) {
  const Eigen::Isometry3d X = demons::pose_from_value(v);
  const Eigen::Vector3d p = X.translation();
  const Eigen::Vector3d rpy = demons::rpy_degrees(X);
  return "(" + num(p.x()) + ", " + num(p.y()) + ", " + num(p.z()) + ") m rpy (" + num(rpy.x(), "%.1f") +
         ", " + num(rpy.y(), "%.1f") + ", " + num(rpy.z(), "%.1f") + ") deg";
}

std::string vector_text(const Value& v) {
  if (!v.is_array()) return frames::short_text(v);
  std::string s = "(";
  for (std::size_t i = 0; i < v.size(); ++i)
    s += (i ? ", " : "") + (v[i].is_number() ? num(v[i].get<double>(), "%.3f") : v[i].dump());
  return s + ")";
}

std::string comply_text(const Value& v) {
  if (v.is_string()) return v.get<std::string>();
  if (!v.is_array()) return frames::short_text(v);
  std::string s;
  for (const Value& d : v) s += (s.empty() ? "" : ", ") + vector_text(d);
  return s;
}

// The motion parameters of a command, "speed 0.01 m/s, acceleration 0.1 m/s^2, ...", those it has.
std::string parameters_text(const Value& c) {
  const CommandSchema* schema = command_schema(c.value("command", std::string()));
  if (schema == nullptr) return "";
  std::string s;
  for (const MotionParameter& p : schema->parameters) {
    if (!c.contains(p.key) || !c[p.key].is_number()) continue;
    s += (s.empty() ? "" : ", ") + p.key + " " + num(c[p.key].get<double>(), "%g") + " " + p.unit;
  }
  return s;
}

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
    for (const Value& c : t.commands) {
      const std::string name = c.value("command", std::string("?"));
      out << "  " << name;
      if (name == "move") {
        out << " " << pose_text(c["from"]);
        for (const Value& via : c.value("via", Value::array())) out << "\n      via " << pose_text(via);
        out << "\n      to " << pose_text(c["to"]);
      } else if (name == "guarded-move") {
        out << " from " << pose_text(c["from"]) << "\n      along " << vector_text(c["direction"])
            << " until " << c.value("until", std::string("contact")) << ", at most "
            << num(c.value("max-distance", 0.0), "%.3f") << " m";
      } else if (name == "align") {
        out << " to " << pose_text(c["to"]) << "\n      comply " << comply_text(c["comply"]) << ", "
            << c.value("mode", std::string(""));
      } else if (name == "insert") {
        out << " from " << pose_text(c["from"]) << "\n      along " << vector_text(c["direction"]) << " to "
            << pose_text(c["to"]) << "\n      comply " << comply_text(c["comply"]) << " until "
            << c.value("until", std::string("goal"));
      } else if (name == "grasp") {
        out << " " << c.value("object", std::string("?")) << " with "
            << c["grasp"].value("name", std::string("?")) << ", width "
            << num(c["grasp"].value("width", 0.0), "%.3f") << " m";
      } else if (name == "release") {
        out << " " << c.value("object", std::string("?"));
      }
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

Eigen::Vector3d vec(const Value& v) { return demons::direction_from_value(v); }

// Motion parameter `key` of command `c` as URScript writes it; the program must carry it.
std::string ur_parameter(const Value& c, const ProgramTask& t, const char* key) {
  if (!c.contains(key) || !c[key].is_number()) {
    throw InputError(t.where, "a " + c.value("command", std::string("?")) + " command of task " + t.instance +
                                  " has no '" + key + "': URScript needs every motion parameter");
  }
  return num(c[key].get<double>(), "%g");
}

// "a=..., v=..." of a movel.
std::string ur_av(const Value& c, const ProgramTask& t) {
  return "a=" + ur_parameter(c, t, "acceleration") + ", v=" + ur_parameter(c, t, "speed");
}

}  // namespace

std::string export_urscript(const Program& program) {
  std::ostringstream out;
  out << "# apo robot program " << program.name << ": tool poses in the base frame (m, axis-angle rad).\n"
      << "def apo_program():\n"
      << "  global apo_moving = False\n"
      << "  # A guarded move: a linear move (a m/s^2, v m/s) stopped at the first contact force above the\n"
      << "  # limit (N), or when it has run for timeout (s).\n"
      << "  def apo_guarded_move(target, limit, a, v, timeout):\n"
      << "    thread apo_guard():\n"
      << "      movel(target, a=a, v=v)\n"
      << "      apo_moving = False\n"
      << "    end\n"
      << "    zero_ftsensor()\n"
      << "    apo_moving = True\n"
      << "    t = run apo_guard()\n"
      << "    elapsed = 0\n"
      << "    while apo_moving and force() < limit and elapsed < timeout:\n"
      << "      sync()\n"
      << "      elapsed = elapsed + get_steptime()\n"
      << "    end\n"
      << "    kill t\n"
      << "    stopl(1.0)\n"
      << "  end\n"
      << "  # A compliant move (in force mode): a linear move that must reach its target within timeout (s)\n"
      << "  # and never push harder than the limit (N); else the program stops.\n"
      << "  def apo_compliant_move(target, limit, a, v, timeout):\n"
      << "    thread apo_comply():\n"
      << "      movel(target, a=a, v=v)\n"
      << "      apo_moving = False\n"
      << "    end\n"
      << "    apo_moving = True\n"
      << "    t = run apo_comply()\n"
      << "    elapsed = 0\n"
      << "    while apo_moving and force() < limit and elapsed < timeout:\n"
      << "      sync()\n"
      << "      elapsed = elapsed + get_steptime()\n"
      << "    end\n"
      << "    if apo_moving:\n"
      << "      kill t\n"
      << "      stopl(1.0)\n"
      << "      end_force_mode()\n"
      << "      popup(\"apo: a compliant motion exceeded its force limit or time-out\", error=True)\n"
      << "      halt\n"
      << "    end\n"
      << "  end\n";
  for (const ProgramTask& t : program.tasks) {
    out << "  # " << t.instance << ": " << t.kind << " of " << t.object << "\n";
    if (!t.slots.contains("grasp") || !t.slots["grasp"].is_object()) {
      throw InputError(t.where, "task " + t.instance + " has no grasp: URScript needs the tool pose");
    }
    const Eigen::Isometry3d X_OG = demons::grasp_from_value(t.slots["grasp"]).X_OG();
    auto tool = [&](const Value& pose) { return ur_pose(demons::pose_from_value(pose) * X_OG); };
    for (const Value& c : t.commands) {
      const std::string name = c.value("command", std::string("?"));
      if (name == "move") {
        for (const Value& via : c.value("via", Value::array()))
          out << "  movel(" << tool(via) << ", " << ur_av(c, t) << ")\n";
        out << "  movel(" << tool(c["to"]) << ", " << ur_av(c, t) << ")\n";
      } else if (name == "guarded-move") {
        const Eigen::Isometry3d X_WO = demons::pose_from_value(c["from"]);
        const double distance = c.value("max-distance", 0.0);
        const Eigen::Isometry3d end = Eigen::Translation3d(vec(c["direction"]) * distance) * X_WO;
        out << "  apo_guarded_move(" << ur_pose(end * X_OG) << ", " << ur_parameter(c, t, "contact-force")
            << ", " << ur_parameter(c, t, "acceleration") << ", " << ur_parameter(c, t, "speed") << ", "
            << ur_parameter(c, t, "timeout") << ")  # at most " << num(distance, "%.3f") << " m\n";
      } else if (name == "align" || name == "insert") {
        // Compliant along the named directions (or perpendicular to the motion), position controlled
        // otherwise.
        const Value& comply = c["comply"];
        std::string frame, selection;
        if (comply.is_string() && comply.get<std::string>() == "perpendicular" && c.contains("direction")) {
          frame = ur_task_frame(vec(c["direction"]));
          selection = "[1, 1, 0, 0, 0, 0]";
        } else if (comply.is_string() && comply.get<std::string>() == "perpendicular") {
          frame = "p[0, 0, 0, 0, 0, 0]";
          selection = "[1, 1, 0, 0, 0, 0]";
        } else if (comply.is_array() && !comply.empty()) {
          frame = ur_task_frame(vec(comply[0]));
          selection = "[0, 0, 1, 0, 0, 0]";
        } else {
          frame = "p[0, 0, 0, 0, 0, 0]";
          selection = "[0, 0, 0, 0, 0, 0]";
        }
        // The limits of force mode: the speed along the complied axes (m/s), the deviation (rad) about
        // them. UR force mode has no stiffness: the compliance gain is the replay's and other
        // controllers', written here as a comment.
        const std::string v = ur_parameter(c, t, "speed");
        out << "  force_mode(" << frame << ", " << selection << ", [0, 0, 0, 0, 0, 0], 2, [" << v << ", " << v
            << ", " << v << ", 0.1, 0.1, 0.1])\n"
            << "  apo_compliant_move(" << tool(c["to"]) << ", " << ur_parameter(c, t, "force-limit") << ", "
            << ur_parameter(c, t, "acceleration") << ", " << v << ", " << ur_parameter(c, t, "timeout")
            << ")  # " << name << ", compliance " << ur_parameter(c, t, "compliance-gain") << " N/m\n"
            << "  end_force_mode()\n";
      } else if (name == "grasp") {
        out << "  set_tool_digital_out(0, False)  # open\n"
            << "  movel(" << tool(t.slots["entry-configuration"]) << ", " << ur_av(c, t) << ")\n"
            << "  set_tool_digital_out(0, True)  # close on " << c.value("object", std::string("?"))
            << ", width " << num(c["grasp"].value("width", 0.0), "%.3f") << " m\n"
            << "  sleep(0.5)\n";
      } else if (name == "release") {
        out << "  set_tool_digital_out(0, False)  # release " << c.value("object", std::string("?")) << "\n"
            << "  sleep(0.5)\n";
      }
    }
  }
  out << "end\n"
      << "apo_program()\n";
  return out.str();
}

}  // namespace apo::planning
