// Test support for the recognition half of engine/observation: meshes built from filled voxel cells
// (L-shape, block with a through hole; boxes are geometry::box_mesh), seeded resting poses on a table, and an
// independent range renderer (a plain Moller-Trumbore loop, deliberately not the project's Embree ray caster)
// that gives depth images with known truth. Used by the tests and the benchmark only.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <vector>

#include "engine/geometry/angle.hpp"
#include "engine/geometry/box_mesh.hpp"
#include "engine/observation/capture.hpp"
#include "engine/observation/point_cloud.hpp"
#include "engine/observation/ray_caster.hpp"

namespace apo::observation::testing {

using geometry::kPi;

/// The closed surface of a set of filled cells of the grid xs x ys x zs (cell boundaries, metres):
/// a quad wherever a filled cell meets an empty one, counter-clockwise from outside, vertices welded.
/// Boxes are geometry::box_mesh().
inline TriangleMesh voxel_mesh(const std::vector<double>& xs, const std::vector<double>& ys,
                               const std::vector<double>& zs,
                               const std::function<bool(int, int, int)>& filled) {
  const int nx = static_cast<int>(xs.size()) - 1, ny = static_cast<int>(ys.size()) - 1,
            nz = static_cast<int>(zs.size()) - 1;
  const auto full = [&](int i, int j, int k) {
    return i >= 0 && j >= 0 && k >= 0 && i < nx && j < ny && k < nz && filled(i, j, k);
  };
  TriangleMesh mesh;
  const auto quad = [&](Eigen::Vector3d a, Eigen::Vector3d b, Eigen::Vector3d c, Eigen::Vector3d d,
                        const Eigen::Vector3d& outward) {
    if ((b - a).cross(c - a).dot(outward) < 0) std::swap(b, d);
    const int base = static_cast<int>(mesh.vertices_B.size());
    mesh.vertices_B.insert(mesh.vertices_B.end(), {a, b, c, d});
    mesh.triangles.emplace_back(base, base + 1, base + 2);
    mesh.triangles.emplace_back(base, base + 2, base + 3);
  };
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      for (int k = 0; k < nz; ++k) {
        if (!full(i, j, k)) continue;
        const double x0 = xs[i], x1 = xs[i + 1], y0 = ys[j], y1 = ys[j + 1], z0 = zs[k], z1 = zs[k + 1];
        using V = Eigen::Vector3d;
        if (!full(i - 1, j, k)) quad(V(x0, y0, z0), V(x0, y1, z0), V(x0, y1, z1), V(x0, y0, z1), -V::UnitX());
        if (!full(i + 1, j, k)) quad(V(x1, y0, z0), V(x1, y1, z0), V(x1, y1, z1), V(x1, y0, z1), V::UnitX());
        if (!full(i, j - 1, k)) quad(V(x0, y0, z0), V(x1, y0, z0), V(x1, y0, z1), V(x0, y0, z1), -V::UnitY());
        if (!full(i, j + 1, k)) quad(V(x0, y1, z0), V(x1, y1, z0), V(x1, y1, z1), V(x0, y1, z1), V::UnitY());
        if (!full(i, j, k - 1)) quad(V(x0, y0, z0), V(x1, y0, z0), V(x1, y1, z0), V(x0, y1, z0), -V::UnitZ());
        if (!full(i, j, k + 1)) quad(V(x0, y0, z1), V(x1, y0, z1), V(x1, y1, z1), V(x0, y1, z1), V::UnitZ());
      }
    }
  }
  // One vertex per grid point, as load_mesh() leaves a mesh: the quads of a face are edge-connected.
  geometry::weld_vertices(mesh, 1e-9);
  return mesh;
}

/// A box sx x sy x sz centred on the z axis, standing on z = 0.
inline TriangleMesh box_mesh(double sx, double sy, double sz) {
  return geometry::box_mesh({-sx / 2, -sy / 2, 0}, {sx / 2, sy / 2, sz});
}

/// An L: a 60 x 40 x 20 mm slab with a 30 x 40 x 20 mm block on one half.
inline TriangleMesh l_shape_mesh() {
  return voxel_mesh({-0.03, 0.0, 0.03}, {-0.02, 0.02}, {0.0, 0.02, 0.04},
                    [](int i, int, int k) { return !(i == 1 && k == 1); });
}

/// The paper's block: 60 x 60 x 30 mm with a 20 x 20 mm square hole through it from the top.
inline TriangleMesh block_with_hole_mesh() {
  return voxel_mesh({-0.03, -0.01, 0.01, 0.03}, {-0.03, -0.01, 0.01, 0.03}, {0.0, 0.03},
                    [](int i, int j, int) { return !(i == 1 && j == 1); });
}

/// The paper's stick: 18 x 18 x 90 mm, lying along x.
inline TriangleMesh stick_mesh() { return box_mesh(0.09, 0.018, 0.018); }

/// The table: a 1 m square at z = 0, seen from above.
inline TriangleMesh table_mesh() { return geometry::box_mesh({-0.5, -0.5, -0.02}, {0.5, 0.5, 0.0}); }

/// A camera of the given size looking from `eye` at `target` (y of the image towards -z of the world;
/// looking straight down, x of the image along the world's x).
inline Camera look_at(int width, int height, double focal, const Eigen::Vector3d& eye,
                      const Eigen::Vector3d& target) {
  Camera camera;
  camera.width = width;
  camera.height = height;
  camera.fx = camera.fy = focal;
  camera.cx = (width - 1) / 2.0;
  camera.cy = (height - 1) / 2.0;
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d across = z.cross(Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d x = across.norm() > 1e-12 ? across.normalized() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d y = z.cross(x);
  camera.X_WC.linear().col(0) = x;
  camera.X_WC.linear().col(1) = y;
  camera.X_WC.linear().col(2) = z;
  camera.X_WC.translation() = eye;
  return camera;
}

/// The test camera: 320 x 240 (or as given), 0.7 m from the table's centre, 40 degrees from vertical.
inline Camera test_camera(int width = 320, int height = 240) {
  const double focal = 300.0 * width / 320.0;
  return look_at(width, height, focal, Eigen::Vector3d(0.0, -0.45, 0.55), Eigen::Vector3d(0.0, 0.0, 0.0));
}

/// A mesh placed in the world.
struct Placed {
  const TriangleMesh* mesh;
  Eigen::Isometry3d X_WB;
};

/// A resting pose of `mesh`: one of six face-down orientations, a yaw, a position on the table (x, y), and
/// lifted so that its lowest vertex touches z = base.
inline Eigen::Isometry3d resting_pose(const TriangleMesh& mesh, int face_down, double yaw, double x, double y,
                                      double base = 0.0) {
  Eigen::Matrix3d down;
  switch (face_down % 6) {
    case 0:
      down = Eigen::Matrix3d::Identity();
      break;
    case 1:
      down = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
      break;
    case 2:
      down = Eigen::AngleAxisd(-kPi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
      break;
    case 3:
      down = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
      break;
    case 4:
      down = Eigen::AngleAxisd(-kPi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
      break;
    default:
      down = Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()).toRotationMatrix();
      break;
  }
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * down;
  double lowest = std::numeric_limits<double>::infinity();
  for (const auto& v : mesh.vertices_B) lowest = std::min(lowest, (X_WB.linear() * v).z());
  X_WB.translation() = Eigen::Vector3d(x, y, base - lowest);
  return X_WB;
}

/// Depth (metres along the camera's z, 0 where nothing is hit) of a scene, by testing every triangle
/// against every pixel's ray (objects skipped by a bounding-sphere test). `hit` (if given) receives the
/// index of the object each pixel sees, -1 for none.
inline RangeImage render_depth(const Camera& camera, const std::vector<Placed>& scene,
                               std::vector<int>* hit = nullptr) {
  RangeImage image(camera.width, camera.height, 0.0f);
  if (hit != nullptr) hit->assign(static_cast<std::size_t>(camera.width) * camera.height, -1);
  // The scene's triangles in the camera frame, with a bounding sphere per object.
  struct Object {
    std::vector<Eigen::Vector3d> a, e1, e2;
    Eigen::Vector3d centre;
    double radius;
  };
  std::vector<Object> objects;
  const Eigen::Isometry3d X_CW = camera.X_WC.inverse();
  for (const Placed& placed : scene) {
    Object object;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const auto& v : placed.mesh->vertices_B) sum += X_CW * placed.X_WB * v;
    object.centre = sum / static_cast<double>(placed.mesh->vertices_B.size());
    object.radius = 0.0;
    for (const auto& v : placed.mesh->vertices_B)
      object.radius = std::max(object.radius, (X_CW * placed.X_WB * v - object.centre).norm());
    for (const auto& t : placed.mesh->triangles) {
      const Eigen::Vector3d a = X_CW * placed.X_WB * placed.mesh->vertices_B[t[0]];
      object.a.push_back(a);
      object.e1.push_back(X_CW * placed.X_WB * placed.mesh->vertices_B[t[1]] - a);
      object.e2.push_back(X_CW * placed.X_WB * placed.mesh->vertices_B[t[2]] - a);
    }
    objects.push_back(std::move(object));
  }
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      // The ray from the camera's origin through the pixel, with z = 1: t is the depth.
      const Eigen::Vector3d d((u - camera.cx) / camera.fx, (v - camera.cy) / camera.fy, 1.0);
      const Eigen::Vector3d dn = d.normalized();
      double best = std::numeric_limits<double>::infinity();
      int best_object = -1;
      for (std::size_t o = 0; o < objects.size(); ++o) {
        const Object& object = objects[o];
        const double along = object.centre.dot(dn);
        if ((object.centre - along * dn).norm() > object.radius) continue;
        for (std::size_t i = 0; i < object.a.size(); ++i) {
          // Moller-Trumbore.
          const Eigen::Vector3d p = d.cross(object.e2[i]);
          const double det = object.e1[i].dot(p);
          if (std::abs(det) < 1e-15) continue;
          const Eigen::Vector3d s = -object.a[i];
          const double bu = s.dot(p) / det;
          if (bu < 0.0 || bu > 1.0) continue;
          const Eigen::Vector3d q = s.cross(object.e1[i]);
          const double bv = d.dot(q) / det;
          if (bv < 0.0 || bu + bv > 1.0) continue;
          const double t = object.e2[i].dot(q) / det;
          if (t > 1e-6 && t < best) {
            best = t;
            best_object = static_cast<int>(o);
          }
        }
      }
      if (best_object >= 0) {
        image.at(u, v) = static_cast<float>(best);
        if (hit != nullptr) (*hit)[static_cast<std::size_t>(v) * camera.width + u] = best_object;
      }
    }
  }
  return image;
}

/// The image with Gaussian depth noise (sigma metres), a fraction of dropouts, and quantised to a 16-bit
/// depth image of 0.1 mm units and back, as a sensor would deliver it.
inline RangeImage add_noise(const RangeImage& clean, double sigma, double dropout, std::uint32_t seed) {
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  DepthImage raw(clean.width, clean.height, 0);
  for (std::size_t i = 0; i < clean.pixels.size(); ++i) {
    const double depth = clean.pixels[i];
    const double n = sigma > 0.0 ? noise(random) : 0.0;
    const bool dropped = uniform(random) < dropout;
    if (depth <= 0.0 || dropped) continue;
    raw.pixels[i] = static_cast<std::uint16_t>(std::clamp(std::lround((depth + n) / 0.0001), 1L, 65535L));
  }
  return to_metres(raw, 0.0001);
}

/// Pose error modulo the model's symmetries: each vertex of the fitted model is matched to the nearest
/// vertex of the true one; the rotation between the matched sets (Kabsch) gives the angle, the centroids'
/// distance the position error. Both are zero for any symmetric equivalent of the true pose.
struct PoseError {
  double position_m = 0.0;
  double angle_rad = 0.0;
  double max_vertex_m = 0.0;
};

inline PoseError pose_error(const TriangleMesh& mesh, const Eigen::Isometry3d& X_fit,
                            const Eigen::Isometry3d& X_true) {
  std::vector<Eigen::Vector3d> fit, truth;
  for (const auto& v : mesh.vertices_B) {
    fit.push_back(X_fit * v);
    truth.push_back(X_true * v);
  }
  PoseError error;
  Eigen::Vector3d mean_fit = Eigen::Vector3d::Zero(), mean_true = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> matched;
  for (const auto& p : fit) {
    const auto nearest = std::min_element(truth.begin(), truth.end(), [&](const auto& x, const auto& y) {
      return (x - p).squaredNorm() < (y - p).squaredNorm();
    });
    matched.push_back(*nearest);
    error.max_vertex_m = std::max(error.max_vertex_m, (*nearest - p).norm());
    mean_fit += p;
    mean_true += *nearest;
  }
  mean_fit /= static_cast<double>(fit.size());
  mean_true /= static_cast<double>(fit.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < fit.size(); ++i)
    covariance += (matched[i] - mean_true) * (fit[i] - mean_fit).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) D(2, 2) = -1;
  const Eigen::Matrix3d R = svd.matrixU() * D * svd.matrixV().transpose();
  error.angle_rad = Eigen::AngleAxisd(R).angle();
  // The centroid of the vertices is carried onto itself by every symmetry of the model.
  Eigen::Vector3d centroid_B = Eigen::Vector3d::Zero();
  for (const auto& v : mesh.vertices_B) centroid_B += v;
  centroid_B /= static_cast<double>(mesh.vertices_B.size());
  error.position_m = (X_fit * centroid_B - X_true * centroid_B).norm();
  return error;
}

}  // namespace apo::observation::testing
