// The exact scalar overlap tests against closed forms, brute-force sampling and each other.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "planner/motion/geometry.h"
#include "planner/random.h"

namespace ropras3::planner::motion {
namespace {

using Eigen::Vector3d;

Vector3d uniform3(Rng& rng, double lo, double hi) {
  return {rng.uniform(lo, hi), rng.uniform(lo, hi), rng.uniform(lo, hi)};
}

Eigen::Matrix3d random_rotation(Rng& rng) {
  Eigen::Quaterniond q(rng.normal(), rng.normal(), rng.normal(), rng.normal());
  return q.normalized().toRotationMatrix();
}

TEST(Geometry, AxisAlignedBoxesTouchingFacesAndCornersCollide) {
  Box b;
  b.center = {0, 0, 0};
  b.half = {1, 2, 3};
  const Vector3d h(0.5, 0.5, 0.5);
  EXPECT_TRUE(aabb_overlaps({1.5, 0, 0}, h, b));
  EXPECT_TRUE(aabb_overlaps({1.5, 2.5, 3.5}, h, b));  // corner on corner
  EXPECT_FALSE(aabb_overlaps({1.5 + 1e-12, 2.5, 3.5}, h, b));
  EXPECT_FALSE(aabb_overlaps({0, 2.5000001, 0}, h, b));
}

TEST(Geometry, RotatedBoxSeparatingAxes) {
  Box b;
  b.half = {1, 1, 1};
  b.rot = Eigen::AngleAxisd(M_PI / 4, Vector3d::UnitZ()).toRotationMatrix();
  b.axis_aligned = false;
  const Vector3d h(0.5, 0.5, 0.5);
  const double reach = std::sqrt(2.0) + 0.5;  // the rotated box's corner sticks out to sqrt 2
  EXPECT_TRUE(aabb_overlaps({reach - 1e-9, 0, 0}, h, b));
  EXPECT_FALSE(aabb_overlaps({reach + 1e-9, 0, 0}, h, b));
  // Beside the corner, along the diagonal: the face at distance 1 decides (an OBB axis).
  const double diag = (1 + 0.5 * std::sqrt(2.0)) / std::sqrt(2.0);
  EXPECT_TRUE(aabb_overlaps({diag - 1e-9, diag - 1e-9, 0}, h, b));
  EXPECT_FALSE(aabb_overlaps({diag + 1e-6, diag + 1e-6, 0}, h, b));
}

// A separation claim must never hide a shared point: sample the robot box for points inside
// the rotated box. And a random tilt of 0 must agree with the axis-aligned test.
TEST(Geometry, RotatedBoxAgreesWithSampling) {
  Rng rng(7);
  int overlaps = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Box b;
    b.half = uniform3(rng, 0.2, 1.5);
    b.rot = random_rotation(rng);
    b.axis_aligned = false;
    const Vector3d h = uniform3(rng, 0.2, 1.0);
    const Vector3d c = uniform3(rng, -2.5, 2.5);
    const bool sat = aabb_overlaps(c, h, b);
    overlaps += sat;
    bool sampled = false;
    for (int k = 0; k < 3000 && !sampled; ++k) {
      const Vector3d p = c + h.cwiseProduct(uniform3(rng, -1, 1));
      sampled = ((b.rot.transpose() * (p - b.center)).array().abs() <= b.half.array()).all();
    }
    if (sampled) {
      EXPECT_TRUE(sat) << "trial " << trial;
    }
    Box aligned = b;
    aligned.rot.setIdentity();
    Box flagged = aligned;
    flagged.axis_aligned = false;
    EXPECT_EQ(aabb_overlaps(c, h, aligned), aabb_overlaps(c, h, flagged)) << "trial " << trial;
  }
  EXPECT_GT(overlaps, 50);
  EXPECT_LT(overlaps, 350);
}

TEST(Geometry, SegmentBoxDistanceMatchesDenseSampling) {
  Rng rng(11);
  for (int trial = 0; trial < 300; ++trial) {
    const Vector3d a = uniform3(rng, -3, 3), b = uniform3(rng, -3, 3);
    const Vector3d c = uniform3(rng, -1, 1), h = uniform3(rng, 0.1, 1);
    double sampled = 1e300;
    const int n = 20000;
    for (int i = 0; i <= n; ++i)
      sampled = std::min(sampled, sq_dist_point_aabb(a + (b - a) * (double(i) / n), c, h));
    const double exact = sq_dist_segment_aabb(a, b, c, h);
    EXPECT_LE(exact, sampled + 1e-12);
    EXPECT_NEAR(std::sqrt(exact), std::sqrt(sampled), 1e-3) << "trial " << trial;
  }
  // Parallel to a face, and a segment through the box.
  EXPECT_DOUBLE_EQ(sq_dist_segment_aabb({-5, 2, 0}, {5, 2, 0}, {0, 0, 0}, {1, 1, 1}), 1.0);
  EXPECT_EQ(sq_dist_segment_aabb({-5, 0, 0}, {5, 0.5, 0}, {0, 0, 0}, {1, 1, 1}), 0.0);
}

TEST(Geometry, CapsuleAndSphereTouchingCollide) {
  const Vector3d h(0.5, 0.5, 0.5);
  Capsule cap;
  cap.p0 = {2, -3, 0};
  cap.p1 = {2, 3, 0};
  cap.radius = 1.5;
  EXPECT_TRUE(aabb_overlaps({0, 0, 0}, h, cap));  // distance 1.5 exactly
  EXPECT_FALSE(aabb_overlaps({-1e-9, 0, 0}, h, cap));
  Sphere s;
  s.center = {3, 0, 0};
  s.radius = 1;
  EXPECT_TRUE(sphere_overlaps({0, 0, 0}, 2, s));
  EXPECT_FALSE(sphere_overlaps({-1e-9, 0, 0}, 2, s));
  EXPECT_TRUE(aabb_overlaps({1.5, 0.5, 0}, h, s));
}

TEST(Geometry, CylinderClosedFormAndGjkAgree) {
  Rng rng(13);
  int overlaps = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    Cylinder cyl;
    cyl.center = uniform3(rng, -1, 1);
    const int k = int(rng.below(3));
    cyl.axis = Vector3d::Unit(k) * (rng.bernoulli(0.5) ? 1 : -1);
    cyl.radius = rng.uniform(0.1, 1);
    cyl.half_length = rng.uniform(0.1, 2);
    const Vector3d c = uniform3(rng, -3, 3), h = uniform3(rng, 0.1, 1);
    ASSERT_EQ(cylinder_aligned_axis(cyl), k);
    const bool closed = aabb_overlaps(c, h, cyl);
    overlaps += closed;
    EXPECT_EQ(closed, aabb_overlaps_cylinder_gjk(c, h, cyl)) << "trial " << trial;
  }
  EXPECT_GT(overlaps, 200);
}

TEST(Geometry, TiltedCylinderAgreesWithSampling) {
  Rng rng(17);
  for (int trial = 0; trial < 300; ++trial) {
    Cylinder cyl;
    cyl.axis = Vector3d(rng.normal(), rng.normal(), rng.normal()).normalized();
    cyl.radius = rng.uniform(0.2, 1);
    cyl.half_length = rng.uniform(0.2, 2);
    const Vector3d c = uniform3(rng, -2.5, 2.5), h = uniform3(rng, 0.2, 1);
    const bool gjk = aabb_overlaps(c, h, cyl);
    bool sampled = false;
    for (int i = 0; i < 3000 && !sampled; ++i)
      sampled = sq_dist_point_cylinder(c + h.cwiseProduct(uniform3(rng, -1, 1)), cyl) == 0;
    if (sampled) {
      EXPECT_TRUE(gjk) << "trial " << trial;
    }
    // Far from the box by more than the cylinder's reach: never overlapping.
    Cylinder far = cyl;
    far.center = c + Vector3d(h.norm() + cyl.radius + cyl.half_length + 0.01, 0, 0);
    EXPECT_FALSE(aabb_overlaps(c, h, far)) << "trial " << trial;
    // A cylinder whose axis passes through the box's centre always overlaps.
    Cylinder through = cyl;
    through.center = c + cyl.axis * (0.5 * cyl.half_length);
    EXPECT_TRUE(aabb_overlaps(c, h, through)) << "trial " << trial;
  }
}

TEST(Geometry, PointCylinderDistance) {
  Cylinder cyl;
  cyl.axis = {0, 0, 1};
  cyl.radius = 1;
  cyl.half_length = 2;
  EXPECT_DOUBLE_EQ(sq_dist_point_cylinder({3, 0, 0}, cyl), 4.0);
  EXPECT_DOUBLE_EQ(sq_dist_point_cylinder({0, 0, 5}, cyl), 9.0);
  EXPECT_DOUBLE_EQ(sq_dist_point_cylinder({4, 0, 6}, cyl), 9.0 + 16.0);
  EXPECT_EQ(sq_dist_point_cylinder({0.5, 0.5, 1}, cyl), 0.0);
}

}  // namespace
}  // namespace ropras3::planner::motion
