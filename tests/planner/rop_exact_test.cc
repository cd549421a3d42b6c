// ROP-RaS3 on a small discrete POMDP whose reference-based Bellman backup (Eq. maximized)
// can be computed exactly by enumeration: the tree's root estimates must converge to it.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <vector>

#include "planner/heuristics/targets.h"
#include "planner/heuristics/value.h"
#include "planner/pomdp/belief.h"
#include "planner/pomdp/model.h"
#include "planner/solvers/rop.h"
#include "tests/planner/scene_builder.h"

namespace ropras3::planner::solvers {
namespace {

using pomdp::Observation;
using pomdp::State;

constexpr double kEta = 0.2, kGamma = 0.95, kSuccess = 0.8, kGoalReward = 10, kStep = -1;

// Corridor 0..4: E/W moves succeed with probability 0.8 (else the robot stays), clamped to the
// ends; each step costs 1, reaching 4 pays 10 and ends the episode; at cells 0 and 3 the robot
// reads its position exactly, elsewhere it sees nothing. Initial belief uniform on {1, 2}.
class Corridor final : public pomdp::Model {
 public:
  explicit Corridor(const Scene& s) : Model(s) {}
  std::string name() const override { return "corridor"; }
  int state_dims() const override { return 1; }
  Eigen::Vector3d robot_position(const State& s, int) const override { return {s.x[0], 0, 0}; }
  void set_robot_position(State& s, int, const Eigen::Vector3d& p) const override {
    s.x[0] = p.x();
  }
  Eigen::Vector3d uncertain_position(const State& s) const override { return {s.x[0], 0, 0}; }
  static bool lit(double x) { return x == 0 || x == 3; }
  pomdp::Step step(const State& s, std::span<const Move> joint, Rng& rng) const override {
    State next = s;
    if (rng.bernoulli(kSuccess))
      next.x[0] = std::clamp(s.x[0] + (joint[0] == 0 ? 1.0 : -1.0), 0.0, 4.0);
    next.t = s.t + 1;
    return arrive(next, rng);
  }
  pomdp::Step arrive(const State& next, Rng&) const override {
    pomdp::Step st;
    st.next = next;
    st.reward = kStep;
    if (st.next.x[0] == 4) {
      st.reward += kGoalReward;
      st.next.terminal = true;
    }
    st.obs.terminal = st.next.terminal;
    if (lit(st.next.x[0])) {
      st.obs.reading = true;
      st.obs.n = 1;
      st.obs.v[0] = st.next.x[0];
    }
    return st;
  }
  double log_likelihood(const Observation& o, const State& n) const override {
    const bool expect = lit(n.x[0]);
    if (o.reading != expect || (expect && o.v[0] != n.x[0])) return kImpossibleLogLikelihood;
    return 0;
  }
  State sample_initial(Rng& rng) const override {
    State s;
    s.x[0] = rng.bernoulli(0.5) ? 1 : 2;
    return s;
  }
};

// The reference policy: [E] 0.5, [W] 0.3, [E, E] 0.2, whatever the target.
const std::vector<std::pair<std::vector<Move>, double>> kReference{
    {{0}, 0.5}, {{1}, 0.3}, {{0, 0}, 0.2}};

SbmpResult reference_plan(const Eigen::Vector3d&, const Eigen::Vector3d&, Rng& rng, int) {
  double u = rng.uniform();
  for (const auto& [moves, p] : kReference)
    if ((u -= p) <= 0) return {true, MacroAction{1, moves}};
  return {true, MacroAction{1, kReference.back().first}};
}

double leaf(double x) {
  return -2 * (4 - x);
}

class LeafValue final : public heuristics::ValueHeuristic {
 public:
  double value(const State& s, Rng&) const override { return s.terminal ? 0 : leaf(s.x[0]); }
};

// Exact enumeration. A belief is a distribution over (cell, terminal).
using Belief = std::map<std::pair<int, bool>, double>;
struct Outcome {
  double p, reward;
  int cell;
  bool terminal;
  int last_reading;  // -1: none
};

void enumerate(int cell, const std::vector<Move>& moves, std::size_t k, double p, double reward,
               double gk, int last, std::vector<Outcome>& out) {
  if (k == moves.size() || cell == 4) {
    out.push_back({p, reward, cell, cell == 4, last});
    return;
  }
  for (bool ok : {true, false}) {
    const int next = ok ? std::clamp(cell + (moves[k] == 0 ? 1 : -1), 0, 4) : cell;
    const double r = kStep + (next == 4 ? kGoalReward : 0);
    enumerate(next, moves, k + 1, p * (ok ? kSuccess : 1 - kSuccess), reward + gk * r, gk * kGamma,
              Corridor::lit(next) ? next : last, out);
  }
}

double exact_value(const Belief& b, int depth, int depth_limit);

// R(b, a) + gamma^|a| sum_o P(o | a, b) V(tau(b, a, o)).
double exact_q(const Belief& b, const std::vector<Move>& moves, int depth, int depth_limit) {
  double r = 0;
  std::map<std::pair<int, bool>, Belief> children;  // key: (last reading, terminal)
  for (const auto& [s, p] : b) {
    std::vector<Outcome> outs;
    enumerate(s.first, moves, 0, p, 0, 1, -1, outs);
    for (const Outcome& o : outs) {
      r += o.p * o.reward;
      children[{o.last_reading, o.terminal}][{o.cell, o.terminal}] += o.p;
    }
  }
  double future = 0;
  for (auto& [key, child] : children) {
    double po = 0;
    for (const auto& [s, p] : child) po += p;
    for (auto& [s, p] : child) p /= po;
    future += po * exact_value(child, depth + 1, depth_limit);
  }
  return r + std::pow(kGamma, double(moves.size())) * future;
}

double exact_value(const Belief& b, int depth, int depth_limit) {
  if (b.begin()->first.second) return 0;  // terminal beliefs are worth nothing more
  if (depth > depth_limit) {
    double v = 0;
    for (const auto& [s, p] : b) v += p * leaf(s.first);
    return v;
  }
  double w = 0;
  for (const auto& [moves, p] : kReference)
    w += p * std::exp(kEta * exact_q(b, moves, depth, depth_limit));
  return std::log(w) / kEta;
}

struct Fixture {
  Scene scene;
  std::unique_ptr<Corridor> model;
  std::shared_ptr<heuristics::TargetSampler> targets;
  SolverContext context;
  Fixture() {
    scene.bounds.hi = {4, 1, 1};
    scene.params.discount = kGamma;
    scene.regions.push_back(testing::make_region(RegionKind::Goal, {4, 0, 0}, {0.1, 0.1, 0.1}));
    model = std::make_unique<Corridor>(scene);
    pomdp::FreeSpace free;
    free.valid = [](const Eigen::Vector3d&) { return true; };
    free.step_valid = [](const Eigen::Vector3d&, const Eigen::Vector3d&) { return true; };
    targets = std::make_shared<heuristics::TargetSampler>(*model, free, "uniform",
                                                          heuristics::TargetOptions{});
    context.model = model.get();
    context.sbmp = reference_plan;
    context.value = std::make_shared<LeafValue>();
    context.targets = targets;
  }
};

TEST(RopExact, RootEstimatesConvergeToTheExactReferenceBackup) {
  Fixture f;
  SolverOptions o;
  o.eta = kEta;
  o.depth = 1;  // depths 0 and 1 are expanded, depth-2 nodes are leaves
  RefSolver solver(f.context, o, RefSolver::Reference::Sbmp);
  const pomdp::ParticleBelief belief({f.model->sample_initial(*std::make_unique<Rng>(1)), State{}});
  // The belief: uniform on {1, 2}, as particles.
  std::vector<State> ps(2);
  ps[0].x[0] = 1;
  ps[1].x[0] = 2;
  const pomdp::ParticleBelief b(ps);
  const Belief exact_b{{{1, false}, 0.5}, {{2, false}, 0.5}};
  const double v_exact = exact_value(exact_b, 0, 1);

  std::vector<double> errors;
  for (std::int64_t sims : {300, 30000}) {
    const Plan plan = solver.plan(b, Budget::sims(sims), 7);
    const RefTree& t = solver.tree();
    errors.push_back(std::abs(t.history(0).V - v_exact));
    if (sims < 30000) continue;
    EXPECT_NEAR(t.history(0).V, v_exact, 0.05) << "root value after " << sims << " simulations";
    // Each root action's Q and its share of the visits (the reference probability).
    for (int a : t.history(0).actions) {
      const auto& moves = t.action(a).action.moves;
      double p_ref = 0;
      for (const auto& [m, p] : kReference)
        if (m == moves) p_ref = p;
      EXPECT_NEAR(double(t.action(a).n) / double(t.history(0).n), p_ref, 0.02);
      EXPECT_NEAR(t.q(a), exact_q(exact_b, moves, 0, 1), 0.15) << "moves " << moves.size();
    }
    EXPECT_EQ(plan.stats.root_actions, 3);
    EXPECT_EQ(plan.stats.depth_reached, 2);
  }
  // More simulations, a smaller error (the estimator is consistent, not unbiased).
  EXPECT_LT(errors[1], 0.5 * errors[0]);
}

}  // namespace
}  // namespace ropras3::planner::solvers
