#include "engine/geometry/detail/broad_phase.hpp"

#include <algorithm>
#include <cmath>

namespace apo::geometry {

FacePlaneIndex::FacePlaneIndex(std::span<const PlanarFace> faces, double max_angle) {
  // Two normals within max_angle are at most a chord 2 sin(max_angle / 2) apart: with cells at least that
  // big, a query looks only at the 27 cells around its own.
  cell_ = std::max(2.0 * std::sin(std::min(max_angle, 3.0) / 2.0), 1e-3);
  for (int i = 0; i < static_cast<int>(faces.size()); ++i) {
    buckets_[key_of(cell_of(faces[i].n_B))].push_back({faces[i].offset, i});
  }
  for (auto& [key, entries] : buckets_) {
    std::sort(entries.begin(), entries.end(),
              [](const Entry& a, const Entry& b) { return a.offset < b.offset; });
  }
}

Eigen::Vector3i FacePlaneIndex::cell_of(const Eigen::Vector3d& n) const {
  return (n / cell_).array().floor().cast<int>();
}

std::int64_t FacePlaneIndex::key_of(const Eigen::Vector3i& cell) const {
  // Cells index [-1, 1] / cell_, well within 2^20 per axis.
  constexpr std::int64_t kSpan = 1 << 21;
  return ((cell.x() + kSpan / 2) * kSpan + (cell.y() + kSpan / 2)) * kSpan + (cell.z() + kSpan / 2);
}

void FacePlaneIndex::query_opposite(const Eigen::Vector3d& m_B, double offset, double angle,
                                    double offset_margin, std::vector<int>& out) const {
  const double low = -offset - offset_margin, high = -offset + offset_margin;
  auto take_range = [&](const std::vector<Entry>& entries) {
    auto first = std::lower_bound(entries.begin(), entries.end(), low,
                                  [](const Entry& e, double value) { return e.offset < value; });
    for (; first != entries.end() && first->offset <= high; ++first) out.push_back(first->face);
  };
  // A query wider than the cells: look at every bucket.
  if (2.0 * std::sin(std::min(angle, 3.0) / 2.0) > cell_) {
    for (const auto& [key, entries] : buckets_) take_range(entries);
    return;
  }
  const Eigen::Vector3i centre = cell_of(-m_B.normalized());
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        const auto it = buckets_.find(key_of(centre + Eigen::Vector3i(dx, dy, dz)));
        if (it == buckets_.end()) continue;
        take_range(it->second);
      }
}

}  // namespace apo::geometry
