// The SIMD and scalar checkers agree exactly at the separating boundary of every shape pair:
// robot (2-D box, 3-D box, sphere) against each obstacle kind, against the bounds, and robot
// against robot in a team. Boundary points are found by bisection with the scalar checker, then
// perturbed by a few ulps; motions are built so that one interior sample lands on the boundary
// (so the rounding of the sample points matters too). Rounding that differed between the
// checkers (a multiply-add fused in one translation unit and not in the other) shows up here.
// Also: NaN and infinite configurations are invalid for both checkers, without undefined
// behaviour (the ASan/UBSan build runs these).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "planner/motion/scalar_checker.h"
#include "planner/motion/simd_checker.h"
#include "tests/planner/motion_test_scenes.h"
#include "tests/planner/scene_builder.h"

namespace ropras3::planner::motion {
namespace {

using Eigen::Vector3d;

enum class Obstacle { Aabb, Obb, Sphere, Capsule, AlignedCylinder, TiltedCylinder, Bounds };
const char* name(Obstacle o) {
  switch (o) {
    case Obstacle::Aabb:
      return "aabb";
    case Obstacle::Obb:
      return "rotated box";
    case Obstacle::Sphere:
      return "sphere";
    case Obstacle::Capsule:
      return "capsule";
    case Obstacle::AlignedCylinder:
      return "aligned cylinder";
    case Obstacle::TiltedCylinder:
      return "tilted cylinder";
    case Obstacle::Bounds:
      return "bounds";
  }
  return "?";
}

struct RobotKind {
  const char* name;
  RobotShape shape;
  int dims;
};
const RobotKind kRobots[] = {{"2-D box", RobotShape::Box, 2},
                             {"3-D box", RobotShape::Box, 3},
                             {"sphere", RobotShape::Sphere, 3}};
const Obstacle kObstacles[] = {Obstacle::Aabb,
                               Obstacle::Obb,
                               Obstacle::Sphere,
                               Obstacle::Capsule,
                               Obstacle::AlignedCylinder,
                               Obstacle::TiltedCylinder,
                               Obstacle::Bounds};

Eigen::Matrix3d random_rotation(Rng& rng) {
  return Eigen::Quaterniond(
             Eigen::Vector4d(rng.normal(), rng.normal(), rng.normal(), rng.normal()).normalized())
      .toRotationMatrix();
}

// One obstacle of the kind at (10, 10, 3) in [0, 20]^2 x [0, 6] (none for Bounds); `inside`
// is a centre that collides.
Scene one_obstacle(Rng& rng, const RobotKind& rk, Obstacle o, Vector3d& inside) {
  Scene s;
  s.bounds = {{0, 0, 0}, {20, 20, 6}};
  s.robot.shape = rk.shape;
  s.robot.half = {0.3, 0.2, 0.25};
  s.robot.radius = 0.2;
  s.robot.dims = rk.dims;
  s.robot.fixed_z = 3;
  const Vector3d c(10, 10, 3);
  inside = c;
  switch (o) {
    case Obstacle::Aabb:
    case Obstacle::Obb: {
      Box b;
      b.center = c;
      b.half = testing::uniform_in(rng, {0.2, 0.2, 0.2}, {1.5, 1.5, 1.5});
      if (o == Obstacle::Obb) {
        b.rot = random_rotation(rng);
        b.axis_aligned = false;
      }
      s.boxes.push_back(b);
      break;
    }
    case Obstacle::Sphere: {
      Sphere sp;
      sp.center = c;
      sp.radius = rng.uniform(0.2, 1.2);
      s.spheres.push_back(sp);
      break;
    }
    case Obstacle::Capsule: {
      Capsule cap;
      Vector3d u = testing::unit_vector(rng);
      if (rk.dims == 2) u.z() = 0;
      u.normalize();
      cap.p0 = c - u;
      cap.p1 = c + u;
      cap.radius = rng.uniform(0.1, 0.6);
      s.capsules.push_back(cap);
      break;
    }
    case Obstacle::AlignedCylinder:
    case Obstacle::TiltedCylinder: {
      Cylinder cyl;
      cyl.center = c;
      cyl.axis = o == Obstacle::TiltedCylinder ? testing::unit_vector(rng)
                                               : Vector3d::Unit(int(rng.below(3)));
      cyl.radius = rng.uniform(0.2, 1);
      cyl.half_length = rng.uniform(0.3, 2);
      s.cylinders.push_back(cyl);
      break;
    }
    case Obstacle::Bounds: {
      // Outside the bounds collides: the boundary is the robot touching a wall of the map.
      inside = Vector3d(-1, 10, 3);
      break;
    }
  }
  return s;
}

Vector3d direction(Rng& rng, int dims) {
  Vector3d u = testing::unit_vector(rng);
  if (dims == 2) u.z() = 0;
  return u.normalized();
}

// The last colliding and first free points on inside -> outside, to rounding.
void bisect(const ScalarChecker& scalar, const Vector3d& inside, const Vector3d& outside,
            Vector3d& hit, Vector3d& free) {
  double lo = 0, hi = 1;  // lo collides, hi is free
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid == lo || mid == hi) break;
    (scalar.valid(inside + mid * (outside - inside)) ? hi : lo) = mid;
  }
  hit = inside + lo * (outside - inside);
  free = inside + hi * (outside - inside);
}

Vector3d nudge(Vector3d p, int axis, int ulps) {
  for (int k = 0; k < std::abs(ulps); ++k)
    p[axis] = std::nextafter(p[axis], ulps > 0 ? 1e300 : -1e300);
  return p;
}

TEST(CheckerBoundary, EveryShapePairAgreesAtTheSeparatingBoundary) {
  for (const RobotKind& rk : kRobots)
    for (const Obstacle o : kObstacles) {
      Rng rng(77 + 13 * int(o) + 5 * rk.dims + int(rk.shape));
      int states = 0, motions = 0, mismatches = 0, valid = 0;
      for (int scene_no = 0; scene_no < 4; ++scene_no) {
        Vector3d inside;
        const Scene s = one_obstacle(rng, rk, o, inside);
        const ScalarChecker scalar(s);
        const SimdChecker simd(s);
        const SimdChecker simd_all(s, false);
        ASSERT_FALSE(scalar.valid(inside)) << rk.name << " / " << name(o);
        for (int trial = 0; trial < 40; ++trial) {
          // Towards a free point: a random direction out of the obstacle (into the map for
          // the bounds).
          Vector3d outside = inside + 4.5 * direction(rng, rk.dims);
          if (o == Obstacle::Bounds) outside = Vector3d(rng.uniform(2, 18), rng.uniform(2, 18), 3);
          if (rk.dims == 3 && o == Obstacle::Bounds) outside.z() = rng.uniform(1, 5);
          if (!scalar.valid(outside)) continue;
          Vector3d hit, free;
          bisect(scalar, inside, outside, hit, free);
          std::vector<Vector3d> points = {hit, free};
          for (int axis = 0; axis < rk.dims; ++axis)
            for (int u : {-2, -1, 1, 2}) {
              points.push_back(nudge(hit, axis, u));
              points.push_back(nudge(free, axis, u));
            }
          std::vector<double> xs, ys, zs;
          for (const Vector3d& p : points) {
            xs.push_back(p.x());
            ys.push_back(p.y());
            zs.push_back(p.z());
          }
          std::vector<char> batch(points.size());
          simd.valid_many(xs.data(), ys.data(), zs.data(), points.size(),
                          reinterpret_cast<bool*>(batch.data()));
          for (std::size_t i = 0; i < points.size(); ++i) {
            const bool ref = scalar.valid(points[i]);
            valid += ref;
            ++states;
            if ((simd.valid(points[i]) != ref || simd_all.valid(points[i]) != ref ||
                 bool(batch[i]) != ref) &&
                ++mismatches <= 3)
              ADD_FAILURE() << rk.name << " / " << name(o) << ": state (" << points[i].transpose()
                            << ") scalar " << ref;
          }
          // Motions whose sample at t = 1/3 (n = 3) is the boundary point, one through each
          // end of the bisection, and one ending on it.
          for (const Vector3d& p : {hit, free}) {
            const Vector3d w = 0.3 * direction(rng, rk.dims);
            const Vector3d a = p - w, b = p + 2 * w;
            const double res = (b - a).norm() / 2.9999;
            for (const auto& [from, to] : {std::pair{a, b}, std::pair{outside, p}}) {
              const bool ref = scalar.motion_valid(from, to, res);
              ++motions;
              int n = 0;
              const int prefix = simd.valid_prefix(from, to, res, &n);
              if ((simd.motion_valid(from, to, res) != ref ||
                   simd_all.motion_valid(from, to, res) != ref || (prefix == n + 1) != ref) &&
                  ++mismatches <= 3)
                ADD_FAILURE() << rk.name << " / " << name(o) << ": motion (" << from.transpose()
                              << ") -> (" << to.transpose() << ") scalar " << ref;
            }
          }
        }
      }
      EXPECT_EQ(mismatches, 0) << rk.name << " / " << name(o);
      EXPECT_GT(motions, 150) << rk.name << " / " << name(o);
      // Both verdicts, many times: the points straddle the boundary.
      EXPECT_GT(valid, states / 5) << rk.name << " / " << name(o);
      EXPECT_LT(valid, states - states / 5) << rk.name << " / " << name(o);
    }
}

TEST(CheckerBoundary, TeamRobotsAgreeWhereTheyTouch) {
  for (const RobotShape shape : {RobotShape::Sphere, RobotShape::Box}) {
    Scene s;
    s.bounds = {{0, 0, 0}, {30, 30, 4}};
    s.robot.shape = shape;
    s.robot.half = {0.3, 0.2, 0.25};
    s.robot.radius = 0.2;
    s.robot.dims = 3;
    s.robot.count = 4;
    const ScalarChecker scalar(s);
    const SimdChecker simd(s);
    Rng rng(shape == RobotShape::Box ? 5 : 6);
    int mismatches = 0, valid = 0, total = 0;
    for (int trial = 0; trial < 300; ++trial) {
      const Vector3d r0 = testing::uniform_in(rng, {5, 5, 1}, {25, 25, 3});
      const Vector3d far = r0 + 2 * testing::unit_vector(rng);
      // Robot 1 from on top of robot 0 out to `far`, bisected to where they just touch.
      double lo = 0, hi = 1;
      auto team = [&](const Vector3d& r1) {
        return std::vector<double>{r0.x(), r0.y(), r0.z(), r1.x(), r1.y(), r1.z(),
                                   2,      2,      2,      28,     28,     2};
      };
      if (!scalar.valid_team(team(far))) continue;
      for (int i = 0; i < 80; ++i) {
        const double mid = 0.5 * (lo + hi);
        if (mid == lo || mid == hi) break;
        (scalar.valid_team(team(r0 + mid * (far - r0))) ? hi : lo) = mid;
      }
      for (const double t : {lo, hi})
        for (int axis = 0; axis < 3; ++axis)
          for (int u : {-1, 0, 1}) {
            const Vector3d r1 = nudge(r0 + t * (far - r0), axis, u);
            const std::vector<double> q = team(r1);
            const bool ref = scalar.valid_team(q);
            valid += ref;
            ++total;
            if (simd.team_valid(q) != ref && ++mismatches <= 3)
              ADD_FAILURE() << "team state, robot 1 at (" << r1.transpose() << ") scalar " << ref;
            // A team motion whose sample at t = 1/3 is q.
            std::vector<double> a = q, b = q;
            const Vector3d w = 0.2 * testing::unit_vector(rng);
            for (int k = 0; k < 12; ++k) {
              a[k] -= w[k % 3] * (k / 3 == 1 ? 1 : 0.5);
              b[k] += 2 * w[k % 3] * (k / 3 == 1 ? 1 : 0.5);
            }
            const double res = config_distance(a, b) / 2.9999;
            const bool mref = scalar.team_motion_valid(a, b, res);
            int n = 0;
            if ((simd.team_motion_valid(a, b, res) != mref ||
                 (simd.team_valid_prefix(a, b, res, &n) == n + 1) != mref) &&
                ++mismatches <= 3)
              ADD_FAILURE() << "team motion through robot 1 at (" << r1.transpose() << ")";
          }
    }
    EXPECT_EQ(mismatches, 0);
    EXPECT_GT(valid, total / 5);
    EXPECT_LT(valid, total - total / 5);
  }
}

TEST(CheckerBoundary, NanAndInfiniteConfigurationsAreInvalid) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const RobotKind& rk : kRobots) {
    Rng rng(3);
    const Scene s = planner::testing::mixed_scene(rng, rk.shape, rk.dims, 1);
    const ScalarChecker scalar(s);
    const SimdChecker simd(s);
    const SimdChecker simd_all(s, false);
    const Vector3d ok = testing::uniform_in(rng, {1, 1, 0.5}, {19, 19, 5.5});
    for (const double bad : {nan, inf, -inf})
      for (int axis = 0; axis < rk.dims; ++axis) {
        Vector3d p = ok;
        p[axis] = bad;
        EXPECT_FALSE(scalar.valid(p)) << rk.name << " axis " << axis << " = " << bad;
        EXPECT_FALSE(simd.valid(p)) << rk.name << " axis " << axis << " = " << bad;
        EXPECT_FALSE(simd_all.valid(p)) << rk.name << " axis " << axis << " = " << bad;
        for (const auto& [a, b] : {std::pair{ok, p}, std::pair{p, ok}, std::pair{p, p}}) {
          EXPECT_FALSE(scalar.motion_valid(a, b, 0.1)) << rk.name << " = " << bad;
          EXPECT_FALSE(simd.motion_valid(a, b, 0.1)) << rk.name << " = " << bad;
          EXPECT_FALSE(simd_all.motion_valid(a, b, 0.1)) << rk.name << " = " << bad;
          int n = -1;
          const int prefix = simd.valid_prefix(a, b, 0.1, &n);
          EXPECT_LT(prefix, n + 1) << rk.name << " = " << bad;
        }
        bool out = true;
        simd.valid_many(&p.x(), &p.y(), &p.z(), 1, &out);
        EXPECT_FALSE(out);
      }
  }
  // Teams: any coordinate of any robot.
  Rng rng(4);
  const Scene s = planner::testing::mixed_scene(rng, RobotShape::Sphere, 3, 4, 0);
  const ScalarChecker scalar(s);
  const SimdChecker simd(s);
  const std::vector<double> ok = {2, 2, 2, 6, 6, 2, 10, 10, 2, 14, 14, 2};
  ASSERT_TRUE(scalar.valid_team(ok));
  for (const double bad : {nan, inf, -inf})
    for (int k = 0; k < 12; ++k) {
      std::vector<double> q = ok;
      q[k] = bad;
      EXPECT_FALSE(scalar.valid_team(q)) << "coordinate " << k << " = " << bad;
      EXPECT_FALSE(simd.team_valid(q)) << "coordinate " << k << " = " << bad;
      EXPECT_FALSE(scalar.team_motion_valid(ok, q, 0.1));
      EXPECT_FALSE(simd.team_motion_valid(ok, q, 0.1));
      EXPECT_FALSE(simd.team_motion_valid(q, ok, 0.1));
      int n = -1;
      const int prefix = simd.team_valid_prefix(ok, q, 0.1, &n);
      EXPECT_LT(prefix, n + 1);
    }
}

// This translation unit, like every one that sees the kernels, is compiled without fused
// multiply-adds (planner/CMakeLists.txt): x * y + z rounds the product first.
TEST(CheckerBoundary, MultiplyAddsAreNotFusedHere) {
  volatile double x = 1 + 0x1p-30, y = 1 - 0x1p-30, z = -1;
  // Exactly, x * y = 1 - 2^-60: rounded first it is 1, so the sum is 0; fused it is -2^-60.
  EXPECT_EQ(x * y + z, 0.0);
}

}  // namespace
}  // namespace ropras3::planner::motion
