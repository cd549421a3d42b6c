// RegionSet answers as rules::in_any does (its bounding boxes only skip regions that cannot hold
// the point), for rotated boxes, spheres and cylinders, in the plane and in space, for points
// exactly on region surfaces and for non-finite points.
#include "planner/pomdp/region_set.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "planner/pomdp/rules.h"
#include "planner/random.h"

namespace ropras3::planner::pomdp {
namespace {

Eigen::Matrix3d random_rotation(Rng& rng) {
  if (rng.bernoulli(0.4)) return Eigen::Matrix3d::Identity();
  const Eigen::Vector3d axis = Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
  return Eigen::AngleAxisd(rng.uniform(0, 6.3), axis.normalized()).toRotationMatrix();
}

std::vector<Region> random_regions(Rng& rng, int n) {
  std::vector<Region> out;
  for (int i = 0; i < n; ++i) {
    Region r;
    r.shape = RegionShape(rng.below(3));
    r.center = {rng.uniform(0, 20), rng.uniform(0, 20), rng.uniform(0, 4)};
    r.half = {rng.uniform(0.2, 2), rng.uniform(0.2, 2), rng.uniform(0.2, 2)};
    r.rot = random_rotation(rng);
    out.push_back(r);
  }
  return out;
}

// A point on the region's surface (in its frame: a face, the sphere, the cylinder's side or a
// cap), nudged by 0 or a few ulps-worth either way; or anywhere.
Eigen::Vector3d probe_point(Rng& rng, const std::vector<Region>& regions) {
  if (rng.bernoulli(0.4)) return {rng.uniform(-1, 21), rng.uniform(-1, 21), rng.uniform(-1, 5)};
  const Region& r = regions[rng.below(regions.size())];
  const double nudge[] = {0, 0, 1e-12, -1e-12, 1e-9, -1e-9};
  const double eps = nudge[rng.below(6)];
  Eigen::Vector3d local;
  switch (r.shape) {
    case RegionShape::Box:
      for (int a = 0; a < 3; ++a) local[a] = rng.uniform(-r.half[a], r.half[a]);
      local[int(rng.below(3))] = (rng.bernoulli(0.5) ? 1 : -1) * (r.half[int(rng.below(3))] + eps);
      break;
    case RegionShape::Sphere:
      local = Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()).normalized() *
              (r.half.x() + eps);
      break;
    default: {
      const double a = rng.uniform(0, 6.3);
      local = {std::cos(a) * (r.half.x() + eps), std::sin(a) * (r.half.x() + eps),
               rng.bernoulli(0.3) ? (rng.bernoulli(0.5) ? 1 : -1) * (r.half.z() + eps)
                                  : rng.uniform(-r.half.z(), r.half.z())};
    }
  }
  return r.center + r.rot * local;
}

TEST(RegionSet, AnswersAsEveryRegionTestedExactly) {
  Rng rng(42);
  const std::vector<Region> regions = random_regions(rng, 40);
  std::vector<const Region*> ptrs;
  for (const Region& r : regions) ptrs.push_back(&r);
  for (bool planar : {false, true}) {
    const RegionSet set(ptrs, planar);
    int inside = 0, mismatches = 0;
    constexpr int kPoints = 200'000;
    for (int i = 0; i < kPoints; ++i) {
      Eigen::Vector3d p = probe_point(rng, regions);
      if (i % 997 == 0) p[int(rng.below(3))] = std::nan("");
      const bool ref = rules::in_any(ptrs, p, planar);
      inside += ref;
      if (set.contains(p) != ref && ++mismatches <= 5)
        ADD_FAILURE() << "planar " << planar << ": (" << p.transpose() << ") exact " << ref;
    }
    EXPECT_EQ(mismatches, 0);
    // Both answers are common, or the comparison would prove little.
    EXPECT_GT(inside, kPoints / 10) << planar;
    EXPECT_LT(inside, kPoints * 9 / 10) << planar;
  }
  EXPECT_FALSE(RegionSet().contains({1, 1, 1}));
  EXPECT_TRUE(RegionSet().empty());
}

}  // namespace
}  // namespace ropras3::planner::pomdp
