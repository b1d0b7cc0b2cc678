// Ray casting against posed triangle meshes through Embree 3, for the sensor simulator. A RayCaster is
// built once from a list of meshes placed in the world and then answers rays (first hit: distance,
// normal, which mesh and triangle). The Embree device and scene are owned by RAII wrappers.
#pragma once

#include <embree3/rtcore.h>

#include <Eigen/Geometry>
#include <limits>
#include <optional>
#include <vector>

#include "engine/geometry/mesh.hpp"

namespace apo::observation {

/// A triangle mesh in its body frame B (engine/geometry's): vertices in metres, triangles as vertex
/// indices, counter-clockwise seen from outside.
using TriangleMesh = geometry::TriangleMesh;

/// A mesh placed in the world: its vertices are X_WB * vertices_B. `id` is returned with every hit.
struct PosedMesh {
  const TriangleMesh* mesh = nullptr;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  int id = 0;
};

/// The first surface a ray meets.
struct RayHit {
  double distance = 0;  ///< Along the ray, in units of the ray direction's length (metres if unit).
  Eigen::Vector3d n_W;  ///< Unit geometric normal of the triangle, turned to face the ray origin.
  int id = 0;           ///< PosedMesh::id of the mesh hit.
  int triangle = 0;     ///< Index of the triangle in its mesh.
};

/// An Embree device (RAII). One per thread of work is enough; scenes share it.
class RayCastDevice {
 public:
  /// Creates the device. Throws std::runtime_error when Embree cannot start.
  RayCastDevice();
  ~RayCastDevice();
  RayCastDevice(const RayCastDevice&) = delete;
  RayCastDevice& operator=(const RayCastDevice&) = delete;

  RTCDevice get() const { return device_; }

 private:
  RTCDevice device_ = nullptr;
};

/// A scene of posed meshes that answers rays. Immutable once built; cast() may be called from several
/// threads at once.
class RayCaster {
 public:
  /// Builds the scene. Meshes with no triangles are skipped. Asserts that triangle indices are in range.
  RayCaster(const RayCastDevice& device, const std::vector<PosedMesh>& meshes);
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;
  RayCaster(RayCaster&& other) noexcept;
  RayCaster& operator=(RayCaster&& other) noexcept;

  /// The first hit of the ray p_WR + t d_W for t in (min_distance, max_distance), or nothing.
  std::optional<RayHit> cast(const Eigen::Vector3d& p_WR, const Eigen::Vector3d& d_W,
                             double max_distance = std::numeric_limits<double>::infinity(),
                             double min_distance = 0) const;

  /// Casts 16 rays sharing the origin p_WR at once (Embree ray packets): for each i < count, hits[i] is
  /// the first hit of p_WR + t d_W[i] or nothing. count <= 16.
  void cast16(const Eigen::Vector3d& p_WR, const Eigen::Vector3d* d_W, int count,
              std::optional<RayHit>* hits) const;

 private:
  void release();
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  std::vector<int> ids_;  // Embree geometry id -> PosedMesh::id
};

}  // namespace apo::observation
