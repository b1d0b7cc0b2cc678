#include "engine/recognition/detail/interpenetration.hpp"

#include <stdexcept>

#include "engine/geometry/penetration.hpp"

namespace apo::recognition::detail {

InterpenetrationChecker::InterpenetrationChecker(const geometry::Polyhedron& manipulated,
                                                 std::span<const geometry::PlacedPolyhedron> environment,
                                                 double tolerance)
    : manipulated_(manipulated), environment_(environment.begin(), environment.end()), tolerance_(tolerance) {
  if (!(tolerance > 0.0))
    throw std::invalid_argument("InterpenetrationChecker: the tolerance must be positive");
}

int InterpenetrationChecker::penetrated(const Eigen::Isometry3d& X_WB,
                                        std::span<const std::size_t> candidates) const {
  auto test = [&](std::size_t e) {
    const geometry::PlacedPolyhedron& other = environment_[e];
    return geometry::penetrates(manipulated_, X_WB, *other.polyhedron, other.X_WB, tolerance_);
  };
  if (candidates.empty()) {
    for (std::size_t e = 0; e < environment_.size(); ++e) {
      if (test(e)) return static_cast<int>(e);
    }
  } else {
    for (std::size_t e : candidates) {
      if (test(e)) return static_cast<int>(e);
    }
  }
  return -1;
}

}  // namespace apo::recognition::detail
