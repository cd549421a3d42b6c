// The extractor agrees with MuJoCo: for 10,000 random placements of the robot in every committed
// world, "hits an obstacle" by the planner's scene (motion::ScalarChecker on the extracted
// scene) equals "has a contact with an obstacle geom" by MuJoCo's own collision detection on the
// placed robot (qpos set, mj_kinematics + mj_collision).
//
// Tolerance band: placements within kBand of a surface are skipped. They are found by the
// planner itself: the robot grown by kBand and shrunk by kBand disagree about hitting anything.
// MuJoCo's convex-pair solvers (cylinders, meshes) converge to ~1e-6, well inside the band.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <memory>

#include "planner/motion/scalar_checker.h"
#include "planner/random.h"
#include "sim/world/world.h"
#include "world_test_util.h"

namespace ropras3::sim::world {
namespace {

constexpr double kBand = 1e-3;
constexpr int kPlacements = 10000;

planner::Scene resized(planner::Scene s, double by) {
  s.robot.half.array() += by;
  s.robot.radius += by;
  return s;
}

// Axis-aligned boxes (lo, hi) around each obstacle, for sampling near surfaces.
std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> obstacle_boxes(const planner::Scene& s) {
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> out;
  for (const planner::Box& b : s.boxes) {
    const Eigen::Vector3d e = b.rot.cwiseAbs() * b.half;
    out.emplace_back(b.center - e, b.center + e);
  }
  for (const planner::Sphere& sp : s.spheres)
    out.emplace_back(sp.center.array() - sp.radius, sp.center.array() + sp.radius);
  for (const planner::Capsule& c : s.capsules)
    out.emplace_back(c.p0.cwiseMin(c.p1).array() - c.radius,
                     c.p0.cwiseMax(c.p1).array() + c.radius);
  for (const planner::Cylinder& c : s.cylinders) {
    const Eigen::Vector3d e =
        c.axis.cwiseAbs() * c.half_length + Eigen::Vector3d::Constant(c.radius);
    out.emplace_back(c.center - e, c.center + e);
  }
  return out;
}

class CollisionAgreement : public ::testing::TestWithParam<std::string> {};

TEST_P(CollisionAgreement, PlannerSceneMatchesMujocoContacts) {
  const World world = World::load(testing::world_path(GetParam()));
  const planner::Scene& scene = world.scene();
  const planner::motion::ScalarChecker exact(scene), grown(resized(scene, kBand)),
      shrunk(resized(scene, -kBand));
  const mjModel* m = world.model();
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m), mj_deleteData);
  mj_resetDataKeyframe(m, d.get(), mj_name2id(m, mjOBJ_KEY, "home"));
  const RobotHandle& robot = world.robots().front();
  const int robot_geom = robot.geoms.front();

  // Half the placements uniform over the map (the body inside the bounds, or just past them),
  // half in the neighbourhood of a random obstacle, where the answers are interesting.
  const auto near = obstacle_boxes(scene);
  const Eigen::Vector3d margin = scene.robot.half + Eigen::Vector3d::Constant(0.3);
  planner::Rng rng(std::hash<std::string>{}(GetParam()));
  int collisions = 0, free = 0, skipped = 0, mismatches = 0;
  for (int i = 0; i < kPlacements; ++i) {
    Eigen::Vector3d lo = scene.bounds.lo - margin, hi = scene.bounds.hi + margin;
    if (i % 2 == 1) {
      const auto& [blo, bhi] = near[rng.below(near.size())];
      lo = lo.cwiseMax(blo - margin);
      hi = hi.cwiseMin(bhi + margin);
      if (!(lo.array() < hi.array()).all()) continue;
    }
    Eigen::Vector3d c(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()),
                      rng.uniform(lo.z(), hi.z()));
    if (scene.robot.dims == 2) c.z() = scene.robot.fixed_z;
    if (grown.hits_obstacle(c) != shrunk.hits_obstacle(c)) {
      ++skipped;
      continue;
    }
    for (int a = 0; a < robot.dims(); ++a) d->qpos[robot.qpos_adr[a]] = c[a];
    mj_kinematics(m, d.get());
    mj_collision(m, d.get());
    bool contact = false;
    for (int k = 0; k < d->ncon; ++k) {
      const int g1 = d->contact[k].geom1, g2 = d->contact[k].geom2;
      contact |= (g1 == robot_geom && world.is_obstacle_geom(g2)) ||
                 (g2 == robot_geom && world.is_obstacle_geom(g1));
    }
    const bool planner_says = exact.hits_obstacle(c);
    (planner_says ? collisions : free)++;
    if (planner_says != contact && mismatches++ < 5)
      ADD_FAILURE() << GetParam() << ": robot at " << c.transpose() << ": planner "
                    << (planner_says ? "collides" : "free") << ", MuJoCo "
                    << (contact ? "contact" : "no contact");
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_LT(skipped, kPlacements / 20) << "the band should be thin";
  // Light-Dark's 2-D robot can touch nothing (its only geom is the floor below it).
  if (GetParam() != "lightdark")
    EXPECT_GT(collisions, kPlacements / 20) << "placements must exercise contacts";
  else
    EXPECT_EQ(collisions, 0);
  EXPECT_GT(free, kPlacements / 20);
  RecordProperty("collisions", collisions);
  RecordProperty("skipped", skipped);
}

INSTANTIATE_TEST_SUITE_P(All, CollisionAgreement, ::testing::ValuesIn(testing::committed_worlds()));

}  // namespace
}  // namespace ropras3::sim::world
