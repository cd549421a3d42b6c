#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "planner/agent/kit.h"
#include "planner/agent/motion_adapter.h"
#include "planner/cpu_clock.h"
#include "planner/pomdp/rules.h"
#include "planner/scenarios/lightdark_rules.h"
#include "planner/solvers/lattice_planner.h"
#include "planner/solvers/rop.h"
#include "tests/planner/scene_builder.h"

namespace ropras3::planner::solvers {
namespace {
using namespace planner::agent;

struct Case {
  const char* name;
  Scene (*scene)();
};

Scene maze() {
  return testing::small_maze();
}
Scene three_d() {
  return testing::small_3d();
}
Scene lightdark() {
  return testing::lightdark(3);
}
Scene drones() {
  return testing::drone_arena();
}

// A belief of 50 copies of one state: the robot's position known.
pomdp::ParticleBelief known_position(double x, double y) {
  pomdp::State s;
  s.x[0] = x;
  s.x[1] = y;
  return pomdp::ParticleBelief(std::vector<pomdp::State>(50, s));
}

agent::PlannerKit make_kit(const Scene& scene, const std::string& heuristic = "") {
  const pomdp::FreeSpace free = testing::box_free_space(scene, 0.2);
  agent::KitOptions o;
  o.heuristic = heuristic;
  return agent::PlannerKit(scene, free, lattice_plan_fn(scene, free), o);
}

class EverySolverEveryScenario : public ::testing::TestWithParam<std::tuple<Case, std::string>> {};

TEST_P(EverySolverEveryScenario, PlansAValidMacroActionDeterministically) {
  const auto& [c, name] = GetParam();
  const Scene scene = c.scene();
  const agent::PlannerKit kit = make_kit(scene);
  Rng rng(11);
  const pomdp::ParticleBelief belief = kit.initial_belief(200, rng);
  SolverOptions o = kit.default_options();
  o.primitive_depth = 10;
  auto solver = kit.make_solver(name, o);
  EXPECT_EQ(solver->name(), name);
  const Plan a = solver->plan(belief, Budget::sims(60), 5);
  const Plan b = solver->plan(belief, Budget::sims(60), 5);
  EXPECT_EQ(a.action, b.action) << "same seed and simulation budget, same macro action";
  ASSERT_GT(a.action.steps(), 0);
  EXPECT_EQ(a.action.robots, kit.model().robots());
  for (Move m : a.action.moves) EXPECT_LT(int(m), kit.model().moves_per_robot());
  if (name != "bvamp") {
    EXPECT_EQ(a.stats.simulations, 60);
    EXPECT_GT(a.stats.tree_nodes, 1);
    EXPECT_GE(a.stats.depth_reached, 1);
    // The tree's value estimate is a discounted return of this scenario: every step costs, so
    // it is not 0, and it lies between the worst return (a danger zone or the timeout after a
    // whole horizon of step costs) and the goal reward.
    const TaskParams& p = kit.model().params();
    const double worst = -std::abs(p.danger_reward) -
                         std::abs(scenarios::rules::LightDarkRules{}.timeout_reward) -
                         std::abs(p.step_reward) / (1 - p.discount);
    EXPECT_TRUE(std::isfinite(a.stats.root_value));
    EXPECT_NE(a.stats.root_value, 0.0);
    EXPECT_LE(a.stats.root_value, p.goal_reward);
    EXPECT_GE(a.stats.root_value, worst);
  } else {
    // B-VAMP plans without a tree: one SBMP query per robot, no simulations, no estimate.
    EXPECT_EQ(a.stats.simulations, 0);
    EXPECT_EQ(a.stats.tree_nodes, 0);
    EXPECT_EQ(a.stats.root_actions, 1);
    EXPECT_EQ(a.stats.sbmp_calls, kit.model().robots());
    EXPECT_EQ(a.stats.root_value, 0.0);
  }
  // A fresh solver instance agrees too (no state carried between calls), and so does this one
  // after a larger plan: solvers keep their tree's storage from plan to plan (NodeStore), and
  // nothing a larger tree left behind may show, in any figure.
  EXPECT_EQ(kit.make_solver(name, o)->plan(belief, Budget::sims(60), 5).action, a.action);
  solver->plan(belief, Budget::sims(150), 9);
  const Plan after = solver->plan(belief, Budget::sims(60), 5);
  EXPECT_EQ(after.action, a.action);
  EXPECT_EQ(after.stats.root_value, a.stats.root_value);
  EXPECT_EQ(after.stats.tree_nodes, a.stats.tree_nodes);
  EXPECT_EQ(after.stats.root_actions, a.stats.root_actions);
  EXPECT_EQ(after.stats.depth_reached, a.stats.depth_reached);
  EXPECT_EQ(after.stats.sbmp_calls, a.stats.sbmp_calls);
}

INSTANTIATE_TEST_SUITE_P(
    Scenarios, EverySolverEveryScenario,
    ::testing::Combine(::testing::Values(Case{"maze", maze}, Case{"three_d", three_d},
                                         Case{"lightdark", lightdark}, Case{"drones", drones}),
                       ::testing::Values("rop", "bvamp", "refbasic", "pomcp", "rpomcp")),
    [](const auto& param_info) {
      return std::string(std::get<0>(param_info.param).name) + "_" + std::get<1>(param_info.param);
    });

TEST(Rop, TreeDeepensAndWideningBoundsRootActions) {
  const Scene scene = testing::small_maze();
  const pomdp::FreeSpace free = testing::box_free_space(scene, 0.2);
  // The lattice SBMP, made to cost a known CPU time per query and counted, so that the
  // solver's SBMP statistics can be checked against what the SBMP really did.
  const PlanFn lattice = lattice_plan_fn(scene, free);
  constexpr double kBurn = 20e-6;
  std::int64_t queries = 0;
  const PlanFn slow = [&](const Eigen::Vector3d& s, const Eigen::Vector3d& g, Rng& r, int k,
                          const Deadline& d) {
    ++queries;
    const double t0 = thread_cpu_seconds();
    while (thread_cpu_seconds() - t0 < kBurn) {
    }
    return lattice(s, g, r, k, d);
  };
  agent::KitOptions ko;
  ko.heuristic = "uniform";
  const agent::PlannerKit kit(scene, free, slow, ko);
  Rng rng(12);
  const pomdp::ParticleBelief belief = kit.initial_belief(300, rng);
  SolverOptions o = kit.default_options();
  o.widening = true;
  o.pw_beta = 6;
  o.pw_alpha = 0.05;
  auto solver = kit.make_solver("rop", o);
  const Plan p = solver->plan(belief, Budget::sims(400), 1);
  EXPECT_EQ(p.stats.depth_reached, o.depth + 1);
  // At most ceil(6 * N^0.05) macro actions at the root, N < 400 when the last one was added.
  EXPECT_LE(p.stats.root_actions, int(std::ceil(6 * std::pow(400.0, 0.05))));
  EXPECT_GE(p.stats.root_actions, 2);
  // The statistics count every SBMP query and the time spent in them (wall time, which is
  // never less than the CPU time each query burns).
  EXPECT_EQ(p.stats.sbmp_calls, queries);
  EXPECT_GE(p.stats.sbmp_seconds, kBurn * double(queries));
  EXPECT_GE(p.stats.wall_seconds, p.stats.sbmp_seconds);
}

TEST(Rop, LeafEntropyWeightLowersTheValueOfAnUncertainBelief) {
  // The uniform heuristic ignores entropy and the visits follow the reference draws, not the
  // values, so with one seed both runs grow the same tree and
  // differ only in their leaf values: a spread belief is worth less once leaves pay for it.
  const Scene scene = testing::small_maze();
  const agent::PlannerKit kit = make_kit(scene, "uniform");
  Rng rng(12);
  const pomdp::ParticleBelief belief = kit.initial_belief(300, rng);
  ASSERT_GT(belief.normalized_entropy(kit.model()), 0.05);
  SolverOptions o = kit.default_options();
  o.depth = 1;  // leaves short of the goal (a deep tree here ends at the goal, no leaf values)
  o.value_visits = false;  // visits as the reference draws, so the tree ignores the values
  const Plan plain = kit.make_solver("rop", o)->plan(belief, Budget::sims(200), 4);
  o.leaf_entropy_weight = 0.5;
  const Plan weighted = kit.make_solver("rop", o)->plan(belief, Budget::sims(200), 4);
  EXPECT_EQ(plain.stats.tree_nodes, weighted.stats.tree_nodes);
  EXPECT_EQ(plain.stats.sbmp_calls, weighted.stats.sbmp_calls);
  EXPECT_LT(weighted.stats.root_value, plain.stats.root_value - 1e-6);
}

TEST(Rop, LandmarkDetourLeafChargesAnUnsureBeliefForTheWayByALandmark) {
  // As the leaf entropy weight test: the uniform heuristic and the reference's visits grow the
  // same tree either way, so only the leaf values differ. Split over both spawns the belief is
  // unsure, and its leaves (none at the landmark: depth 1) are worth the detour by the landmark,
  // less; one particle's belief is sure, its leaves worth the direct way, as without the option.
  Scene scene = testing::small_maze();
  const agent::PlannerKit plain_kit = make_kit(scene, "uniform");
  scene.params.extra["leaf_landmark_detour"] = 1;
  const agent::PlannerKit detour_kit = make_kit(scene, "uniform");
  Rng rng(12);
  const pomdp::ParticleBelief split = plain_kit.initial_belief(300, rng);
  const pomdp::ParticleBelief sure = plain_kit.initial_belief(1, rng);
  SolverOptions o = plain_kit.default_options();
  o.depth = 1;
  o.value_visits = false;  // visits as the reference draws, so the tree ignores the values
  const auto plan = [&](const agent::PlannerKit& kit, const pomdp::ParticleBelief& b) {
    return kit.make_solver("rop", o)->plan(b, Budget::sims(200), 4);
  };
  const Plan p_split = plan(plain_kit, split), d_split = plan(detour_kit, split);
  EXPECT_EQ(p_split.stats.tree_nodes, d_split.stats.tree_nodes);
  EXPECT_LT(d_split.stats.root_value, p_split.stats.root_value - 1);
  const Plan p_sure = plan(plain_kit, sure), d_sure = plan(detour_kit, sure);
  EXPECT_DOUBLE_EQ(d_sure.stats.root_value, p_sure.stats.root_value);
}

TEST(Rop, ALandmarkAroundTheGoalIsNoDetour) {
  // Only the goal's own landmark (the Figure 1(b) maze has one): reaching it means reaching the
  // goal, so it is not a way to localise first, and the option leaves the leaves as they were.
  Scene scene = testing::small_maze();
  for (Region& r : scene.regions)
    if (r.kind == RegionKind::Landmark) r.center = {18, 18, 0.5};
  const agent::PlannerKit plain_kit = make_kit(scene, "uniform");
  scene.params.extra["leaf_landmark_detour"] = 1;
  const agent::PlannerKit detour_kit = make_kit(scene, "uniform");
  Rng rng(12);
  const pomdp::ParticleBelief split = plain_kit.initial_belief(300, rng);
  SolverOptions o = plain_kit.default_options();
  o.depth = 1;
  const Plan p = plain_kit.make_solver("rop", o)->plan(split, Budget::sims(200), 4);
  const Plan d = detour_kit.make_solver("rop", o)->plan(split, Budget::sims(200), 4);
  EXPECT_DOUBLE_EQ(d.stats.root_value, p.stats.root_value);
}

// A leaf value that reads the uncertainty and keeps what it was told (the kit's value below).
class TellingValue final : public heuristics::ValueHeuristic {
 public:
  TellingValue(std::shared_ptr<const heuristics::ValueHeuristic> inner, std::vector<double>* told)
      : inner_(std::move(inner)), told_(told) {}
  double value(const pomdp::State& s, Rng& rng) const override { return inner_->value(s, rng); }
  bool reads_uncertainty() const override { return true; }
  double value(const pomdp::State& s, std::span<const pomdp::State>, double u,
               Rng& rng) const override {
    told_->push_back(u);
    return inner_->value(s, rng);
  }

 private:
  std::shared_ptr<const heuristics::ValueHeuristic> inner_;
  std::vector<double>* told_;
};

TEST(EverySearch, TellsTheLeafValueTheHistorysUncertainty) {
  // The belief split over both spawns is unsure (1 at the root, inherited without readings);
  // the landmark beside the second spawn gives readings within the tree, after which a leaf is
  // sure (0). ROP-RaS3, Ref-Basic and both POMCPs tell their leaves so, or a belief-aware leaf
  // would compare planners unlike for like.
  const Scene scene = testing::small_maze();
  const agent::PlannerKit kit = make_kit(scene, "entropy");
  Rng rng(12);
  const pomdp::ParticleBelief split = kit.initial_belief(300, rng);
  for (const char* name : {"rop", "refbasic", "pomcp", "rpomcp"}) {
    std::vector<double> told;
    SolverContext c = kit.context();
    c.value = std::make_shared<TellingValue>(c.value, &told);
    SolverOptions o = kit.default_options();
    o.depth = 2;  // macro levels: leaves short of the goal
    const bool primitive = std::string(name) == "pomcp" || std::string(name) == "refbasic";
    make_solver(name, c, o)->plan(split, Budget::sims(primitive ? 5000 : 300), 5);
    ASSERT_FALSE(told.empty()) << name;
    EXPECT_GT(*std::max_element(told.begin(), told.end()), 0.5) << name;
    EXPECT_EQ(*std::min_element(told.begin(), told.end()), 0.0) << name;
  }
}

// Keeps the position of every state a leaf is asked to value.
class RecordingValue final : public heuristics::ValueHeuristic {
 public:
  RecordingValue(std::shared_ptr<const heuristics::ValueHeuristic> inner, const pomdp::Model& m,
                 std::vector<Eigen::Vector3d>* seen)
      : inner_(std::move(inner)), model_(m), seen_(seen) {}
  double value(const pomdp::State& s, Rng& rng) const override {
    seen_->push_back(model_.robot_position(s, 0));
    return inner_->value(s, rng);
  }

 private:
  std::shared_ptr<const heuristics::ValueHeuristic> inner_;
  const pomdp::Model& model_;
  std::vector<Eigen::Vector3d>* seen_;
};

TEST(Rop, MacroFromHistoryPlansFromAnotherParticleThanTheSimulations) {
  // One macro level (depth 0), no slip, no widening: each simulation plans one macro action and
  // values where the simulated state ends. Planned from that state (Algorithm 2), the lattice
  // path always ends where it was planned to; planned from another particle of the belief
  // split over two spawn points, it does so only when the two draws are the same spawn.
  Scene scene = testing::small_maze();
  scene.params.slip_prob = 0;
  const pomdp::FreeSpace free = testing::box_free_space(scene, 0.2);
  const PlanFn lattice = lattice_plan_fn(scene, free);
  std::vector<Eigen::Vector3d> planned_end;
  const PlanFn recorded = [&](const Eigen::Vector3d& s, const Eigen::Vector3d& g, Rng& r, int k,
                              const Deadline& d) {
    SbmpResult res = lattice(s, g, r, k, d);
    Eigen::Vector3d end = s;
    for (Move m : res.action.moves) end += move_delta(m, scene.params.step_size);
    planned_end.push_back(end);
    return res;
  };
  agent::KitOptions ko;
  ko.heuristic = "uniform";
  const agent::PlannerKit kit(scene, free, recorded, ko);
  Rng rng(12);
  const pomdp::ParticleBelief split = kit.initial_belief(300, rng);
  for (const bool from_history : {false, true}) {
    std::vector<Eigen::Vector3d> leaf_at;
    planned_end.clear();
    SolverContext c = kit.context();
    c.value = std::make_shared<RecordingValue>(c.value, kit.model(), &leaf_at);
    SolverOptions o = kit.default_options();
    o.depth = 0;
    o.widening = false;
    o.macro_from_history = from_history;
    o.action_probes = 0;  // probes value leaves of their own; here each leaf pairs with a query
    make_solver("rop", c, o)->plan(split, Budget::sims(300), 3);
    // Leaves come one per simulation that did not end in a terminal state; each follows the
    // simulation's one SBMP query, so the two lists pair up while no simulation ended early.
    ASSERT_EQ(leaf_at.size(), planned_end.size()) << "a simulation ended at the goal or danger";
    int as_planned = 0;
    for (std::size_t i = 0; i < leaf_at.size(); ++i)
      as_planned += (leaf_at[i] - planned_end[i]).norm() < 1e-9;
    const double share = double(as_planned) / double(leaf_at.size());
    if (from_history) {
      EXPECT_GT(share, 0.3);
      EXPECT_LT(share, 0.7);
    } else {
      EXPECT_EQ(share, 1.0);
    }
  }
}

TEST(Rop, HeadsForTheGoalWhenItsPositionIsKnown) {
  // Known position three moves west of the goal in the open: east is the one move that brings
  // the robot closer (after north, south or west three moves remain), and the chosen macro
  // action starts with it, with or without widening.
  const Scene scene = testing::small_maze();
  const agent::PlannerKit kit = make_kit(scene, "distance");
  const auto& field = *kit.distance_field();
  const Eigen::Vector3d here(14, 18, 0.5);
  ASSERT_EQ(field.moves_to_goal(here), 3);
  ASSERT_EQ(field.moves_to_goal(here + move_delta(Move(0), 1.0)), 2);
  for (Move m = 1; m < 4; ++m) ASSERT_GE(field.moves_to_goal(here + move_delta(m, 1.0)), 3);
  pomdp::State s;
  s.x[0] = here.x();
  s.x[1] = here.y();
  const pomdp::ParticleBelief belief(std::vector<pomdp::State>(50, s));
  for (const bool widening : {true, false}) {
    SolverOptions o = kit.default_options();
    o.widening = widening;
    const Plan p = kit.make_solver("rop", o)->plan(belief, Budget::sims(300), 2);
    ASSERT_GT(p.action.steps(), 0);
    EXPECT_EQ(p.action.at(0), Move(0)) << "first move " << move_name(p.action.at(0))
                                       << (widening ? " with" : " without") << " widening";
    EXPECT_GT(p.stats.root_value, 0);
  }
}

TEST(Rop, ValueVisitsSpendTheRootsVisitsOnTheBestAction) {
  // Known position in the open, one macro level: the root's macro actions differ in value
  // (some head for the goal, some away). Drawn by reference weight at the widening cap, the
  // visits spread about evenly over them; with value_visits (UCB1 on Q) the action of the
  // largest Q takes most of them (at a small exploration constant), and it is the one chosen.
  const Scene scene = testing::small_maze();
  const agent::PlannerKit kit = make_kit(scene, "distance");
  const pomdp::ParticleBelief belief = known_position(10, 18);
  double share[2] = {0, 0};
  for (const bool by_value : {false, true}) {
    SolverOptions o = kit.default_options();
    o.depth = 0;
    o.value_visits = by_value;
    o.ucb_c = 5;  // small against the Q gaps of a few moves, so the test reads the choice rule
    auto solver = kit.make_solver("rop", o);
    const Plan p = solver->plan(belief, Budget::sims(2000), 5);
    const RefTree& tree = dynamic_cast<const RefSolver&>(*solver).tree();
    const RefHistoryNode& root = tree.history(0);
    ASSERT_GE(root.actions.size(), 3u);
    int best = root.actions.front();
    for (int a : root.actions) {
      if (tree.q(a) > tree.q(best)) best = a;
    }
    share[by_value] = double(tree.action(best).n) / double(root.n);
    if (by_value) {
      EXPECT_TRUE(p.action == tree.action(best).action);
    }
  }
  EXPECT_LT(share[0], 0.4) << "reference draws should not favour the best action";
  EXPECT_GT(share[1], 0.5) << "value visits should favour the best action";
  EXPECT_GT(share[1], share[0] + 0.2);
}

TEST(Rop, NewNodeLeafAddsOneHistoryNodeASimulation) {
  // Algorithm 2 carries each simulation down to depth D (a new node, and a reference query, at
  // every level it has not reached before); with new_node_leaf a simulation stops at the first
  // new node, as POMCP's do, so the tree holds at most one history node per simulation and
  // grows deeper only where it is visited again.
  const Scene scene = testing::small_maze();
  const agent::PlannerKit kit = make_kit(scene, "distance");
  const pomdp::ParticleBelief belief = known_position(10, 18);
  constexpr int kSims = 300;
  std::size_t histories[2] = {0, 0};
  for (const bool one : {false, true}) {
    SolverOptions o = kit.default_options();
    o.depth = 6;
    o.new_node_leaf = one;
    auto solver = kit.make_solver("rop", o);
    const Plan p = solver->plan(belief, Budget::sims(kSims), 3);
    const RefTree& tree = dynamic_cast<const RefSolver&>(*solver).tree();
    histories[one] = tree.history_count();
    EXPECT_GE(p.stats.depth_reached, 2) << (one ? "with" : "without") << " new_node_leaf";
    if (one) {
      EXPECT_LE(histories[1], std::size_t(kSims) + 1);
    }
  }
  EXPECT_GT(histories[0], 2 * histories[1]);
}

TEST(Rop, BacksUpTheMeanOfItsActionsAndRefBasicTheSoftMaximum) {
  // ROP-RaS3's default backup (mean_backup): V(h) is the visit-weighted mean of its actions'
  // Q, with the soft maximum blended in below mean_backup_visits visits. Ref-Basic, the paper's
  // baseline, keeps Algorithm 2's soft maximum whatever the option.
  const Scene scene = testing::small_maze();
  const agent::PlannerKit kit = make_kit(scene, "distance");
  const pomdp::ParticleBelief belief = known_position(10, 18);
  const SolverOptions o = kit.default_options();
  ASSERT_TRUE(o.mean_backup);
  ASSERT_GT(o.mean_backup_visits, 2);
  for (const std::string name : {"rop", "refbasic"}) {
    auto solver = kit.make_solver(name, o);
    solver->plan(belief, Budget::sims(500), 4);
    const RefTree& tree = dynamic_cast<const RefSolver&>(*solver).tree();
    const RefHistoryNode& root = tree.history(0);
    ASSERT_GE(root.actions.size(), 2u) << name;
    double mean = 0, w = 0;
    std::int64_t n = 0;
    for (int a : root.actions) {
      if (tree.action(a).n == 0) continue;
      mean += double(tree.action(a).n) * tree.q(a);
      w += std::exp(tree.log_policy_weight(a) - std::log(double(root.n)));
      n += tree.action(a).n;
    }
    ASSERT_EQ(n, root.n) << name;
    mean /= double(n);
    if (name == "rop") {
      EXPECT_NEAR(root.V, mean, 1e-6 * (1 + std::abs(mean)));
      // Below mean_backup_visits a node blends the soft maximum in by w = N(h) / that: check
      // every such node of two or more visited actions (the option must reach the tree).
      int checked = 0;
      for (std::size_t h = 1; h < tree.history_count(); ++h) {
        const RefHistoryNode& hn = tree.history(int(h));
        if (hn.n < 2 || double(hn.n) >= o.mean_backup_visits || hn.actions.size() < 2) continue;
        double m = 0;
        for (int a : hn.actions) m += double(tree.action(a).n) * tree.q(a);
        m /= double(hn.n);
        const double wt = double(hn.n) / o.mean_backup_visits;
        const double soft = tree.log_w_from_children(int(h)) / tree.eta();
        EXPECT_NEAR(hn.V, wt * m + (1 - wt) * soft, 1e-6 * (1 + std::abs(hn.V)));
        ++checked;
      }
      EXPECT_GT(checked, 0);
    } else {
      EXPECT_NEAR(root.V, std::log(w) / tree.eta(), 1e-6 * (1 + std::abs(root.V)));
      EXPECT_GT(root.V, mean + 1e-3) << "the soft maximum lies above the mean";
    }
  }
}

TEST(Rop, ActionProbesScoreANewActionOnTheNodesBelief) {
  // SolverOptions::action_probes: a new macro action's prior is the mean over that many draws
  // of its node's belief of (macro reward + gamma^|a| leaf value where the draw ends). Without
  // slips each draw's outcome is its particle's alone, so with the belief split over two
  // positions the prior is a mix of the two outcomes, not the one particle's the action was
  // planned for.
  Scene scene = testing::small_maze();
  scene.params.slip_prob = 0;
  const agent::PlannerKit kit = make_kit(scene, "distance");
  const pomdp::Model& model = kit.model();
  const heuristics::ValueHeuristic& value = *kit.context().value;
  const pomdp::State lo = testing::at(12, 3), hi = testing::at(12, 12);
  std::vector<pomdp::State> particles(25, lo);
  particles.insert(particles.end(), 25, hi);
  const pomdp::ParticleBelief belief(particles);
  SolverOptions o = kit.default_options();
  ASSERT_EQ(o.action_probes, 4);  // the default: 4 probes counted as one visit
  ASSERT_EQ(o.action_probe_visits, 1);
  o.action_probes = 0;  // none: no prior
  {
    auto solver = kit.make_solver("rop", o);
    solver->plan(belief, Budget::sims(20), 5);
    const RefTree& tree = dynamic_cast<const RefSolver&>(*solver).tree();
    for (std::size_t a = 0; a < tree.action_count(); ++a) EXPECT_EQ(tree.action(int(a)).prior_n, 0);
  }
  o.action_probes = 32;
  o.action_probe_visits = 0;  // as many visits as probes
  auto solver = kit.make_solver("rop", o);
  solver->plan(belief, Budget::sims(20), 5);
  const RefTree& tree = dynamic_cast<const RefSolver&>(*solver).tree();
  for (std::size_t a = 0; a < tree.action_count(); ++a) EXPECT_EQ(tree.action(int(a)).prior_n, 32);
  Rng rng(1);
  auto outcome = [&](const pomdp::State& s, const RefActionNode& an) {
    const pomdp::MacroStep ms = model.step_macro(s, an.action, rng);
    return ms.reward + (ms.next.terminal ? 0.0 : an.discount_k * value.value(ms.next, rng));
  };
  int mixed = 0;
  for (int a : tree.history(0).actions) {
    const RefActionNode& an = tree.action(a);
    const double v_lo = outcome(lo, an), v_hi = outcome(hi, an);
    EXPECT_GE(an.prior_q, std::min(v_lo, v_hi) - 1e-9);
    EXPECT_LE(an.prior_q, std::max(v_lo, v_hi) + 1e-9);
    if (std::abs(v_lo - v_hi) > 1e-6) {
      // 32 draws of two equal modes: both are among them.
      EXPECT_GT(an.prior_q, std::min(v_lo, v_hi) + 1e-6);
      EXPECT_LT(an.prior_q, std::max(v_lo, v_hi) - 1e-6);
      ++mixed;
    }
    const double tree_q = an.R + an.discount_k * an.D;
    EXPECT_NEAR(tree.q(a), (32 * an.prior_q + double(an.n) * tree_q) / (32 + double(an.n)),
                1e-9 * (1 + std::abs(tree_q)));
  }
  EXPECT_GT(mixed, 0) << "no root action whose outcome differs between the two positions";
  // action_probe_visits: the probes' mean counts as that many visits instead.
  o.action_probe_visits = 1;
  auto one = kit.make_solver("rop", o);
  one->plan(belief, Budget::sims(20), 5);
  const RefTree& t1 = dynamic_cast<const RefSolver&>(*one).tree();
  for (int a : t1.history(0).actions) {
    const RefActionNode& an = t1.action(a);
    EXPECT_EQ(an.prior_n, 1);
    const double tree_q = an.R + an.discount_k * an.D;
    EXPECT_NEAR(t1.q(a), (an.prior_q + double(an.n) * tree_q) / (1 + double(an.n)),
                1e-9 * (1 + std::abs(tree_q)));
  }
}

TEST(Registry, UnknownNamesListTheValidOnes) {
  const Scene scene = testing::small_maze();
  const agent::PlannerKit kit = make_kit(scene);
  try {
    kit.make_solver("despot");
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("despot"), std::string::npos);
    EXPECT_NE(msg.find("rop, bvamp, refbasic, pomcp, rpomcp"), std::string::npos);
  }
  EXPECT_THROW(make_kit(scene, "magic"), std::invalid_argument);
  EXPECT_THROW(make_kit(scene, "drone"), std::invalid_argument);
}

TEST(LatticePlanner, FindsShortestPathAroundTheWall) {
  const Scene scene = testing::small_maze();
  const auto free = testing::box_free_space(scene, 0.2);
  const PlanFn plan = lattice_plan_fn(scene, free);
  Rng rng(3);
  const SbmpResult r = plan({9, 5, 0.5}, {11, 5, 0.5}, rng, 1000, {});
  ASSERT_TRUE(r.solved);
  // Up to y = 14 (the gap), across and back down: 9 + 2 + 9 = 20 moves.
  EXPECT_EQ(r.action.steps(), 20);
  EXPECT_EQ(plan({9, 5, 0.5}, {11, 5, 0.5}, rng, 5, {}).action.steps(), 5);
  EXPECT_FALSE(plan({9, 5, 0.5}, {10, 5, 0.5}, rng, 1000, {}).solved);  // inside the wall
}

}  // namespace
}  // namespace ropras3::planner::solvers

namespace ropras3::planner::solvers {
namespace {

TEST(MotionWiring, RrtConnectMacroActionsAreValidAndRopPlansWithThem) {
  const Scene scene = testing::small_maze();
  const agent::MotionWiring w = agent::wire_motion(scene);
  Rng rng(21);
  const SbmpResult r = w.sbmp({3, 3, 0.5}, {18, 18, 0.5}, rng, 200, {});
  ASSERT_TRUE(r.solved);
  // Replay the moves: each is a valid primitive move in the model's free space, and none
  // enters the danger zone the reference plans around.
  Eigen::Vector3d p(3, 3, 0.5);
  const auto dangers = scene.regions_of(RegionKind::Danger);
  for (Move m : r.action.moves) {
    const Eigen::Vector3d q = p + move_delta(m, 1.0);
    ASSERT_TRUE(w.free.step_valid(p, q));
    EXPECT_FALSE(pomdp::rules::in_any(dangers, q, true));
    p = q;
  }
  EXPECT_LT((p - Eigen::Vector3d(18, 18, 0.5)).cwiseAbs().maxCoeff(), 1.0);
  const agent::PlannerKit kit(scene, w.free, w.sbmp);
  const pomdp::ParticleBelief belief = kit.initial_belief(100, rng);
  const Plan plan = kit.make_solver("rop")->plan(belief, Budget::sims(40), 3);
  EXPECT_GT(plan.action.steps(), 0);
  EXPECT_GT(plan.stats.sbmp_calls, 0);
}

}  // namespace
}  // namespace ropras3::planner::solvers
