#include "engine/demons/parameters.hpp"

#include <numbers>

#include "engine/frames/source_error.hpp"

namespace apo::demons {

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

// The location of a slot's value in the parameters frame, for messages.
SourceLocation where_of(const frames::Frame& f, const char* slot) {
  const frames::EffectiveSlot* s = f.slot(slot);
  if (s != nullptr && s->value != nullptr && s->value->value) return s->value->value->where;
  return f.where();
}

// Reads a positive (or non-negative) number slot into `out` when present.
void read_number(const frames::Frame& f, const char* slot, double& out, bool allow_zero = false) {
  const frames::Value* v = f.static_value(slot);
  if (v == nullptr) return;
  if (!v->is_number()) {
    throw InputError(where_of(f, slot),
                     "parameter '" + std::string(slot) + "' must be a number, got " + v->dump());
  }
  const double x = v->get<double>();
  if (!(allow_zero ? x >= 0 : x > 0)) {
    throw InputError(where_of(f, slot), "parameter '" + std::string(slot) + "' must be " +
                                            (allow_zero ? "non-negative" : "positive") + ", got " +
                                            v->dump());
  }
  out = x;
}

}  // namespace

PlanningParameters parameters_from_kb(const frames::KnowledgeBase& kb) {
  PlanningParameters p;
  const frames::Frame* f = kb.find("parameters");
  if (f == nullptr) return p;
  // Contact extraction.
  read_number(*f, "contact-distance-tolerance", p.contact.distance);
  double angle_degrees = p.contact.angle / kDegree;
  read_number(*f, "contact-angle-tolerance", angle_degrees);
  p.contact.angle = angle_degrees * kDegree;
  read_number(*f, "contact-min-area", p.contact.min_area, true);
  // Pose change: {position: m, angle: deg}.
  if (const frames::Value* v = f->static_value("pose-change-tolerance")) {
    if (!v->is_object() || !(*v)["position"].is_number() || !(*v)["angle"].is_number()) {
      throw InputError(
          where_of(*f, "pose-change-tolerance"),
          "parameter 'pose-change-tolerance' must be {position: metres, angle: degrees}, got " + v->dump());
    }
    p.pose_change.position = (*v)["position"].get<double>();
    p.pose_change.angle = (*v)["angle"].get<double>() * kDegree;
  }
  // Offsets, free space and fingers.
  read_number(*f, "approach-distance", p.approach_distance);
  read_number(*f, "start-distance", p.start_distance);
  read_number(*f, "safe-height", p.safe_height);
  read_number(*f, "pose-correction-threshold", p.correction_threshold);
  read_number(*f, "finger-width", p.fingers.width);
  read_number(*f, "finger-depth", p.fingers.depth);
  read_number(*f, "finger-length", p.fingers.length);
  read_number(*f, "max-opening", p.fingers.max_opening);
  read_number(*f, "min-opening", p.fingers.min_opening, true);
  return p;
}

}  // namespace apo::demons
