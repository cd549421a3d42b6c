// ROP-RaS3 on a small discrete POMDP whose reference-based Bellman backup (Eq. maximized)
// can be computed exactly by enumeration: the tree's root estimates must converge to it.
#include <gtest/gtest.h>

#include <algorithm>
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

// A reference policy: macro actions (moves 0 = E, 1 = W) and their probabilities, whatever the
// target.
using Reference = std::vector<std::pair<std::vector<Move>, double>>;
// [E] 0.5, [W] 0.3, [E, E] 0.2.
const Reference kReference{{{0}, 0.5}, {{1}, 0.3}, {{0, 0}, 0.2}};
// Ten macro actions of one to three moves: more than the widening cap of 6 at first.
const Reference kTen{{{0}, 0.22},      {{1}, 0.08},      {{0, 0}, 0.15},    {{0, 1}, 0.05},
                     {{1, 0}, 0.05},   {{1, 1}, 0.05},   {{0, 0, 0}, 0.15}, {{0, 0, 1}, 0.1},
                     {{1, 0, 0}, 0.1}, {{0, 1, 0}, 0.05}};

// The same ten with one dominant: a run of proposals repeats it before it finds four distinct.
const Reference kSkewed{{{0}, 0.55},       {{1}, 0.05},      {{0, 0}, 0.05},    {{0, 1}, 0.05},
                        {{1, 0}, 0.05},    {{1, 1}, 0.05},   {{0, 0, 0}, 0.05}, {{0, 0, 1}, 0.05},
                        {{1, 0, 0}, 0.05}, {{0, 1, 0}, 0.05}};

PlanFn reference_plan(const Reference& reference) {
  return
      [reference](const Eigen::Vector3d&, const Eigen::Vector3d&, Rng& rng, int, const Deadline&) {
        double u = rng.uniform();
        for (const auto& [moves, p] : reference)
          if ((u -= p) <= 0) return SbmpResult{true, MacroAction{1, moves}};
        return SbmpResult{true, MacroAction{1, reference.back().first}};
      };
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

double exact_value(const Belief& b, int depth, int depth_limit, const Reference& reference);

// R(b, a) + gamma^|a| sum_o P(o | a, b) V(tau(b, a, o)).
double exact_q(const Belief& b, const std::vector<Move>& moves, int depth, int depth_limit,
               const Reference& reference = kReference) {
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
    future += po * exact_value(child, depth + 1, depth_limit, reference);
  }
  return r + std::pow(kGamma, double(moves.size())) * future;
}

double exact_value(const Belief& b, int depth, int depth_limit,
                   const Reference& reference = kReference) {
  if (b.begin()->first.second) return 0;  // terminal beliefs are worth nothing more
  if (depth > depth_limit) {
    double v = 0;
    for (const auto& [s, p] : b) v += p * leaf(s.first);
    return v;
  }
  double w = 0;
  for (const auto& [moves, p] : reference)
    w += p * std::exp(kEta * exact_q(b, moves, depth, depth_limit, reference));
  return std::log(w) / kEta;
}

struct Fixture {
  Scene scene;
  std::unique_ptr<Corridor> model;
  std::shared_ptr<heuristics::TargetSampler> targets;
  SolverContext context;
  explicit Fixture(const Reference& reference = kReference) {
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
    context.sbmp = reference_plan(reference);
    context.value = std::make_shared<LeafValue>();
    context.targets = targets;
  }
};

// The belief: uniform on {1, 2}, as particles and exactly.
const pomdp::ParticleBelief& two_cells() {
  static const pomdp::ParticleBelief b = [] {
    std::vector<State> ps(2);
    ps[0].x[0] = 1;
    ps[1].x[0] = 2;
    return pomdp::ParticleBelief(ps);
  }();
  return b;
}
const Belief kTwoCells{{{1, false}, 0.5}, {{2, false}, 0.5}};

TEST(RopExact, RootEstimatesConvergeToTheExactReferenceBackup) {
  // Three reference actions, fewer than the widening cap: with or without widening every
  // proposal becomes a child, and the estimates converge to the same backup.
  for (const bool widening : {true, false}) {
    SCOPED_TRACE(widening ? "widening" : "no widening");
    Fixture f;
    SolverOptions o;
    o.eta = kEta;
    o.depth = 1;  // depths 0 and 1 are expanded, depth-2 nodes are leaves
    o.widening = widening;
    o.mean_backup = false;  // Algorithm 2's backup, the soft maximum
    o.action_probes = 0;    // and no probes: Q from the visits alone
    RefSolver solver(f.context, o, RefSolver::Reference::Sbmp);
    const pomdp::ParticleBelief& b = two_cells();
    const Belief& exact_b = kTwoCells;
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
}

// Ten reference actions, more than the widening cap would keep: Algorithm 2 without widening
// samples the reference at every visit, so every one of them becomes a child, visited in its
// reference proportion, and the root value converges to the backup over all ten.
TEST(RopExact, TenReferenceActionsWithoutWideningConvergeToTheExactBackup) {
  Fixture f(kTen);
  SolverOptions o;
  o.eta = kEta;
  o.depth = 1;
  o.widening = false;
  o.mean_backup = false;  // Algorithm 2's backup, the soft maximum
  o.action_probes = 0;    // and no probes: Q from the visits alone
  RefSolver solver(f.context, o, RefSolver::Reference::Sbmp);
  constexpr std::int64_t kSims = 30000;
  const Plan plan = solver.plan(two_cells(), Budget::sims(kSims), 8);
  const RefTree& t = solver.tree();
  EXPECT_EQ(plan.stats.root_actions, 10);
  // One reference sample (one SBMP call) per expanded visit: the root's and each depth-1
  // node's, unless the root's macro action ended the episode.
  EXPECT_GE(plan.stats.sbmp_calls, kSims + kSims / 2);
  EXPECT_LE(plan.stats.sbmp_calls, 2 * kSims);
  for (int a : t.history(0).actions) {
    const auto& moves = t.action(a).action.moves;
    double p_ref = 0;
    for (const auto& [m, p] : kTen)
      if (m == moves) p_ref = p;
    EXPECT_NEAR(double(t.action(a).n) / double(kSims), p_ref, 0.012) << moves.size() << " moves";
    EXPECT_NEAR(t.q(a), exact_q(kTwoCells, moves, 0, 1, kTen), 0.25) << moves.size() << " moves";
  }
  EXPECT_NEAR(t.history(0).V, exact_value(kTwoCells, 0, 1, kTen), 0.1);
  // The executed macro action maximises pi*(a | b) ∝ pi_ref(a) exp(eta Q(a)) by the exact
  // values, which is not the reference's most likely action ([E]) here.
  std::vector<double> log_pi;
  for (const auto& [m, p] : kTen)
    log_pi.push_back(std::log(p) + kEta * exact_q(kTwoCells, m, 0, 1, kTen));
  const std::size_t best =
      std::size_t(std::max_element(log_pi.begin(), log_pi.end()) - log_pi.begin());
  std::vector<double> rest = log_pi;
  rest.erase(rest.begin() + std::ptrdiff_t(best));
  ASSERT_GT(log_pi[best], *std::max_element(rest.begin(), rest.end()) + 0.1) << "a clear best";
  ASSERT_NE(kTen[best].first, kTen[0].first);
  EXPECT_EQ(plan.action.moves, kTen[best].first);
}

// The widening path at its cap (pw_alpha 0: at most pw_beta children, ever). The reference is
// sampled until four distinct macro actions are children (a repeated proposal adds to its
// child's reference weight), then never again: every later visit draws a child in proportion
// to its reference weight. So the SBMP calls are the reference weights' sum, the visits follow
// the weights, and the root value is the backup over the four children with the weights as
// their reference probabilities.
TEST(RopExact, AtTheWideningCapChildrenAreDrawnByReferenceWeight) {
  Fixture f(kSkewed);
  SolverOptions o;
  o.eta = kEta;
  o.depth = 0;  // the root's children are leaves: each Q(ha) is exact to compute
  o.widening = true;
  o.pw_beta = 4;
  o.pw_alpha = 0;
  o.value_visits = false;  // Algorithm 2's visits: as the reference draws
  o.mean_backup = false;   // and its backup, MaintainExpectation's soft maximum
  o.action_probes = 0;     // and no probes: Q from the visits alone
  RefSolver solver(f.context, o, RefSolver::Reference::Sbmp);
  constexpr std::int64_t kSims = 20000;
  const Plan plan = solver.plan(two_cells(), Budget::sims(kSims), 12);
  const RefTree& t = solver.tree();
  ASSERT_EQ(plan.stats.root_actions, 4);
  double total = 0, lo = 1e9, hi = 0;
  for (int a : t.history(0).actions) {
    const double w = t.action(a).ref_weight;
    total += w;
    lo = std::min(lo, w);
    hi = std::max(hi, w);
  }
  EXPECT_EQ(double(plan.stats.sbmp_calls), total);
  ASSERT_GE(hi, 2 * lo) << "this seed's weights should differ, or the test below cannot fail";
  double w_exact = 0;
  for (int a : t.history(0).actions) {
    const double share = t.action(a).ref_weight / total;
    const auto& moves = t.action(a).action.moves;
    // sd of a share below sqrt(0.25 / 20000) = 0.0035; the tolerance is four of them.
    EXPECT_NEAR(double(t.action(a).n) / double(kSims), share, 0.014) << moves.size() << " moves";
    const double q = exact_q(kTwoCells, moves, 0, 0, kSkewed);
    // The rarest actions get about 1 000 of the 20 000 visits: over seeds 1-30 the worst
    // |Q(ha) - exact| of a plan was 0.02-0.18 (median 0.07) with every particle kept in the
    // nodes and 0.02-0.27 (median 0.07) with node_particles.h's bound, which changes the random
    // stream once a child holds 4 096; 0.3 is above both.
    EXPECT_NEAR(t.q(a), q, 0.3) << moves.size() << " moves";
    w_exact += share * std::exp(kEta * q);
  }
  EXPECT_NEAR(t.history(0).V, std::log(w_exact) / kEta, 0.05);
}

}  // namespace
}  // namespace ropras3::planner::solvers
