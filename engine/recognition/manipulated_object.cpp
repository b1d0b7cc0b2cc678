#include "engine/recognition/manipulated_object.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace apo::recognition {

namespace {

std::string join(const std::vector<std::string>& items) {
  std::string text;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) text += (i + 1 == items.size()) ? " and " : ", ";
    text += items[i];
  }
  return text;
}

std::string millimetres_and_degrees(const PoseChange& change) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "%.1f mm and %.1f deg", change.position * 1000.0,
                geometry::degrees(change.angle));
  return buffer;
}

// Whether two models are the same: the same name, or two paths of one mesh file (written relative to
// different folders, say scenes/box-on-table/../meshes/table.obj and obs/../scenes/meshes/table.obj).
bool same_model(const std::string& a, const std::string& b) {
  if (a == b) return true;
  std::error_code error;
  return !a.empty() && !b.empty() && std::filesystem::equivalent(a, b, error) && !error;
}

}  // namespace

PoseChange pose_change(const Eigen::Isometry3d& X_WA, const Eigen::Isometry3d& X_WB) {
  PoseChange change;
  change.position = (X_WB.translation() - X_WA.translation()).norm();
  const Eigen::AngleAxisd R_AB(X_WA.rotation().transpose() * X_WB.rotation());
  change.angle = std::abs(R_AB.angle());
  return change;
}

ManipulatedObject find_manipulated_object(std::span<const ObjectState> pre, std::span<const ObjectState> post,
                                          const PoseChangeTolerance& tolerance) {
  ManipulatedObject result;
  auto find = [](std::span<const ObjectState> objects, const std::string& name) -> const ObjectState* {
    for (const ObjectState& object : objects) {
      if (object.name == name) return &object;
    }
    return nullptr;
  };

  // Objects of the post world that are new, replaced, or moved beyond the tolerance.
  std::vector<bool> is_new;
  for (const ObjectState& after : post) {
    const ObjectState* before = find(pre, after.name);
    if (before == nullptr) {
      result.changed.push_back(after.name);
      result.reasons.push_back(after.name + " appeared");
      is_new.push_back(true);
    } else if (!same_model(before->model, after.model)) {
      result.changed.push_back(after.name);
      result.reasons.push_back(after.name + " changed from " + before->model + " to " + after.model);
      is_new.push_back(true);
    } else {
      const PoseChange change = pose_change(before->X_WB, after.X_WB);
      if (change.position > tolerance.position || change.angle > tolerance.angle) {
        result.changed.push_back(after.name);
        result.reasons.push_back(after.name + " moved by " + millimetres_and_degrees(change));
        is_new.push_back(false);
      }
    }
  }
  // Objects of the pre world that are gone.
  for (const ObjectState& before : pre) {
    if (find(post, before.name) == nullptr) result.disappeared.push_back(before.name);
  }

  // The verdict and its sentence.
  if (!result.disappeared.empty()) {
    result.status = ManipulatedStatus::kDisappeared;
    result.explanation = join(result.disappeared) + (result.disappeared.size() == 1 ? " is" : " are") +
                         " in the pre world but not in the post world: a disassembly, which no assembly "
                         "task model achieves";
  } else if (result.changed.empty()) {
    result.status = ManipulatedStatus::kNone;
    result.explanation = "no object appeared or moved between the two world models: nothing was manipulated";
  } else if (result.changed.size() > 1) {
    result.status = ManipulatedStatus::kSeveral;
    result.explanation =
        "several objects changed (" + join(result.reasons) + "): one task manipulates exactly one object";
  } else {
    result.status = ManipulatedStatus::kFound;
    result.name = result.changed.front();
    result.appeared = is_new.front();
    result.explanation = "the manipulated object is " + result.name + ": " + result.reasons.front();
  }
  return result;
}

}  // namespace apo::recognition
