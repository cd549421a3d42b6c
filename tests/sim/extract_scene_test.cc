// sim::world::extract_scene: each geom type becomes the right planner obstacle, regions and
// parameters are read, and mesh obstacles are bounded by their exact oriented box.
#include "sim/world/extract_scene.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>

#include "sim/world/extract_scene_mesh.h"
#include "sim/world/world.h"
#include "sim/worldgen/worldgen.h"
#include "world_test_util.h"

namespace ropras3::sim::world {
namespace {

using testing::mini_world;
using testing::write_temp_world;

const planner::Box& box_named(const planner::Scene& s, const std::string& name) {
  for (const planner::Box& b : s.boxes)
    if (b.name == name) return b;
  throw std::runtime_error("no box " + name);
}

TEST(ExtractScene, PrimitiveObstacles) {
  const World w = World::load(write_temp_world(mini_world(R"(
    <geom name="crate" type="box" pos="3 4 0.5" size="0.5 1 0.5"/>
    <geom name="turned" type="box" pos="6 4 0.5" size="0.5 1 0.5" euler="0 0 90"/>
    <geom name="tilted" type="box" pos="6 7 0.5" size="0.5 1 0.5" euler="0 0 30"/>
    <geom name="ball" type="sphere" pos="2 7 0.5" size="0.4"/>
    <geom name="rod" type="capsule" fromto="7 1 0.5 9 1 0.5" size="0.2"/>
    <geom name="post" type="cylinder" pos="8 5 0.5" size="0.3 0.5"/>
    <geom name="ghost" type="box" pos="1 5 0.5" size="0.5 0.5 0.5" contype="0" conaffinity="0"/>
  )")));
  const planner::Scene& s = w.scene();
  EXPECT_EQ(s.boxes.size(), 4u);  // floor slab, crate, turned, tilted; the ghost is visual only
  const planner::Box& crate = box_named(s, "crate");
  EXPECT_TRUE(crate.axis_aligned);
  EXPECT_TRUE(crate.center.isApprox(Eigen::Vector3d(3, 4, 0.5)));
  EXPECT_TRUE(crate.half.isApprox(Eigen::Vector3d(0.5, 1, 0.5)));
  const planner::Box& turned = box_named(s, "turned");  // 90 degrees: axis-aligned, x and y swap
  EXPECT_TRUE(turned.axis_aligned);
  EXPECT_TRUE(turned.half.isApprox(Eigen::Vector3d(1, 0.5, 0.5), 1e-9));
  const planner::Box& tilted = box_named(s, "tilted");
  EXPECT_FALSE(tilted.axis_aligned);
  EXPECT_NEAR(tilted.rot(1, 0), std::sin(M_PI / 6), 1e-9);
  const planner::Box& floor = box_named(s, "floor");  // the half-space under the plane
  EXPECT_NEAR(floor.center.z() + floor.half.z(), 0.0, 1e-9);
  EXPECT_GT(floor.half.x(), 10);
  ASSERT_EQ(s.spheres.size(), 1u);
  EXPECT_DOUBLE_EQ(s.spheres[0].radius, 0.4);
  ASSERT_EQ(s.capsules.size(), 1u);
  EXPECT_NEAR((s.capsules[0].p1 - s.capsules[0].p0).norm(), 2.0, 1e-9);
  EXPECT_NEAR(s.capsules[0].p0.y(), 1.0, 1e-9);
  ASSERT_EQ(s.cylinders.size(), 1u);
  EXPECT_NEAR(std::abs(s.cylinders[0].axis.z()), 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(s.cylinders[0].half_length, 0.5);
  EXPECT_DOUBLE_EQ(s.cylinders[0].radius, 0.3);
}

TEST(ExtractScene, RobotRegionsAndParams) {
  const World w = World::load(write_temp_world(mini_world(
      R"(<site name="landmark0" type="box" pos="5 5 0.5" size="1 1 0.5"/>
         <site name="light0" type="cylinder" pos="3 3 0.5" size="0.5 1"/>
         <site name="marker" type="sphere" pos="3 3 3" size="0.1"/>)",
      R"(<numeric name="slip_prob" data="0.1"/><numeric name="max_steps" data="99"/>
         <numeric name="sense_radius" data="5"/>)")));
  const planner::Scene& s = w.scene();
  EXPECT_EQ(s.robot.shape, planner::RobotShape::Box);
  EXPECT_EQ(s.robot.dims, 2);
  EXPECT_DOUBLE_EQ(s.robot.fixed_z, 0.5);
  EXPECT_TRUE(s.robot.half.isApprox(Eigen::Vector3d::Constant(0.25)));
  EXPECT_EQ(s.regions.size(), 4u);  // spawn0, goal0, landmark0, light0; "marker" is no region
  ASSERT_EQ(s.regions_of(planner::RegionKind::Light).size(), 1u);
  const planner::Region& light = *s.regions_of(planner::RegionKind::Light).front();
  EXPECT_EQ(light.shape, planner::RegionShape::Cylinder);
  EXPECT_TRUE(light.contains({3.4, 3, 0.5}));
  EXPECT_FALSE(light.contains({3.6, 3, 0.5}));
  EXPECT_DOUBLE_EQ(s.params.slip_prob, 0.1);
  EXPECT_EQ(s.params.max_steps, 99);
  EXPECT_DOUBLE_EQ(s.params.discount, 0.99);  // the documented default
  EXPECT_DOUBLE_EQ(s.params.extra.at("sense_radius"), 5);
  EXPECT_TRUE(s.bounds.hi.isApprox(Eigen::Vector3d(10, 10, 1)));
}

TEST(ExtractScene, TightestFaceBoxOfARotatedBoxIsExact) {
  worldgen::TriMesh m;
  const Eigen::Matrix3f rot = (Eigen::AngleAxisf(0.4f, Eigen::Vector3f::UnitZ()) *
                               Eigen::AngleAxisf(0.3f, Eigen::Vector3f::UnitX()))
                                  .toRotationMatrix();
  m.add_box({1, 2, 3}, {0.5f, 0.2f, 1.5f}, rot);
  std::vector<Eigen::Vector3d> pts;
  for (const auto& v : m.vertices) pts.push_back(v.cast<double>());
  const planner::Box b = tightest_face_box(pts, m.triangles);
  EXPECT_TRUE(b.center.isApprox(Eigen::Vector3d(1, 2, 3), 1e-5));
  EXPECT_NEAR(b.half.prod(), 0.5 * 0.2 * 1.5, 1e-5);
}

TEST(ExtractScene, GeneratedMeshesAreClosedAndOutward) {
  EXPECT_NEAR(worldgen::pillar_mesh().volume(), 0.8 * 0.8 * 4, 1e-4);
  const worldgen::TriMesh drone = worldgen::drone_mesh();
  EXPECT_GT(drone.volume(), 0);
  // Every part is closed, so every edge is shared by exactly two triangles in opposite order.
  std::map<std::pair<int, int>, int> edges;
  for (const Eigen::Vector3i& t : drone.triangles)
    for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
  for (const auto& [e, n] : edges) {
    EXPECT_EQ(n, 1);
    EXPECT_EQ(edges.count({e.second, e.first}), 1u);
  }
}

TEST(ExtractScene, MeshObstacleIsBoundedByItsBox) {
  // A crate written here through assimp, placed rotated: the bound must be the exact box.
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "ropras3_world_tests";
  std::filesystem::create_directories(dir);
  worldgen::write_stl(worldgen::pillar_mesh(), dir / "test_crate.stl");
  std::string xml =
      mini_world(R"(<geom name="crate" type="mesh" mesh="crate" pos="5 5 0" euler="0 0 20"/>)");
  xml.replace(xml.find("<custom>"), 8,
              "<compiler meshdir=\"" + dir.string() +
                  "\"/><asset><mesh name=\"crate\" file=\"test_crate.stl\"/></asset><custom>");
  const World w = World::load(write_temp_world(xml));
  const planner::Box& crate = box_named(w.scene(), "crate");
  Eigen::Vector3d half = crate.half;
  std::sort(half.data(), half.data() + 3);
  EXPECT_TRUE(half.isApprox(Eigen::Vector3d(0.4, 0.4, 2.0), 1e-5));
  // The file's box is centred at (0.3, -0.2, 2) and turned by 30 degrees; the geom adds 20.
  const Eigen::Vector3d expect =
      Eigen::Vector3d(5, 5, 0) +
      Eigen::AngleAxisd(M_PI / 9, Eigen::Vector3d::UnitZ()) * Eigen::Vector3d(0.3, -0.2, 2.0);
  EXPECT_TRUE(crate.center.isApprox(expect, 1e-5)) << crate.center.transpose();
  // Its faces are turned by 50 degrees (mod 90) in the plane.
  const double angle = std::atan2(crate.rot(1, 0), crate.rot(0, 0)) * 180 / M_PI;
  EXPECT_NEAR(std::fmod(angle + 360, 90.0), 50.0, 1e-3) << crate.rot;
}

TEST(ExtractScene, UnnamedMeshIsFoundByItsFileStem) {
  // MuJoCo names a <mesh> without a name after its file; the extractor's index must agree.
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "ropras3_world_tests";
  std::filesystem::create_directories(dir);
  worldgen::write_stl(worldgen::pillar_mesh(), dir / "test_crate2.stl");
  std::string xml =
      mini_world(R"(<geom name="crate" type="mesh" mesh="test_crate2" pos="5 5 0"/>)");
  xml.replace(xml.find("<custom>"), 8,
              "<compiler meshdir=\"" + dir.string() +
                  "\"/><asset><mesh file=\"test_crate2.stl\"/></asset><custom>");
  const World w = World::load(write_temp_world(xml));  // unnamed mesh: named after its file
  EXPECT_EQ(w.scene().boxes.size(), 2u);
}

}  // namespace
}  // namespace ropras3::sim::world
