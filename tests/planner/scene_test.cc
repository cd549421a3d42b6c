#include "planner/scene.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

namespace ropras3::planner {
namespace {

TEST(Region, BoxContainsRespectsRotation) {
  Region r;
  r.shape = RegionShape::Box;
  r.center = {1, 1, 0};
  r.half = {2, 0.5, 1};
  r.rot = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  // Rotated by 90 degrees the long side lies along y.
  EXPECT_TRUE(r.contains({1, 2.9, 0}));
  EXPECT_FALSE(r.contains({2.9, 1, 0}));
}

TEST(Region, SphereAndCylinder) {
  Region s;
  s.shape = RegionShape::Sphere;
  s.half = {1, 0, 0};
  EXPECT_TRUE(s.contains({0.6, 0.6, 0.3}));
  EXPECT_FALSE(s.contains({0.8, 0.8, 0}));
  Region c;
  c.shape = RegionShape::Cylinder;
  c.half = {1, 0, 2};
  EXPECT_TRUE(c.contains({0.6, 0.6, 1.9}));
  EXPECT_FALSE(c.contains({0, 0, 2.1}));
}

}  // namespace
}  // namespace ropras3::planner
