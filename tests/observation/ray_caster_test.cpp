// Tests of ray_caster: Embree's hits against an independent slab-method ray/box intersection on seeded
// random boxes and rays, the packet path against single rays, nearest-hit choice and ids.
#include "engine/observation/ray_caster.hpp"

#include <gtest/gtest.h>

#include <random>

#include "tests/observation/simulated_scene.hpp"

namespace apo::observation {
namespace {

// A box [-h, h] as 12 outward triangles (the reference below is the slab method, not this mesh).
TriangleMesh box(const Eigen::Vector3d& h) { return geometry::box_mesh(-h, h); }

struct SlabHit {
  double t;
  Eigen::Vector3d n_W;
};

// Ray against the box [-h, h] placed at X_WB by the slab method, in the box's frame.
std::optional<SlabHit> slab(const Eigen::Vector3d& h, const Eigen::Isometry3d& X_WB,
                            const Eigen::Vector3d& p_WR, const Eigen::Vector3d& d_W) {
  const Eigen::Vector3d o = X_WB.inverse() * p_WR;
  const Eigen::Vector3d d = X_WB.linear().transpose() * d_W;
  double t_in = -1e300, t_out = 1e300;
  int axis_in = -1;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-15) {
      if (std::abs(o[k]) > h[k]) return std::nullopt;
      continue;
    }
    double t0 = (-h[k] - o[k]) / d[k], t1 = (h[k] - o[k]) / d[k];
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > t_in) {
      t_in = t0;
      axis_in = k;
    }
    t_out = std::min(t_out, t1);
  }
  if (t_in > t_out || t_in <= 0) return std::nullopt;
  Eigen::Vector3d n_B = Eigen::Vector3d::Zero();
  n_B[axis_in] = d[axis_in] > 0 ? -1 : 1;
  return SlabHit{t_in, X_WB.linear() * n_B};
}

Eigen::Isometry3d random_pose(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.5;
  return X;
}

TEST(RayCaster, HitsOfRandomRaysOnRandomBoxesMatchSlabMethod) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1, 1), size(0.02, 0.3);
  const RayCastDevice device;
  int hits = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d h(size(rng), size(rng), size(rng));
    const TriangleMesh mesh = box(h);
    const Eigen::Isometry3d X_WB = random_pose(rng);
    const RayCaster caster(device, {{&mesh, X_WB, 7}});
    for (int ray = 0; ray < 200; ++ray) {
      // Rays from outside, aimed near the box so that about half of them hit.
      const Eigen::Vector3d p_WR =
          X_WB.translation() + 2.0 * Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
      const Eigen::Vector3d aim = X_WB.translation() + 0.3 * Eigen::Vector3d(u(rng), u(rng), u(rng));
      const Eigen::Vector3d d_W = (aim - p_WR).normalized();
      const auto expected = slab(h, X_WB, p_WR, d_W);
      const auto got = caster.cast(p_WR, d_W);
      // Rays that graze an edge may go either way in float arithmetic: skip the near-ties.
      const Eigen::Vector3d q_B = X_WB.inverse() * (p_WR + (expected ? expected->t : 0) * d_W);
      const bool near_edge = expected && ((h - q_B.cwiseAbs()).array() < 1e-5).count() >= 2;
      if (near_edge) continue;
      ASSERT_EQ(expected.has_value(), got.has_value()) << "trial " << trial << " ray " << ray;
      if (!expected) continue;
      ++hits;
      EXPECT_NEAR(got->distance, expected->t, 1e-5);
      EXPECT_LT((got->n_W - expected->n_W).norm(), 1e-4);
      EXPECT_EQ(got->id, 7);
      EXPECT_LT(got->n_W.dot(d_W), 0);  // Faces the ray origin.
    }
  }
  EXPECT_GT(hits, 500);  // The test exercised many hits, not only misses.
}

TEST(RayCaster, PacketsOfSixteenAgreeWithSingleRays) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  const RayCastDevice device;
  const TriangleMesh mesh = box({0.2, 0.1, 0.05});
  const RayCaster caster(device, {{&mesh, random_pose(rng), 1}});
  const Eigen::Vector3d p_WR(0.1, -1.5, 0.8);
  for (int trial = 0; trial < 30; ++trial) {
    Eigen::Vector3d d_W[16];
    for (auto& d : d_W)
      d = (Eigen::Vector3d(0, 0, 0) - p_WR + 0.4 * Eigen::Vector3d(u(rng), u(rng), u(rng))).normalized();
    const int count = 1 + trial % 16;
    std::optional<RayHit> packet[16];
    caster.cast16(p_WR, d_W, count, packet);
    for (int i = 0; i < count; ++i) {
      const auto single = caster.cast(p_WR, d_W[i]);
      ASSERT_EQ(single.has_value(), packet[i].has_value());
      if (single) {
        EXPECT_FLOAT_EQ(single->distance, packet[i]->distance);
        EXPECT_EQ(single->triangle, packet[i]->triangle);
      }
    }
  }
}

TEST(RayCaster, NearestOfTwoMeshesIsReportedWithItsId) {
  //   origin o ----> [near box id 2]   [far box id 5]
  const RayCastDevice device;
  const TriangleMesh mesh = box({0.1, 0.1, 0.1});
  Eigen::Isometry3d X_near = Eigen::Isometry3d::Identity(), X_far = Eigen::Isometry3d::Identity();
  X_near.translation() = Eigen::Vector3d(1, 0, 0);
  X_far.translation() = Eigen::Vector3d(2, 0, 0);
  const RayCaster caster(device, {{&mesh, X_far, 5}, {&mesh, X_near, 2}});
  const auto hit = caster.cast(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX());
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->id, 2);
  EXPECT_NEAR(hit->distance, 0.9, 1e-6);
  EXPECT_LT((hit->n_W + Eigen::Vector3d::UnitX()).norm(), 1e-6);
  // Limits on the distance: stopping before the near box, or starting past it.
  EXPECT_FALSE(caster.cast(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 0.85));
  const auto beyond = caster.cast(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 10, 1.5);
  ASSERT_TRUE(beyond);
  EXPECT_EQ(beyond->id, 5);
  EXPECT_NEAR(beyond->distance, 1.9, 1e-6);
}

TEST(RayCaster, EmptySceneAndEmptyMeshesMissEverything) {
  const RayCastDevice device;
  const TriangleMesh empty;
  const RayCaster caster(device, {{&empty, Eigen::Isometry3d::Identity(), 0}});
  EXPECT_FALSE(caster.cast(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()));
  const RayCaster none(device, {});
  EXPECT_FALSE(none.cast(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()));
}

TEST(RayCaster, MovedCasterKeepsItsScene) {
  const RayCastDevice device;
  const TriangleMesh mesh = box({0.1, 0.1, 0.1});
  RayCaster first(device, {{&mesh, Eigen::Isometry3d::Identity(), 4}});
  RayCaster second = std::move(first);
  const auto hit = second.cast(Eigen::Vector3d(0, 0, 1), -Eigen::Vector3d::UnitZ());
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->id, 4);
  EXPECT_NEAR(hit->distance, 0.9, 1e-6);
  RayCaster third(device, {});
  third = std::move(second);
  EXPECT_TRUE(third.cast(Eigen::Vector3d(0, 0, 1), -Eigen::Vector3d::UnitZ()));
}

}  // namespace
}  // namespace apo::observation
