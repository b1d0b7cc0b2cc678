#include "engine/observation/ray_caster.hpp"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "engine/core/demand.hpp"

namespace apo::observation {

namespace {

// Embree reports errors through a callback; they mean a broken invariant of ours (bad buffers, no
// memory), and no exception may cross Embree's C interface, so stop loudly.
void on_embree_error(void*, RTCError code, const char* message) {
  if (code == RTC_ERROR_NONE) return;
  std::fprintf(stderr, "Embree error %d: %s\n", static_cast<int>(code), message != nullptr ? message : "");
  std::abort();
}

RayHit make_hit(float tfar, float nx, float ny, float nz, const Eigen::Vector3d& d_W, int id, unsigned prim) {
  RayHit hit;
  hit.distance = tfar;
  hit.n_W = Eigen::Vector3d(nx, ny, nz).normalized();
  if (hit.n_W.dot(d_W) > 0) hit.n_W = -hit.n_W;
  hit.id = id;
  hit.triangle = static_cast<int>(prim);
  return hit;
}

}  // namespace

RayCastDevice::RayCastDevice() {
  // One worker thread: the machine is shared and scenes here hold few triangles.
  device_ = rtcNewDevice("threads=1");
  if (device_ == nullptr) {
    throw std::runtime_error("cannot create an Embree device: error " +
                             std::to_string(static_cast<int>(rtcGetDeviceError(nullptr))));
  }
  rtcSetDeviceErrorFunction(device_, on_embree_error, nullptr);
}

RayCastDevice::~RayCastDevice() { rtcReleaseDevice(device_); }

RayCaster::RayCaster(const RayCastDevice& device, const std::vector<PosedMesh>& meshes)
    : device_(device.get()) {
  rtcRetainDevice(device_);
  scene_ = rtcNewScene(device_);
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
  for (const PosedMesh& posed : meshes) {
    APO_DEMAND(posed.mesh != nullptr);
    const TriangleMesh& mesh = *posed.mesh;
    if (mesh.triangles.empty()) continue;
    RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    // Vertices placed in the world, as floats.
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.vertices_B.size()));
    for (std::size_t i = 0; i < mesh.vertices_B.size(); ++i) {
      const Eigen::Vector3d p_W = posed.X_WB * mesh.vertices_B[i];
      for (int k = 0; k < 3; ++k) vertices[3 * i + k] = static_cast<float>(p_W[k]);
    }
    // Triangles.
    auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), mesh.triangles.size()));
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
      for (int k = 0; k < 3; ++k) {
        APO_DEMAND(mesh.triangles[i][k] >= 0 &&
                   static_cast<std::size_t>(mesh.triangles[i][k]) < mesh.vertices_B.size());
        indices[3 * i + k] = static_cast<unsigned>(mesh.triangles[i][k]);
      }
    }
    rtcCommitGeometry(geometry);
    const unsigned geometry_id = rtcAttachGeometry(scene_, geometry);
    rtcReleaseGeometry(geometry);
    if (ids_.size() <= geometry_id) ids_.resize(geometry_id + 1, 0);
    ids_[geometry_id] = posed.id;
  }
  rtcCommitScene(scene_);
}

RayCaster::~RayCaster() { release(); }

void RayCaster::release() {
  if (scene_ != nullptr) rtcReleaseScene(scene_);
  if (device_ != nullptr) rtcReleaseDevice(device_);
  scene_ = nullptr;
  device_ = nullptr;
}

RayCaster::RayCaster(RayCaster&& other) noexcept
    : device_(other.device_), scene_(other.scene_), ids_(std::move(other.ids_)) {
  other.device_ = nullptr;
  other.scene_ = nullptr;
}

RayCaster& RayCaster::operator=(RayCaster&& other) noexcept {
  if (this != &other) {
    release();
    device_ = other.device_;
    scene_ = other.scene_;
    ids_ = std::move(other.ids_);
    other.device_ = nullptr;
    other.scene_ = nullptr;
  }
  return *this;
}

std::optional<RayHit> RayCaster::cast(const Eigen::Vector3d& p_WR, const Eigen::Vector3d& d_W,
                                      double max_distance, double min_distance) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit ray{};
  ray.ray.org_x = static_cast<float>(p_WR.x());
  ray.ray.org_y = static_cast<float>(p_WR.y());
  ray.ray.org_z = static_cast<float>(p_WR.z());
  ray.ray.dir_x = static_cast<float>(d_W.x());
  ray.ray.dir_y = static_cast<float>(d_W.y());
  ray.ray.dir_z = static_cast<float>(d_W.z());
  ray.ray.tnear = static_cast<float>(min_distance);
  ray.ray.tfar = static_cast<float>(std::min(max_distance, 1e30));
  ray.ray.mask = 0xFFFFFFFFu;
  ray.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene_, &context, &ray);
  if (ray.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  return make_hit(ray.ray.tfar, ray.hit.Ng_x, ray.hit.Ng_y, ray.hit.Ng_z, d_W, ids_[ray.hit.geomID],
                  ray.hit.primID);
}

void RayCaster::cast16(const Eigen::Vector3d& p_WR, const Eigen::Vector3d* d_W, int count,
                       std::optional<RayHit>* hits) const {
  APO_DEMAND(count >= 0 && count <= 16);
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  alignas(64) RTCRayHit16 rays{};
  alignas(64) int valid[16];
  for (int i = 0; i < 16; ++i) {
    valid[i] = i < count ? -1 : 0;
    const Eigen::Vector3d d = i < count ? d_W[i] : Eigen::Vector3d::UnitZ();
    rays.ray.org_x[i] = static_cast<float>(p_WR.x());
    rays.ray.org_y[i] = static_cast<float>(p_WR.y());
    rays.ray.org_z[i] = static_cast<float>(p_WR.z());
    rays.ray.dir_x[i] = static_cast<float>(d.x());
    rays.ray.dir_y[i] = static_cast<float>(d.y());
    rays.ray.dir_z[i] = static_cast<float>(d.z());
    rays.ray.tnear[i] = 0.0f;
    rays.ray.tfar[i] = 1e30f;
    rays.ray.mask[i] = 0xFFFFFFFFu;
    rays.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
  }
  rtcIntersect16(valid, scene_, &context, &rays);
  for (int i = 0; i < count; ++i) {
    if (rays.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) {
      hits[i] = std::nullopt;
    } else {
      hits[i] = make_hit(rays.ray.tfar[i], rays.hit.Ng_x[i], rays.hit.Ng_y[i], rays.hit.Ng_z[i], d_W[i],
                         ids_[rays.hit.geomID[i]], rays.hit.primID[i]);
    }
  }
}

}  // namespace apo::observation
