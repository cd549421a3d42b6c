// The planner-fidelity fixes (issue #12), one test per defect: each fails on the code before
// its fix and passes after it. The scenes are the small hand-made ones of scene_builder.h.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <span>
#include <vector>

#include "planner/agent/kit.h"
#include "planner/agent/motion_adapter.h"
#include "planner/heuristics/value.h"
#include "planner/pomdp/rules.h"
#include "planner/scenarios/dronetag_model.h"
#include "planner/scenarios/dronetag_values.h"
#include "planner/scenarios/navigation_model.h"
#include "planner/solvers/lattice_planner.h"
#include "planner/solvers/macro_sampler.h"
#include "planner/solvers/rop.h"
#include "tests/planner/scene_builder.h"

namespace ropras3::planner {
namespace {

using testing::at;

bool rules_in_goal(const Scene& scene, const Eigen::Vector3d& p) {
  return pomdp::rules::in_any(scene.regions_of(RegionKind::Goal), p, true);
}

// The share of the most common key among n keys.
double modal_share(const std::vector<pomdp::ObsKey>& keys) {
  std::map<pomdp::ObsKey, int> count;
  int best = 0;
  for (pomdp::ObsKey k : keys) best = std::max(best, ++count[k]);
  return double(best) / double(keys.size());
}

// 1. Readings of one lattice point share one tree branch. Maze2D's lattice points are at
// k + 0.5; rounding readings on the absolute grid put every such point on a cell boundary, so
// sigma-0.1 noise split one place into four keys of about 25 % each.
TEST(PlannerFidelity, ReadingsOfOneLatticePointShareOneKey) {
  Scene scene = testing::small_maze();
  for (Region& r : scene.regions)
    if (r.kind == RegionKind::Spawn) r.center += Eigen::Vector3d(0.5, 0.5, 0);  // k + 0.5 lattice
  scene.params.obs_noise = 0.1;
  const scenarios::NavigationModel m(scene, testing::box_free_space(scene));
  Rng rng(1);
  std::vector<pomdp::ObsKey> keys;
  const pomdp::State s = at(8.5, 15.5);  // a lattice point inside the landmark
  for (int i = 0; i < 2000; ++i) {
    const pomdp::Observation o = m.observe(s, rng);
    ASSERT_TRUE(o.reading);
    keys.push_back(m.key(o));
  }
  EXPECT_GE(modal_share(keys), 0.99);
}

// 1 (Drone Tag). The default resolution groups readings: at least four reading deviations
// (sigma 0.5: 2 m cells), so a fixed target's readings mostly share a key. With the old 0.5 m
// cells (the step) only about 6 % did.
TEST(PlannerFidelity, DroneTagReadingsOfOneTargetMostlyShareOneKey) {
  const Scene scene = testing::drone_arena();
  const scenarios::DroneTagModel m(scene, testing::box_free_space(scene, 0.1));
  EXPECT_DOUBLE_EQ(m.obs_resolution(), 2.0);
  Rng rng(2);
  pomdp::State s = m.sample_initial(rng);
  m.set_target_position(s, {16, 16, 2});    // a cell centre of the 2 m grid
  m.set_robot_position(s, 0, {14, 16, 2});  // senses it; the others are far
  m.set_robot_position(s, 1, {4, 4, 2});
  m.set_robot_position(s, 2, {4, 26, 2});
  m.set_robot_position(s, 3, {26, 4, 2});
  std::vector<pomdp::ObsKey> keys;
  for (int i = 0; i < 2000; ++i) {
    const pomdp::Step st = m.arrive(s, rng);
    ASSERT_TRUE(st.obs.reading);
    keys.push_back(m.key(st.obs));
  }
  EXPECT_GE(modal_share(keys), 0.8);
}

// 2. A belief split over the two spawns is uncertain. The normalised histogram entropy called
// it 0.1 (one bit against log of the particle count), so the entropy heuristic sent about nine
// proposals in ten to the goal from a belief that does not know which way the goal is.
TEST(PlannerFidelity, TwoSpawnBeliefIsUncertainAndProposesLandmarks) {
  const Scene scene = testing::small_maze();
  const pomdp::FreeSpace free = testing::box_free_space(scene);
  agent::KitOptions o;
  o.heuristic = "entropy";
  const agent::PlannerKit kit(scene, free, solvers::lattice_plan_fn(scene, free), o);
  Rng rng(3);
  const pomdp::ParticleBelief belief = kit.initial_belief(1000, rng);
  const pomdp::Model& m = kit.model();
  const double u = kit.context().uncertainty(m, belief.particles(), belief.weights());
  EXPECT_GE(u, 0.9);
  // The same measure calls a localised belief certain, and a slightly smeared one less than
  // fully unsure.
  EXPECT_DOUBLE_EQ(kit.context().uncertainty(m, std::vector<pomdp::State>(100, at(5, 5))), 0.0);
  std::vector<pomdp::State> smear;
  for (int i = 0; i < 100; ++i) smear.push_back(at(5 + i % 3 - 1, 5));
  EXPECT_LT(kit.context().uncertainty(m, smear), 0.5);
  // Proposals from the two-spawn belief: landmarks, not the goal.
  const auto& targets = *kit.context().targets;
  int goal = 0;
  std::vector<Eigen::Vector3d> t;
  for (int i = 0; i < 1000; ++i) {
    targets.sample(belief.sample(rng), u, rng, t);
    goal += rules_in_goal(scene, t[0]);
  }
  EXPECT_LT(goal, 100);
}

// 3a. From inside the keep-out band beside a danger zone the reference policy still plans:
// the SBMP plans on the keep-out scene, where such a start is in collision, so RRT-Connect
// refused it and the macro action became one random move.
TEST(PlannerFidelity, SbmpPlansFromTheKeepOutBand) {
  const Scene scene = testing::small_maze();
  const agent::MotionWiring w = agent::wire_motion(scene);
  const Eigen::Vector3d band(15, 8, 0.5);  // 0.4 m east of the danger zone, not in it
  ASSERT_FALSE(pomdp::rules::in_any(scene.regions_of(RegionKind::Danger), band, true));
  ASSERT_TRUE(w.free.valid(band));
  ASSERT_FALSE(w.reference->valid(band));
  Rng rng(4);
  const solvers::SbmpResult r = w.sbmp(band, {18, 18, 0.5}, rng, 40, {});
  ASSERT_TRUE(r.solved);
  ASSERT_GT(r.action.steps(), 0);
  EXPECT_EQ(r.action.at(0), Move(0)) << "the shortest way out of the band is one step east";
  // Every move is valid and none enters the danger zone.
  Eigen::Vector3d p = band;
  for (Move mv : r.action.moves) {
    const Eigen::Vector3d q = p + move_delta(mv, 1.0);
    ASSERT_TRUE(w.free.step_valid(p, q));
    EXPECT_FALSE(pomdp::rules::in_any(scene.regions_of(RegionKind::Danger), q, true));
    p = q;
  }
}

// 3b. Band cells have their distance to the goal (out of the band, then the keep-out route)
// instead of "unreachable", so a particle beside a danger zone is valued as near the goal as
// it is, not at the horizon's step costs.
TEST(PlannerFidelity, KeepOutBandCellsHaveADistanceAndAValue) {
  const Scene scene = testing::small_maze();
  const pomdp::FreeSpace free = testing::box_free_space(scene);
  const agent::PlannerKit kit(scene, free, solvers::lattice_plan_fn(scene, free));
  const auto* field = kit.distance_field();
  ASSERT_NE(field, nullptr);
  const double outside = field->moves_to_goal({16, 8, 0.5});
  const double band = field->moves_to_goal({15, 8, 0.5});
  ASSERT_TRUE(std::isfinite(outside));
  EXPECT_DOUBLE_EQ(band, outside + 1);
  Rng rng(5);
  EXPECT_GT(kit.context().value->value(at(15, 8), rng), 0);
  // Inside the danger zone itself the field still has no route.
  EXPECT_FALSE(std::isfinite(field->moves_to_goal({13, 8, 0.5})));
}

// 4. A particle already at its target is a solved SBMP query with no moves, not a reference
// policy failure (it inflated Light-Dark's failure figure to 16 %).
TEST(PlannerFidelity, StartAtTheTargetIsSolvedNotAFailure) {
  const Scene scene = testing::small_maze();
  const agent::MotionWiring w = agent::wire_motion(scene);
  Rng rng(6);
  const solvers::SbmpResult r = w.sbmp({16, 16, 0.5}, {16, 16, 0.5}, rng, 10, {});
  EXPECT_TRUE(r.solved);
  EXPECT_EQ(r.action.steps(), 0);
  // Through the macro sampler: a target at the particle's own cell costs no failure.
  const pomdp::FreeSpace free = testing::box_free_space(scene);
  const agent::PlannerKit kit(scene, free, w.sbmp);
  solvers::PlanStats stats;
  const solvers::MacroSampler sampler(
      kit.model(), *kit.context().targets,
      [&](const Eigen::Vector3d& s, const Eigen::Vector3d&, Rng& g, int k, const Deadline& d) {
        return w.sbmp(s, s, g, k, d);
      },
      10);
  const MacroAction a = sampler.sample(at(16, 16), 0.0, rng, stats, {});
  EXPECT_EQ(a.steps(), 1);  // one random move: there is no "stay"
  EXPECT_EQ(stats.sbmp_calls, 1);
  EXPECT_EQ(stats.sbmp_failures, 0);
}

// The small maze without slips (the push tests are about the walls, not the slips), wired as
// episodes wire it.
Scene slip_free_maze() {
  Scene scene = testing::small_maze();
  scene.params.slip_prob = 0;
  return scene;
}
struct WallMaze {
  const Scene scene = slip_free_maze();
  const agent::MotionWiring w = agent::wire_motion(scene);
  const pomdp::FreeSpace free = testing::box_free_space(scene);
  const agent::PlannerKit kit{scene, free, w.sbmp};
};

// Contact moves (SolverOptions::contact_macro_prob): a proposal that repeats one cardinal move
// for the whole macro action, which ends every particle that has a wall that near against it,
// so a belief spread along the wall's normal comes out of it at one cell.
TEST(PlannerFidelity, ContactMovesPushEveryParticleAgainstTheWall) {
  const WallMaze maze;
  const agent::PlannerKit& kit = maze.kit;
  solvers::PlanStats stats;
  const solvers::MacroSampler sampler(kit.model(), *kit.context().targets, maze.w.sbmp, 10, 1.0);
  Rng rng(11);
  const Move east = make_move(0, +1);
  std::map<int, int> directions;
  MacroAction push_east;
  for (int k = 0; k < 40; ++k) {
    const MacroAction a = sampler.sample(at(4, 3), 0.0, rng, stats, {});
    ASSERT_EQ(a.steps(), 10);
    for (const Move m : a.moves) ASSERT_EQ(m, a.moves.front());
    ++directions[int(a.moves.front())];
    if (a.moves.front() == east) push_east = a;
  }
  EXPECT_EQ(directions.size(), 4u);  // every cardinal move is proposed
  EXPECT_EQ(stats.sbmp_calls, 0);    // and none of them asks the SBMP
  // The wall's west face is at x 9.5: particles 1-7 cells from it all end in its cell row's
  // last cell, x 9.
  for (const double x : {2.0, 4.0, 6.0, 8.0}) {
    const pomdp::MacroStep r = kit.model().step_macro(at(x, 3), push_east, rng);
    EXPECT_DOUBLE_EQ(kit.model().robot_position(r.next, 0).x(), 9.0) << "from x " << x;
  }
  // Off (the default), no proposal is a contact move.
  const solvers::MacroSampler plain(kit.model(), *kit.context().targets, maze.w.sbmp, 10);
  for (int k = 0; k < 10; ++k) plain.sample(at(4, 3), 0.0, rng, stats, {});
  EXPECT_EQ(stats.sbmp_calls, 10);
}

// Aimed pushes (SolverOptions::aimed_push_prob): the push is chosen from the node's particles,
// not drawn blindly. A belief spread along x in front of the wall's west face (x 9.5) is pushed
// east for as many steps as its farthest particle needs, and comes out of it in one cell; a
// belief already in one cell, or too few particles to say, gives none.
std::vector<pomdp::State> row_of_particles(double x0, double x1, double y) {
  std::vector<pomdp::State> ps;
  for (int i = 0; i < 32; ++i) ps.push_back(at(x0 + double(i % int(x1 - x0 + 1)), y));
  return ps;
}

TEST(PlannerFidelity, AimedPushStopsTheBeliefAgainstOneWall) {
  const WallMaze maze;
  const agent::PlannerKit& kit = maze.kit;
  const solvers::MacroSampler sampler(kit.model(), *kit.context().targets, maze.w.sbmp, 10);
  Rng rng(12);
  const std::vector<pomdp::State> spread = row_of_particles(2, 8, 3);  // x 2..8 at y 3
  const std::optional<MacroAction> push = sampler.aimed_push(spread, rng);
  ASSERT_TRUE(push.has_value());
  // East: 7 steps bring the westernmost (x 2) to x 9; west would need 8 to the edge.
  EXPECT_EQ(push->steps(), 7);
  for (const Move m : push->moves) EXPECT_EQ(m, make_move(0, +1));
  for (const pomdp::State& s : spread) {
    const pomdp::MacroStep r = kit.model().step_macro(s, *push, rng);
    EXPECT_DOUBLE_EQ(kit.model().robot_position(r.next, 0).x(), 9.0);
  }
  // Already in one cell: nothing to narrow.
  EXPECT_FALSE(sampler.aimed_push(std::vector<pomdp::State>(32, at(4, 3)), rng).has_value());
  // Too few particles to tell a spread from a handful of draws.
  EXPECT_FALSE(sampler.aimed_push(std::span(spread).first(8), rng).has_value());
}

// A push is never one that runs part of the belief into a danger zone: spread along y above the
// danger zone (x 11.4-14.6, y 5.4-10.6), the belief is pushed north, to the world's edge, not
// south, where the particles that entered the zone would stop counting and the rest would
// look narrower sooner.
TEST(PlannerFidelity, AimedPushNeverRunsParticlesIntoDanger) {
  const WallMaze maze;
  const agent::PlannerKit& kit = maze.kit;
  const solvers::MacroSampler sampler(kit.model(), *kit.context().targets, maze.w.sbmp, 10);
  Rng rng(13);
  std::vector<pomdp::State> column;
  for (int i = 0; i < 32; ++i) column.push_back(at(13, 11 + i % 7));  // y 11..17 at x 13
  const std::optional<MacroAction> push = sampler.aimed_push(column, rng);
  ASSERT_TRUE(push.has_value());
  for (const Move m : push->moves) EXPECT_EQ(m, make_move(1, +1));
}

// In the tree: with every proposal an aimed push where one exists, ROP-RaS3's root holds the
// push, and off (the default) it holds none.
TEST(PlannerFidelity, AimedPushesAreProposedAtTheRoot) {
  Scene scene = testing::small_maze();
  scene.params.slip_prob = 0;
  const pomdp::FreeSpace free = testing::box_free_space(scene);
  const agent::PlannerKit kit(scene, free, solvers::lattice_plan_fn(scene, free));
  const pomdp::ParticleBelief belief(row_of_particles(2, 8, 3));
  auto is_push_east = [](const MacroAction& a) {
    return a.steps() == 7 && std::all_of(a.moves.begin(), a.moves.end(),
                                         [](Move m) { return m == make_move(0, +1); });
  };
  for (const double prob : {0.0, 1.0}) {
    solvers::SolverOptions o = kit.default_options();
    o.aimed_push_prob = prob;
    auto solver = kit.make_solver("rop", o);
    solver->plan(belief, solvers::Budget::sims(200), 3);
    const auto& tree = dynamic_cast<const solvers::RefSolver&>(*solver).tree();
    int pushes = 0;
    for (int a : tree.history(0).actions) pushes += is_push_east(tree.action(a).action);
    EXPECT_EQ(pushes, prob > 0 ? 1 : 0) << "aimed_push_prob " << prob;
  }
}

// 5. Algorithm 2 as written: without widening every visit samples the reference policy
// afresh, so each simulation makes one SBMP call per macro level it passes.
TEST(PlannerFidelity, WithoutWideningEveryVisitSamplesTheReferencePolicy) {
  const Scene scene = testing::small_maze();
  const pomdp::FreeSpace free = testing::box_free_space(scene);
  agent::KitOptions ko;
  ko.heuristic = "uniform";
  const agent::PlannerKit kit(scene, free, solvers::lattice_plan_fn(scene, free), ko);
  Rng rng(7);
  const pomdp::ParticleBelief belief = kit.initial_belief(300, rng);
  solvers::SolverOptions o = kit.default_options();
  o.depth = 1;  // root and one level below it sample macro actions, then leaves
  o.widening = false;
  const auto plain = kit.make_solver("rop", o)->plan(belief, solvers::Budget::sims(200), 8);
  EXPECT_GE(plain.stats.sbmp_calls, 2 * 200 - 20);  // a few simulations end terminal early
  EXPECT_GT(plain.stats.root_actions, int(std::ceil(6 * std::pow(200.0, 0.05))));
  o.widening = true;
  const auto widened = kit.make_solver("rop", o)->plan(belief, solvers::Budget::sims(200), 8);
  EXPECT_LT(widened.stats.sbmp_calls, plain.stats.sbmp_calls / 2);
  EXPECT_LE(widened.stats.root_actions, int(std::ceil(6 * std::pow(200.0, 0.05))));
}

// 6. Drone Tag's leaf value knows the target's rules: it flees from the nearest drone as fast
// as a drone flies and teleports through the boundary. A drone waiting where the target will
// come out is worth a capture; the same drone behind the chaser is not. The stationary-target
// estimate it replaced cannot tell the two apart.
TEST(PlannerFidelity, DroneTagLeafValueSeesTheTargetFleeAndTeleport) {
  const Scene scene = testing::drone_arena();
  const scenarios::DroneTagModel m(scene, testing::box_free_space(scene, 0.1));
  Rng rng(9);
  pomdp::State s = m.sample_initial(rng);
  m.set_target_position(s, {28, 15, 2});
  m.set_robot_position(s, 0, {25.5, 15, 2});  // the chaser, 2.5 m west: the target flees east
  m.set_robot_position(s, 2, {5, 4, 2});
  m.set_robot_position(s, 3, {5, 26, 2});
  pomdp::State waiting = s, behind = s;
  m.set_robot_position(waiting, 1, {1.5, 15, 2});  // where the target comes out
  m.set_robot_position(behind, 1, {21, 15, 2});
  const scenarios::PursuitValue pursuit(m);
  const scenarios::CaptureValue stationary(m);
  // The target is 2 m from the east edge: 5 steps of flight take it through to x = 0.5.
  EXPECT_DOUBLE_EQ(pursuit.steps_to_capture(waiting), 5);
  EXPECT_GT(pursuit.steps_to_capture(behind), 15);
  Rng r1(10), r2(10);
  const double v_wait = pursuit.value(waiting, r1), v_behind = pursuit.value(behind, r2);
  EXPECT_GT(v_wait, v_behind + 50);
  EXPECT_DOUBLE_EQ(stationary.value(waiting, r1), stationary.value(behind, r2));
  // And it is the leaf value Drone Tag plans with.
  const pomdp::FreeSpace free = testing::box_free_space(scene, 0.1);
  const agent::PlannerKit kit(scene, free, solvers::lattice_plan_fn(scene, free));
  EXPECT_GT(kit.context().value->value(waiting, r1), kit.context().value->value(behind, r2) + 50);
}

// 7. R-POMCP builds its root macro actions from the belief's particles and tells the sampling
// heuristic the belief's uncertainty, as ROP-RaS3 does. It used one particle for every root
// macro action and a fixed entropy of 0.5 (half the proposals to the goal).
TEST(PlannerFidelity, RpomcpRootUsesTheBeliefsParticlesAndUncertainty) {
  const Scene scene = testing::small_maze();
  const pomdp::FreeSpace free = testing::box_free_space(scene);
  const solvers::PlanFn lattice = solvers::lattice_plan_fn(scene, free);
  std::vector<Eigen::Vector3d> starts, goals;
  const solvers::PlanFn recording = [&](const Eigen::Vector3d& s, const Eigen::Vector3d& g,
                                        Rng& rng, int k, const Deadline& d) {
    starts.push_back(s);
    goals.push_back(g);
    return lattice(s, g, rng, k, d);
  };
  agent::KitOptions ko;
  ko.heuristic = "entropy";
  const agent::PlannerKit kit(scene, free, recording, ko);
  Rng rng(11);
  const pomdp::ParticleBelief belief = kit.initial_belief(400, rng);  // two spawns, y 3 and 12
  solvers::SolverOptions o = kit.default_options();
  o.rpomcp_actions = 8;
  kit.make_solver("rpomcp", o)->plan(belief, solvers::Budget::sims(1), 12);
  ASSERT_GE(starts.size(), 8u);
  int south = 0, north = 0;
  for (std::size_t i = 0; i < 8; ++i) (starts[i].y() < 7 ? south : north) += 1;
  EXPECT_GT(south, 0);
  EXPECT_GT(north, 0);
  // The belief is split (uncertainty 1): every root proposal heads for a landmark.
  for (std::size_t i = 0; i < 8; ++i) EXPECT_FALSE(rules_in_goal(scene, goals[i])) << i;
}

}  // namespace
}  // namespace ropras3::planner
