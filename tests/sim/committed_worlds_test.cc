// Every committed world loads, steps 1,000 physics steps stably with its robots driven through
// their actuators, and its regions and path requirements hold.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <span>

#include "planner/heuristics/distance_field.h"
#include "planner/motion/scalar_checker.h"
#include "planner/scenarios/lightdark_model.h"
#include "planner/scenarios/lightdark_rules.h"
#include "sim/physics/environment.h"
#include "sim/scenarios/scenario.h"
#include "sim/world/world.h"
#include "world_test_util.h"

namespace ropras3::sim::world {
namespace {

using planner::RegionKind;

class CommittedWorld : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    world = std::make_unique<World>(World::load(testing::world_path(GetParam())));
  }
  std::unique_ptr<World> world;
};

TEST_P(CommittedWorld, StepsStablyAndActuatorsTrack) {
  const mjModel* m = world->model();
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m), mj_deleteData);
  const int home = world->home_key();
  ASSERT_GE(home, 0) << "every world has a keyframe 'home'";
  mj_resetDataKeyframe(m, d.get(), home);
  // Command one primitive step along +x then +y for robot 0, the others hold still.
  const RobotHandle& r = world->robots().front();
  const double step = world->params().step_size;
  const Eigen::Vector3d start(d->qpos[r.qpos_adr[0]], d->qpos[r.qpos_adr[1]],
                              r.dims() == 3 ? d->qpos[r.qpos_adr[2]] : r.home.z());
  for (int i = 0; i < 1000; ++i) {
    if (i == 0) d->ctrl[r.actuator[0]] = start.x() + step;
    if (i == 500) d->ctrl[r.actuator[1]] = start.y() + step;
    mj_step(m, d.get());
  }
  for (int i = 0; i < m->nq; ++i) ASSERT_TRUE(std::isfinite(d->qpos[i])) << GetParam();
  EXPECT_EQ(d->warning[mjWARN_BADQACC].number, 0);
  // The home placement is free and the steps chosen are free too: the robot got there.
  EXPECT_NEAR(d->qpos[r.qpos_adr[0]], start.x() + step, 0.02) << GetParam();
  EXPECT_NEAR(d->qpos[r.qpos_adr[1]], start.y() + step, 0.02) << GetParam();
  for (int k = 0; k < m->nv; ++k) EXPECT_LT(std::abs(d->qvel[k]), 0.1) << "settled";
}

TEST_P(CommittedWorld, HomeAndSpawnsAreFree) {
  const planner::Scene& s = world->scene();
  const planner::motion::ScalarChecker checker(s);
  const mjModel* m = world->model();
  const int home = mj_name2id(m, mjOBJ_KEY, "home");
  std::vector<Eigen::Vector3d> centres;
  for (const RobotHandle& r : world->robots()) {
    const mjtNum* q = m->key_qpos + home * m->nq;
    centres.emplace_back(q[r.qpos_adr[0]], q[r.qpos_adr[1]],
                         r.dims() == 3 ? q[r.qpos_adr[2]] : s.robot.fixed_z);
  }
  if (centres.size() == 1)
    EXPECT_TRUE(checker.valid(centres[0]));
  else
    EXPECT_TRUE(checker.valid_team(centres));
  for (const planner::Region* spawn : s.regions_of(RegionKind::Spawn)) {
    Eigen::Vector3d c = spawn->center;
    if (s.robot.dims == 2) c.z() = s.robot.fixed_z;
    EXPECT_TRUE(checker.valid(c)) << spawn->name;
    for (const planner::Region* danger : s.regions_of(RegionKind::Danger))
      EXPECT_FALSE(danger->contains(c)) << spawn->name << " in " << danger->name;
  }
}

INSTANTIATE_TEST_SUITE_P(All, CommittedWorld, ::testing::ValuesIn(testing::committed_worlds()));

// Moves along the lattice from `anchor` to the nearest goal of `s`, avoiding obstacles and
// dangers, by the planner's own collision checker.
double moves_to_goal(const planner::Scene& s, const Eigen::Vector3d& anchor) {
  const planner::motion::ScalarChecker checker(s);
  const auto dangers = s.regions_of(RegionKind::Danger);
  const planner::heuristics::DistanceField field(
      s, anchor, [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
        for (const planner::Region* d : dangers)
          if (d->contains(b)) return false;
        return checker.motion_valid(a, b, 0.05);
      });
  return field.moves_to_goal(anchor);
}
double moves_to_goal(const World& world, const Eigen::Vector3d& anchor) {
  return moves_to_goal(world.scene(), anchor);
}

// Both mazes: the paper's Figure 1(b) (maze2d) and the corridor maze (maze2d_corridors).
class MazeWorld : public ::testing::TestWithParam<std::string> {};

TEST_P(MazeWorld, EverySpawnNeedsAtLeast100MovesAndReachesEveryLandmark) {
  const World w = World::load(testing::world_path(GetParam()));
  const planner::Scene& s = w.scene();
  const auto spawns = s.regions_of(RegionKind::Spawn);
  const auto landmarks = s.regions_of(RegionKind::Landmark);
  ASSERT_EQ(spawns.size(), 2u);
  EXPECT_GE(landmarks.size(), 6u);
  EXPECT_GE(s.regions_of(RegionKind::Danger).size(), 4u);
  for (const planner::Region* sp : spawns) {
    const Eigen::Vector3d anchor(sp->center.x(), sp->center.y(), s.robot.fixed_z);
    const double moves = moves_to_goal(s, anchor);
    EXPECT_TRUE(std::isfinite(moves)) << sp->name << ": the goal must be reachable";
    EXPECT_GE(moves, 100) << sp->name;
    for (const planner::Region* lm : landmarks) {
      EXPECT_FALSE(lm->contains(anchor)) << sp->name << " lies in " << lm->name;
      // The landmark as the only goal: reachable from this spawn without entering a danger.
      planner::Scene to_landmark = s;
      std::erase_if(to_landmark.regions,
                    [](const planner::Region& r) { return r.kind == RegionKind::Goal; });
      planner::Region goal = *lm;
      goal.kind = RegionKind::Goal;
      to_landmark.regions.push_back(goal);
      EXPECT_TRUE(std::isfinite(moves_to_goal(to_landmark, anchor)))
          << lm->name << " cannot be reached from " << sp->name;
    }
  }
  // Spawns share one lattice: their offset is a whole number of steps.
  const Eigen::Vector3d offset = (spawns[0]->center - spawns[1]->center) / s.params.step_size;
  EXPECT_TRUE(offset.isApprox(offset.array().round().matrix()));
}

INSTANTIATE_TEST_SUITE_P(Both, MazeWorld, ::testing::Values("maze2d", "maze2d_corridors"));

// The paper's maze carries no planner tuning: the planner's defaults (and what a helper derives
// from the scene) must do.
TEST(FigureMaze, HasNoPlannerTuning) {
  const World w = World::load(testing::world_path("maze2d"));
  for (const char* name : {"rrt_range", "rrt_extend", "rrt_balance", "rrt_max_iterations",
                           "tree_depth", "max_macro_steps", "leaf_entropy_weight", "max_plans"})
    EXPECT_EQ(w.scene().params.extra.count(name), 0u) << name;
}

// Light-Dark as MAGIC's: episodes are drawn in the 8 x 8 box, but a move past its edge is not
// stopped (the bounds lie 8 m beyond it), so the box's edge cannot stand in for the light.
TEST(LightDarkWorld, EpisodesAreDrawnInTheBoxAndMovesLeaveIt) {
  const World w = World::load(testing::world_path("lightdark"));
  physics::Environment env(w, sim::scenarios::of(w));
  planner::Rng rng(4);
  for (int k = 0; k < 20; ++k) {
    const planner::Scene scene = env.draw_scene(rng);
    const auto e = planner::scenarios::rules::lightdark_episode_of(scene);
    for (double v : {e.start_mean.x(), e.start_mean.y(), e.goal.x(), e.goal.y(), e.light_x}) {
      EXPECT_GE(v, 0);
      EXPECT_LE(v, 8);
    }
  }
  const planner::scenarios::LightDarkModel model(env.scene());
  planner::pomdp::State s;
  s.x[0] = 0.2;
  s.x[1] = 4;
  const planner::Move west = planner::make_move(0, -1);
  planner::Rng step_rng(1);
  EXPECT_NEAR(model.step(s, std::span(&west, 1), step_rng).next.x[0], -0.3, 1e-12)
      << "a move past the draw box's edge goes through";
  s.x[0] = w.scene().bounds.lo.x() + 0.2;
  EXPECT_NEAR(model.step(s, std::span(&west, 1), step_rng).next.x[0], s.x[0], 1e-12)
      << "the bounds stop it";
}

TEST(Random3dWorlds, GoalIsReachableAndFarFromTheCentreSpawn) {
  const int expected[4][2] = {{100, 15}, {200, 10}, {300, 10}, {400, 5}};
  for (int k = 1; k <= 4; ++k) {
    const World w = World::load(testing::world_path("random3d_" + std::to_string(k)));
    const planner::Scene& s = w.scene();
    EXPECT_EQ(s.obstacle_count(), std::size_t(expected[k - 1][0] + 5));  // + floor and 4 walls
    EXPECT_EQ(s.regions_of(RegionKind::Danger).size(), std::size_t(expected[k - 1][1]));
    const auto spawns = s.regions_of(RegionKind::Spawn);
    ASSERT_EQ(spawns.size(), 1u);
    EXPECT_TRUE(spawns[0]->center.isApprox(Eigen::Vector3d(25, 25, 3)));
    const double moves = moves_to_goal(w, spawns[0]->center);
    EXPECT_TRUE(std::isfinite(moves)) << "random3d_" << k << ": a valid path must exist";
    EXPECT_GE(moves * s.params.step_size, 40) << "random3d_" << k;
  }
}

}  // namespace
}  // namespace ropras3::sim::world

namespace ropras3::sim::world {
namespace {

TEST(WorldHandles, DroneTeamAndTargetIds) {
  const World w = World::load(testing::world_path("dronetag"));
  const mjModel* m = w.model();
  ASSERT_EQ(w.robots().size(), 4u);
  for (int k = 0; k < 4; ++k) {
    const RobotHandle& r = w.robots()[std::size_t(k)];
    EXPECT_EQ(r.name, "drone" + std::to_string(k));
    EXPECT_EQ(r.dims(), 3);
    for (int a = 0; a < 3; ++a) {
      const std::string joint = r.name + "_" + "xyz"[a];
      EXPECT_EQ(r.joint[std::size_t(a)], mj_name2id(m, mjOBJ_JOINT, joint.c_str()));
      EXPECT_EQ(r.actuator[std::size_t(a)], mj_name2id(m, mjOBJ_ACTUATOR, joint.c_str()));
      EXPECT_EQ(r.qpos_adr[std::size_t(a)], m->jnt_qposadr[r.joint[std::size_t(a)]]);
    }
    ASSERT_EQ(r.geoms.size(), 1u);
    EXPECT_EQ(w.robot_of_geom(r.geoms[0]), k);
    EXPECT_FALSE(w.is_obstacle_geom(r.geoms[0]));
  }
  EXPECT_EQ(w.target_body(), mj_name2id(m, mjOBJ_BODY, "target"));
  EXPECT_GE(w.target_mocap(), 0);
  EXPECT_EQ(w.scene().robot.count, 4);
  EXPECT_TRUE(w.is_obstacle_geom(mj_name2id(m, mjOBJ_GEOM, "floor")));
}

TEST(WorldHandles, RegionSitesFollowSceneOrder) {
  const World w = World::load(testing::world_path("maze2d"));
  for (std::size_t i = 0; i < w.scene().regions.size(); ++i)
    EXPECT_EQ(mj_id2name(w.model(), mjOBJ_SITE, w.region_site(i)), w.scene().regions[i].name);
  EXPECT_EQ(w.robots().front().dims(), 2);
  EXPECT_EQ(w.target_body(), -1);
}

}  // namespace
}  // namespace ropras3::sim::world
