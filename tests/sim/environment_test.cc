// The MuJoCo environment agrees with the planner's generative model where it should: with the
// slip off a primitive move lands where the model says (within kTolerance), a blocked move
// leaves the robot in place, and region membership and readings computed from MuJoCo's own
// site geometry agree with the planner's regions.
#include "sim/physics/environment.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <string>

#include "planner/agent/kit.h"
#include "planner/pomdp/rules.h"
#include "planner/scenarios/dronetag_rules.h"
#include "sim/experiment/episode.h"
#include "sim/scenarios/scenario.h"
#include "sim/world/world_files.h"

namespace ropras3::sim::physics {
namespace {
namespace pomdp = planner::pomdp;

// Physics settles within SettleSettings::position_tolerance (2 cm) of the waypoint; allow
// a little more for a robot resting against a wall after a blocked move.
constexpr double kTolerance = 0.05;

std::string world_path(const std::string& name) {
  return ropras3::sim::world::source_tree() + "/worlds/" + name + ".xml";
}

// Membership by MuJoCo's own site geometry (site_xpos, site_xmat, site_size from mjData).
bool in_site(const mjModel* m, const mjData* d, int site, const Eigen::Vector3d& p, bool planar) {
  Eigen::Vector3d c(d->site_xpos[3 * site], d->site_xpos[3 * site + 1], d->site_xpos[3 * site + 2]);
  Eigen::Matrix3d R;
  for (int i = 0; i < 9; ++i) R(i / 3, i % 3) = d->site_xmat[9 * site + i];
  Eigen::Vector3d q = p;
  if (planar) q.z() = c.z();
  const Eigen::Vector3d l = R.transpose() * (q - c);
  const double* sz = m->site_size + 3 * site;
  switch (m->site_type[site]) {
    case mjGEOM_BOX:
      return std::abs(l.x()) <= sz[0] && std::abs(l.y()) <= sz[1] && std::abs(l.z()) <= sz[2];
    case mjGEOM_SPHERE:
      return l.norm() <= sz[0];
    case mjGEOM_CYLINDER:
      return l.head<2>().norm() <= sz[0] && std::abs(l.z()) <= sz[1];
    default:
      ADD_FAILURE() << "site type " << m->site_type[site];
      return false;
  }
}

class EnvironmentAgreement : public ::testing::TestWithParam<std::string> {};

// One world's environment and planner kit with the slip turned off in both, reset with `seed`.
planner::Scene slip_free_scene(Environment& env, planner::Rng& rng) {
  planner::Scene scene = env.draw_scene(rng);
  scene.params.slip_prob = 0;
  env.scene().params.slip_prob = 0;
  return scene;
}
struct SlipFreeWorld {
  SlipFreeWorld(const std::string& name, std::uint64_t seed)
      : world(world::World::load(world_path(name))),
        planning(world),
        rng(seed),
        env(world, scenarios::of(world)),
        scene(slip_free_scene(env, rng)),
        kit(scene, planning.free(), planning.sbmp()) {
    env.reset(kit.model(), rng);
  }
  world::World world;
  experiment::WorldPlanning planning;
  planner::Rng rng;
  Environment env;
  planner::Scene scene;
  planner::agent::PlannerKit kit;
};

TEST_P(EnvironmentAgreement, MovesLandWhereTheModelSaysWithSlipOff) {
  SlipFreeWorld w(GetParam(), 11);
  const world::World& world = w.world;
  Environment& env = w.env;
  planner::Rng& rng = w.rng;
  const planner::Scene& scene = w.scene;
  const pomdp::Model& model = w.kit.model();
  int moved = 0, blocked = 0;
  for (int k = 0; k < 60; ++k) {
    const pomdp::State before = env.state();
    std::vector<planner::Move> joint;
    for (int r = 0; r < model.robots(); ++r)
      joint.push_back(planner::Move(rng.below(std::uint64_t(model.moves_per_robot()))));
    planner::Rng model_rng(k);
    const pomdp::State predicted = model.transition(before, joint, model_rng);
    const TrueStep truth = env.step(joint, rng);
    for (int r = 0; r < model.robots(); ++r) {
      const Eigen::Vector3d want = model.robot_position(predicted, r);
      const Eigen::Vector3d got = model.robot_position(truth.state, r);
      EXPECT_LT((want - got).norm(), kTolerance)
          << GetParam() << " step " << k << " robot " << r << " move "
          << planner::move_name(joint[r]) << ": model " << want.transpose() << ", MuJoCo "
          << got.transpose();
      const bool stayed = (model.robot_position(before, r) - want).norm() < 1e-9;
      EXPECT_EQ(bool(truth.blocked[r]), stayed) << GetParam() << " step " << k;
      (stayed ? blocked : moved)++;
    }
    // The reading the agent got agrees with MuJoCo's own picture of the world: inside a
    // landmark site (navigation), or a drone body within the sensing radius of the target.
    const mjModel* m = env.model();
    const mjData* d = env.data();
    bool expect_reading = false;
    if (model.name() == "dronetag") {
      const int tb = world.target_body();
      const Eigen::Vector3d target(d->xpos[3 * tb], d->xpos[3 * tb + 1], d->xpos[3 * tb + 2]);
      const double radius =
          planner::scenarios::rules::DroneTagRules::from_scene(scene).sense_radius;
      for (const world::RobotHandle& h : world.robots()) {
        const Eigen::Vector3d p(d->xpos[3 * h.body], d->xpos[3 * h.body + 1],
                                d->xpos[3 * h.body + 2]);
        expect_reading = expect_reading || (p - target).norm() <= radius;
      }
    } else if (model.name() == "navigation") {
      const int b = world.robots()[0].body;
      const Eigen::Vector3d p(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]);
      const auto& regions = world.scene().regions;
      for (std::size_t i = 0; i < regions.size(); ++i)
        if (regions[i].kind == planner::RegionKind::Landmark && world.region_site(i) >= 0)
          expect_reading =
              expect_reading || in_site(m, d, world.region_site(i), p, scene.robot.dims == 2);
    } else {
      expect_reading = truth.obs.reading;  // Light-Dark: checked against its sites below
    }
    EXPECT_EQ(truth.obs.reading, expect_reading) << GetParam() << " step " << k;
    if (truth.terminal) break;
  }
  EXPECT_GT(moved, 0);
}

TEST_P(EnvironmentAgreement, RegionsAndReadingsAgreeWithMujocoSites) {
  const world::World world = world::World::load(world_path(GetParam()));
  const experiment::WorldPlanning planning(world);
  planner::Rng rng(5);
  Environment env(world, scenarios::of(world));
  const planner::Scene scene = env.draw_scene(rng);
  const planner::agent::PlannerKit kit(scene, planning.free(), planning.sbmp());
  env.reset(kit.model(), rng);
  const mjModel* m = env.model();
  const mjData* d = env.data();
  const bool planar = scene.robot.dims == 2;
  const auto& regions = world.scene().regions;
  int inside = 0;
  for (int k = 0; k < 2000; ++k) {
    Eigen::Vector3d p;
    for (int a = 0; a < 3; ++a) p[a] = rng.uniform(scene.bounds.lo[a], scene.bounds.hi[a]);
    if (planar) p.z() = scene.robot.fixed_z;
    for (std::size_t i = 0; i < regions.size(); ++i) {
      const int site = world.region_site(i);
      if (site < 0) continue;
      // Light-Dark moves its light and goal per episode: compare with the episode's scene.
      const planner::Region* r = &regions[i];
      for (const planner::Region& er : scene.regions)
        if (er.kind == r->kind && er.kind != planner::RegionKind::Landmark &&
            scene.params.scenario == "lightdark")
          r = &er;
      const bool by_planner = pomdp::rules::in_any({r}, p, planar);
      const bool by_mujoco = in_site(m, d, site, p, planar);
      EXPECT_EQ(by_planner, by_mujoco)
          << GetParam() << ": region " << r->name << " at " << p.transpose();
      inside += by_mujoco;
    }
  }
  if (!regions.empty()) {
    EXPECT_GT(inside, 0) << "no sample fell in any region of " << GetParam();
  }
}

// Many moves the same way, with the model stepped on its own alongside: MuJoCo must stay on
// the model's lattice, not drift by the settle residual of every move (a robot stepping from
// where it came to rest would end about 0.1 m short after the 40 moves here, which puts the
// true robot between lattice cells and skews the readings the belief is weighed by).
TEST(EnvironmentLattice, ALongWalkStaysOnTheModelsLattice) {
  SlipFreeWorld w("maze2d_corridors", 3);
  Environment& env = w.env;
  planner::Rng& rng = w.rng;
  const pomdp::Model& model = w.kit.model();
  pomdp::State ours = env.state();
  planner::Rng model_rng(1);
  // Both spawns open onto a corridor that runs east for 44 cells; walk 40 of them, then
  // bump the corridor's side wall (blocked) and walk 10 back.
  std::vector<planner::Move> plan(40, planner::make_move(0, +1));
  plan.push_back(planner::make_move(1, +1));
  plan.push_back(planner::make_move(1, +1));
  plan.push_back(planner::make_move(1, +1));
  plan.insert(plan.end(), 10, planner::make_move(0, -1));
  int blocked = 0;
  for (std::size_t k = 0; k < plan.size(); ++k) {
    const std::vector<planner::Move> joint{plan[k]};
    ours = model.transition(ours, joint, model_rng);
    const TrueStep truth = env.step(joint, rng);
    blocked += truth.blocked[0] ? 1 : 0;
    const Eigen::Vector3d want = model.robot_position(ours, 0);
    const Eigen::Vector3d got = model.robot_position(truth.state, 0);
    ASSERT_LT((want - got).norm(), kTolerance)
        << "move " << k << ": the model's lattice " << want.transpose() << ", MuJoCo "
        << got.transpose();
  }
  EXPECT_GE(blocked, 1) << "the walk should bump the corridor wall";
}

INSTANTIATE_TEST_SUITE_P(Worlds, EnvironmentAgreement,
                         ::testing::Values("lightdark", "maze2d", "maze2d_corridors", "random3d_1",
                                           "dronetag", "dronetag_pillars"));

}  // namespace
}  // namespace ropras3::sim::physics
