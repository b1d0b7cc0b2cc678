#include "engine/recognition/parameters.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "engine/core/input_error.hpp"
#include "engine/geometry/angle.hpp"

namespace apo::recognition {

namespace {

constexpr double kDegree = geometry::radians(1.0);  // Radians per degree, the unit of the files.
constexpr double kNoUpperBound = std::numeric_limits<double>::infinity();

// The range a number must lie in: above (or at, when `zero_allowed`) 0 and below `below`.
struct Range {
  bool zero_allowed = false;
  double below = kNoUpperBound;
};

// The location of a slot's value in the parameters frame (the frame when the value has none).
SourceLocation where_of(const frames::Frame& f, const std::string& slot) {
  const frames::EffectiveSlot* s = f.slot(slot);
  if (s != nullptr && s->value != nullptr && s->value->value) return s->value->value->where;
  return f.where();
}

std::string describe(const Range& range, const char* units) {
  std::ostringstream s;
  s << "a finite number " << (range.zero_allowed ? "at least 0" : "above 0");
  if (range.below != kNoUpperBound) s << " and below " << range.below;
  s << " (" << units << ")";
  return s.str();
}

// Checks `value` (slot `name`, which may be "slot.key") against `range`; returns it.
double checked(const frames::Frame& f, const std::string& slot, const std::string& name,
               const frames::Value& value, const char* units, Range range) {
  const bool ok = value.is_number() && std::isfinite(value.get<double>()) &&
                  (range.zero_allowed ? value.get<double>() >= 0.0 : value.get<double>() > 0.0) &&
                  value.get<double>() < range.below;
  if (!ok) {
    throw InputError(where_of(f, slot), "parameters: slot '" + name + "' must be " + describe(range, units) +
                                            ", got " + value.dump());
  }
  return value.get<double>();
}

// Reads number slot `slot` into `out` (times `scale`) when present.
void read_number(const frames::Frame& f, const char* slot, const char* units, double& out, Range range = {},
                 double scale = 1.0) {
  const frames::Value* v = f.static_value(slot);
  if (v == nullptr) return;
  out = checked(f, slot, slot, *v, units, range) * scale;
}

// Reads whole-number slot `slot` (from 1 to 2^31 - 1) when present; else returns `fallback`.
unsigned read_whole(const frames::Frame& f, const char* slot, unsigned fallback) {
  double value = fallback;
  read_number(f, slot, "a whole number", value, {.below = 2147483648.0});
  if (value != std::floor(value) || value < 1.0) {
    throw InputError(where_of(f, slot), std::string("parameters: slot '") + slot +
                                            "' must be a whole number from 1 to 2147483647, got " +
                                            f.static_value(slot)->dump());
  }
  return static_cast<unsigned>(value);
}

// pose-change-tolerance: {position: m, angle: deg}, both keys, nothing else.
void read_pose_change(const frames::Frame& f, PoseChangeTolerance& out) {
  const char* slot = "pose-change-tolerance";
  const frames::Value* v = f.static_value(slot);
  if (v == nullptr) return;
  if (!v->is_object() || !v->contains("position") || !v->contains("angle") || v->size() != 2) {
    throw InputError(where_of(f, slot), std::string("parameters: slot '") + slot +
                                            "' must be {position: metres, angle: degrees}, got " + v->dump());
  }
  out.position = checked(f, slot, std::string(slot) + ".position", (*v)["position"], "m", {});
  out.angle = checked(f, slot, std::string(slot) + ".angle", (*v)["angle"], "deg", {}) * kDegree;
}

// The robot motion parameters: checked, read by tasks through the kb-parameter demon.
constexpr const char* kMotionSlots[][2] = {{"move-speed", "m/s"},          {"move-acceleration", "m/s^2"},
                                           {"guard-speed", "m/s"},         {"compliant-speed", "m/s"},
                                           {"fine-acceleration", "m/s^2"}, {"contact-force", "N"},
                                           {"guard-timeout", "s"},         {"force-limit", "N"},
                                           {"compliance-gain", "N/m"},     {"compliant-timeout", "s"}};

}  // namespace

Parameters Parameters::from_knowledge_base(const frames::KnowledgeBase& kb) {
  Parameters p;
  // The grippers, whether or not frame `parameters` is there.
  p.grippers = read_grippers(kb);
  const Gripper* jaw = p.gripper(kDefaultGripper);
  for (const Gripper& g : p.grippers) {
    if (jaw == nullptr && g.kind == GripperKind::kParallelJaw) jaw = &g;
  }
  if (jaw != nullptr && jaw->kind == GripperKind::kParallelJaw) p.fingers = jaw->fingers;
  const frames::Frame* f = kb.find("parameters");
  if (f == nullptr) return p;
  // Contact extraction and the pose change of the manipulated object.
  read_number(*f, "contact-distance-tolerance", "m", p.contact.distance);
  read_number(*f, "contact-angle-tolerance", "deg", p.contact.angle, {.zero_allowed = false, .below = 45.0},
              kDegree);
  read_number(*f, "contact-min-area", "m^2", p.contact.min_area, {.zero_allowed = true});
  read_pose_change(*f, p.pose_change);
  // Offsets, free space and Part II.
  read_number(*f, "approach-distance", "m", p.approach_distance);
  read_number(*f, "start-distance", "m", p.start_distance);
  read_number(*f, "safe-height", "m", p.safe_height);
  read_number(*f, "pose-correction-threshold", "m, rad", p.correction_threshold);
  // The free-path planner: a whole seed and sample budget, its time budget and clearance.
  p.planner_seed = read_whole(*f, "planner-seed", p.planner_seed);
  p.planner_sample_budget = read_whole(*f, "planner-sample-budget", p.planner_sample_budget);
  read_number(*f, "planner-time-budget", "s", p.planner_time_budget, {.below = 3600.0});
  read_number(*f, "planner-clearance", "m", p.planner_clearance, {.zero_allowed = true, .below = 0.1});
  for (const auto& [slot, units] : kMotionSlots) {
    double ignored = 0.0;
    read_number(*f, slot, units, ignored);
  }
  return p;
}

}  // namespace apo::recognition
