// Each baseline's defining behaviour on a small problem whose right answer is known: POMCP's
// UCB1 selection and its leaf value, Ref-Basic's uniform primitive reference at its own depth,
// R-POMCP's macro actions built from the node's particles with the node's uncertainty, and
// B-VAMP's one SBMP plan from one particle of the belief.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <vector>

#include "planner/agent/kit.h"
#include "planner/pomdp/rules.h"
#include "planner/solvers/lattice_planner.h"
#include "planner/solvers/rop.h"
#include "tests/planner/scene_builder.h"
#include "toy_problems.h"

namespace ropras3::planner::solvers {
namespace {

using testing::Bandit;
using testing::BanditLeaf;
using testing::SbmpQuery;

using testing::at;

bool in_kind(const Scene& scene, RegionKind kind, const Eigen::Vector3d& p) {
  return pomdp::rules::in_any(scene.regions_of(kind), p, true);
}

// ---- POMCP ----------------------------------------------------------------------------------

// Four arms of known, deterministic rewards that end the episode: POMCP tries each once (in
// turn, from a random one) and then follows UCB1, argmax q + c sqrt(ln N / n), exactly.
TEST(Pomcp, TriesEveryActionOnceThenFollowsUcb1) {
  const std::vector<double> reward{1.0, 0.6, 0.3, 0.0};
  std::vector<Move> log;
  const Scene scene = testing::bandit_scene();
  const Bandit model(scene, reward, /*terminal=*/true, &log);
  SolverContext c;
  c.model = &model;
  c.value = std::make_shared<BanditLeaf>(std::vector<double>(4, 0.0));
  SolverOptions o;
  o.ucb_c = 1.0;  // not the default |goal reward| / 4 = 200
  o.primitive_depth = 5;
  constexpr int kSims = 200;
  const Plan plan =
      make_solver("pomcp", c, o)
          ->plan(pomdp::ParticleBelief(std::vector<pomdp::State>(1)), Budget::sims(kSims), 3);
  ASSERT_EQ(log.size(), std::size_t(kSims)) << "one move from the start per simulation";
  // The first four simulations try the four moves in turn.
  for (int i = 0; i < 4; ++i) EXPECT_EQ(log[i], (log[0] + i) % 4) << "simulation " << i;
  // Then UCB1, ties to the move tried first.
  std::vector<int> n(4, 1);
  for (int t = 4; t < kSims; ++t) {
    int best = -1;
    double best_score = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < 4; ++i) {
      const int m = (log[0] + i) % 4;
      const double score = reward[m] + o.ucb_c * std::sqrt(std::log(double(t)) / double(n[m]));
      if (score > best_score) best_score = score, best = m;
    }
    ASSERT_EQ(int(log[t]), best) << "simulation " << t;
    ++n[best];
  }
  // The best arm is pulled most, the worst still now and then; the plan is the best arm.
  EXPECT_GT(n[0], n[1]);
  EXPECT_GT(n[1], n[2]);
  EXPECT_GT(n[2], n[3]);
  EXPECT_GE(n[3], 3);
  EXPECT_EQ(plan.action, (MacroAction{1, {0}}));
  EXPECT_DOUBLE_EQ(plan.stats.root_value, 1.0);
  EXPECT_EQ(plan.stats.root_actions, 4);
}

// A move that pays now but leads somewhere bad against one that pays nothing now and leads
// somewhere good: POMCP values a new node (and a node at its depth limit) by the leaf value in
// place of a rollout, so it picks the second, with Q = r + gamma V(s').
TEST(Pomcp, ValuesNewAndDepthLimitNodesByTheLeafValue) {
  const std::vector<double> reward{1, 0, 0, 0}, leaf{-10, 5, 2, 1};
  const Scene scene = testing::bandit_scene();
  const Bandit model(scene, reward, /*terminal=*/false);
  SolverContext c;
  c.model = &model;
  c.value = std::make_shared<BanditLeaf>(leaf);
  const pomdp::ParticleBelief belief(std::vector<pomdp::State>(1));
  const double gamma = scene.params.discount;
  SolverOptions o;
  o.ucb_c = 1.0;
  // Depth limit 0: every child is at the limit, so every return is r + gamma * leaf.
  o.primitive_depth = 0;
  const Plan limit = make_solver("pomcp", c, o)->plan(belief, Budget::sims(200), 4);
  EXPECT_EQ(limit.action, (MacroAction{1, {1}}));
  EXPECT_NEAR(limit.stats.root_value, 0 + gamma * 5, 1e-12);
  EXPECT_EQ(limit.stats.depth_reached, 1);
  // A deep limit and four simulations: each child is new when it is reached, and its leaf
  // value stands in for the rollout.
  o.primitive_depth = 5;
  const Plan fresh = make_solver("pomcp", c, o)->plan(belief, Budget::sims(4), 4);
  EXPECT_EQ(fresh.action, (MacroAction{1, {1}}));
  EXPECT_NEAR(fresh.stats.root_value, gamma * 5, 1e-12);
}

// ---- Ref-Basic ------------------------------------------------------------------------------

// Ref-Basic's reference is the uniform distribution over primitive moves: its root children are
// the single moves (no SBMP is asked), each visited about equally often, and its value is
// Algorithm 2's backup over them: V = log(sum_a N(a)/N exp(eta Q(a))) / eta, the chosen move
// the one of largest N(a) exp(eta Q(a)).
TEST(RefBasic, UniformPrimitiveReferenceAndItsBackup) {
  for (const int dims : {2, 3}) {
    const int moves = 2 * dims;
    std::vector<double> reward(moves, 0.0), leaf(moves, 1.0);
    reward[0] = 1;
    leaf[0] = -10;
    leaf[1] = 5;
    leaf[2] = 2;
    const Scene scene = testing::bandit_scene(dims);
    const Bandit model(scene, reward, /*terminal=*/false);
    std::vector<SbmpQuery> queries;
    SolverContext c;
    c.model = &model;
    c.value = std::make_shared<BanditLeaf>(leaf);
    c.sbmp = testing::recording([](const Eigen::Vector3d&, const Eigen::Vector3d&, Rng&, int,
                                   const Deadline&) { return SbmpResult{}; },
                                queries);
    SolverOptions o;
    o.primitive_depth = 0;
    o.depth = 7;  // ROP-RaS3's depth; Ref-Basic uses primitive_depth
    RefSolver solver(c, o, RefSolver::Reference::UniformPrimitive);
    EXPECT_EQ(solver.depth_limit(), 0);
    constexpr int kSims = 6000;
    const Plan plan =
        solver.plan(pomdp::ParticleBelief(std::vector<pomdp::State>(1)), Budget::sims(kSims), 5);
    EXPECT_TRUE(queries.empty());
    EXPECT_EQ(plan.stats.sbmp_calls, 0);
    EXPECT_EQ(plan.stats.depth_reached, 1);
    const RefTree& t = solver.tree();
    const auto& root = t.history(0);
    ASSERT_EQ(int(root.actions.size()), moves);
    std::set<Move> seen;
    double w = 0;
    for (int a : root.actions) {
      const MacroAction& ma = t.action(a).action;
      ASSERT_EQ(ma.steps(), 1);
      seen.insert(ma.at(0));
      // sd of a share is sqrt(p (1 - p) / N) < 0.0065: the tolerance is about 4.5 of them.
      EXPECT_NEAR(double(t.action(a).n) / kSims, 1.0 / moves, 0.03) << move_name(ma.at(0));
      EXPECT_NEAR(t.q(a), reward[ma.at(0)] + scene.params.discount * leaf[ma.at(0)], 1e-9);
      w += double(t.action(a).n) / double(root.n) * std::exp(o.eta * t.q(a));
    }
    EXPECT_EQ(int(seen.size()), moves);
    EXPECT_NEAR(root.V, std::log(w) / o.eta, 1e-9);
    EXPECT_DOUBLE_EQ(plan.stats.root_value, root.V);
    EXPECT_EQ(plan.action, (MacroAction{1, {1}})) << "dims " << dims;
  }
}

// Ref-Basic searches primitive_depth primitive levels (history nodes deeper are leaves), not
// ROP-RaS3's macro depth.
TEST(RefBasic, SearchesToItsPrimitiveDepth) {
  const Scene scene = testing::bandit_scene();
  const Bandit model(scene, {0, 0, 0, 0}, /*terminal=*/false);
  SolverContext c;
  c.model = &model;
  c.value = std::make_shared<BanditLeaf>(std::vector<double>{1, 2, 3, 4});
  SolverOptions o;
  o.depth = 1;
  o.primitive_depth = 3;
  const Plan plan =
      make_solver("refbasic", c, o)
          ->plan(pomdp::ParticleBelief(std::vector<pomdp::State>(1)), Budget::sims(300), 6);
  EXPECT_EQ(plan.stats.depth_reached, 4);
  EXPECT_EQ(plan.action.steps(), 1);
}

// ---- R-POMCP --------------------------------------------------------------------------------

struct Rpomcp {
  Scene scene = testing::small_maze();
  pomdp::FreeSpace free;
  std::vector<SbmpQuery> queries;
  std::unique_ptr<agent::PlannerKit> kit;
  explicit Rpomcp(const std::string& heuristic) {
    scene.params.slip_prob = 0;  // the replay below is then exact
    free = testing::box_free_space(scene);
    agent::KitOptions ko;
    ko.heuristic = heuristic;
    kit = std::make_unique<agent::PlannerKit>(
        scene, free, testing::recording(lattice_plan_fn(scene, free), queries), ko);
  }
  SolverOptions options() const {
    SolverOptions o = kit->default_options();
    o.rpomcp_actions = 4;
    o.depth = 3;
    o.max_macro_steps = 6;
    return o;
  }
};

// Below the root, a node's macro actions are planned from the particle that reached it: with
// no slip, every non-root SBMP query starts where an earlier macro action ended (and none from
// the belief's own position, which only the root plans from).
TEST(Rpomcp, NodesBuildTheirMacroActionsFromTheirOwnParticles) {
  Rpomcp f("uniform");
  const pomdp::Model& m = f.kit->model();
  const pomdp::State s0 = at(5, 16);
  const pomdp::ParticleBelief belief(std::vector<pomdp::State>(20, s0));
  const SolverOptions o = f.options();
  f.kit->make_solver("rpomcp", o)->plan(belief, Budget::sims(80), 7);
  ASSERT_GT(f.queries.size(), std::size_t(o.rpomcp_actions));
  std::vector<Eigen::Vector3d> ends;  // where each query's macro action ends
  Rng rng(0);
  for (const SbmpQuery& q : f.queries) {
    pomdp::State from = at(q.start.x(), q.start.y());
    if (q.result.solved && q.result.action.steps() > 0) {
      ends.push_back(m.robot_position(m.step_macro(from, q.result.action, rng).next, 0));
    } else {
      for (Move mv = 0; mv < 4; ++mv)  // the random primitive move that replaces it
        ends.push_back(m.robot_position(m.step_macro(from, {1, {mv}}, rng).next, 0));
    }
  }
  const Eigen::Vector3d p0 = m.robot_position(s0, 0);
  for (int i = 0; i < o.rpomcp_actions; ++i) EXPECT_EQ(f.queries[i].start, p0) << "root " << i;
  int deeper = 0;
  for (std::size_t i = o.rpomcp_actions; i < f.queries.size(); ++i) {
    const Eigen::Vector3d& start = f.queries[i].start;
    EXPECT_NE(start, p0) << "query " << i;
    bool reached = false;
    for (std::size_t j = 0; j < i && j < ends.size(); ++j) reached = reached || ends[j] == start;
    EXPECT_TRUE(reached) << "query " << i << " starts at (" << start.transpose()
                         << "), where no earlier macro action ended";
    ++deeper;
  }
  EXPECT_GE(deeper, 3 * o.rpomcp_actions);
}

// The sampling heuristic is told each node's uncertainty: the belief's at the root, and a new
// node (too few particles of its own) its parent's. A split belief (uncertainty 1) sends every
// proposal, at every depth, to a landmark; a known position (0) sends every one to the goal.
TEST(Rpomcp, EveryNodeProposesWithItsInheritedUncertainty) {
  {
    Rpomcp f("entropy");
    Rng rng(8);
    const pomdp::ParticleBelief split = f.kit->initial_belief(400, rng);
    ASSERT_EQ(f.kit->context().uncertainty(f.kit->model(), split.particles(), split.weights()),
              1.0);
    const SolverOptions o = f.options();
    f.kit->make_solver("rpomcp", o)->plan(split, Budget::sims(60), 9);
    ASSERT_GE(f.queries.size(), std::size_t(3 * o.rpomcp_actions));
    for (std::size_t i = 0; i < f.queries.size(); ++i)
      EXPECT_TRUE(in_kind(f.scene, RegionKind::Landmark, f.queries[i].goal)) << "query " << i;
  }
  {
    Rpomcp f("entropy");
    const pomdp::ParticleBelief known(std::vector<pomdp::State>(20, at(5, 16)));
    const SolverOptions o = f.options();
    f.kit->make_solver("rpomcp", o)->plan(known, Budget::sims(60), 9);
    ASSERT_GE(f.queries.size(), std::size_t(3 * o.rpomcp_actions));
    for (std::size_t i = 0; i < f.queries.size(); ++i)
      EXPECT_TRUE(in_kind(f.scene, RegionKind::Goal, f.queries[i].goal)) << "query " << i;
  }
}

// ---- B-VAMP ---------------------------------------------------------------------------------

// B-VAMP does not plan: one particle drawn from the belief by weight, one heuristic target,
// one SBMP query, and the macro action is the SBMP's path, whatever the budget.
TEST(Bvamp, OneSbmpPlanFromOneParticleDrawnByWeight) {
  const Scene scene = testing::small_maze();
  const pomdp::FreeSpace free = testing::box_free_space(scene);
  std::vector<SbmpQuery> queries;
  agent::KitOptions ko;
  ko.heuristic = "uniform";
  const agent::PlannerKit kit(scene, free,
                              testing::recording(lattice_plan_fn(scene, free), queries), ko);
  // Nine particles at A, one at B: A is drawn nine times in ten.
  const pomdp::State a = at(5, 16), b = at(15, 4);
  std::vector<pomdp::State> ps(9, a);
  ps.push_back(b);
  const pomdp::ParticleBelief belief(ps);
  SolverOptions o = kit.default_options();
  o.max_macro_steps = 7;
  auto solver = kit.make_solver("bvamp", o);
  constexpr int kSeeds = 400;
  int from_a = 0;
  for (int seed = 0; seed < kSeeds; ++seed) {
    queries.clear();
    const Plan plan = solver->plan(belief, seed % 2 ? Budget::sims(500) : Budget::time(0.05),
                                   std::uint64_t(seed));
    ASSERT_EQ(queries.size(), 1u) << "seed " << seed;
    const SbmpQuery& q = queries[0];
    const bool is_a = q.start == kit.model().robot_position(a, 0);
    EXPECT_TRUE(is_a || q.start == kit.model().robot_position(b, 0));
    from_a += is_a;
    EXPECT_EQ(q.max_steps, 7);
    ASSERT_TRUE(q.result.solved);
    ASSERT_GT(q.result.action.steps(), 0);
    EXPECT_EQ(plan.action, q.result.action) << "seed " << seed;
    EXPECT_EQ(plan.stats.sbmp_calls, 1);
    EXPECT_EQ(plan.stats.simulations, 0);
  }
  // sd of the share: sqrt(0.9 * 0.1 / 400) = 0.015; the tolerance is four of them.
  EXPECT_NEAR(double(from_a) / kSeeds, 0.9, 0.06);
}

// B-VAMP tells the sampling heuristic the belief's uncertainty (entropy heuristic): a split
// belief proposes landmarks, a known position the goal.
TEST(Bvamp, ProposesWithTheBeliefsUncertainty) {
  const Scene scene = testing::small_maze();
  const pomdp::FreeSpace free = testing::box_free_space(scene);
  std::vector<SbmpQuery> queries;
  agent::KitOptions ko;
  ko.heuristic = "entropy";
  const agent::PlannerKit kit(scene, free,
                              testing::recording(lattice_plan_fn(scene, free), queries), ko);
  Rng rng(10);
  const pomdp::ParticleBelief split = kit.initial_belief(400, rng);
  const pomdp::ParticleBelief known(std::vector<pomdp::State>(20, at(5, 16)));
  auto solver = kit.make_solver("bvamp");
  for (int seed = 0; seed < 50; ++seed) {
    solver->plan(split, Budget::sims(1), std::uint64_t(seed));
    solver->plan(known, Budget::sims(1), std::uint64_t(seed));
  }
  ASSERT_EQ(queries.size(), 100u);
  for (std::size_t i = 0; i < queries.size(); i += 2) {
    EXPECT_TRUE(in_kind(scene, RegionKind::Landmark, queries[i].goal)) << "split, seed " << i / 2;
    EXPECT_TRUE(in_kind(scene, RegionKind::Goal, queries[i + 1].goal)) << "known, seed " << i / 2;
  }
}

}  // namespace
}  // namespace ropras3::planner::solvers
