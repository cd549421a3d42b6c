#include "planner/solvers/ref_tree.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <tuple>
#include <utility>
#include <vector>

#include "planner/random.h"

namespace ropras3::planner::solvers {
namespace {

// Drives MaintainExpectation with a random sequence of backups under a root with three macro
// actions, each with a few observation children that are leaves, and checks every maintained
// quantity against a from-scratch recomputation from the raw samples.
TEST(RefTree, RunningSumsEqualRecomputationWithLargeRewards) {
  const double eta = 0.2, gamma = 0.99;
  RefTree t(eta);
  const int root = t.add_history(0);
  std::vector<int> actions;
  for (int k = 1; k <= 3; ++k) {
    MacroAction a;
    a.moves.assign(std::size_t(k), Move(0));
    actions.push_back(t.add_action(root, a, std::pow(gamma, k)));
  }
  std::map<int, std::vector<double>> rewards;      // per action node
  std::map<int, std::vector<double>> leaf_values;  // per history child
  Rng rng(42);
  for (int it = 0; it < 5000; ++it) {
    const int a = actions[rng.below(actions.size())];
    const int o = int(rng.below(4));
    const int hao = t.child(a, pomdp::ObsKey(o), 1);
    // Terminal-scale rewards: +-800 (eta * Q reaches +-160 and beyond).
    const double r = rng.bernoulli(0.5) ? rng.uniform(-800, 800) : -0.1;
    const double v = rng.uniform(-800, 800);
    rewards[a].push_back(r);
    leaf_values[hao].push_back(v);
    const auto pending = t.begin_update(a, hao, r);
    const double v_hao = t.record_leaf(hao, v);
    const double v_root = t.finish_update(root, a, hao, pending, v_hao);
    ASSERT_TRUE(std::isfinite(v_root)) << "iteration " << it;
  }
  long double w_sum = 0;
  std::int64_t n_root = 0;
  for (int a : actions) {
    const RefActionNode& an = t.action(a);
    long double r_mean = 0;
    for (double r : rewards[a]) r_mean += r;
    r_mean /= rewards[a].size();
    EXPECT_EQ(an.n, std::int64_t(rewards[a].size()));
    EXPECT_NEAR(an.R, double(r_mean), 1e-9);
    long double d = 0;
    std::int64_t n_children = 0;
    for (const auto& [key, h] : an.children) {
      long double v_mean = 0;
      for (double v : leaf_values[h]) v_mean += v;
      v_mean /= leaf_values[h].size();
      EXPECT_NEAR(t.history(h).V, double(v_mean), 1e-9);
      d += leaf_values[h].size() * v_mean;
      n_children += t.history(h).n;
    }
    EXPECT_EQ(n_children, an.n);
    d /= an.n;
    EXPECT_NEAR(an.D, double(d), 1e-8);
    w_sum += an.n * std::exp((long double)eta * (r_mean + (long double)an.discount_k * d));
    n_root += an.n;
  }
  EXPECT_EQ(t.history(root).n, n_root);
  const double v_exact = double(std::log(w_sum / n_root) / eta);
  EXPECT_NEAR(t.history(root).V, v_exact, 1e-6);
  EXPECT_NEAR(t.log_w_from_children(root), t.history(root).log_w, 1e-12);
}

// soft_backup_visits: a node of few visits backs up near the visit-weighted mean of its
// actions' Q; past that many visits, exactly as Algorithm 2 (a fixed eta).
TEST(RefTree, SoftBackupIsTheMeanAtFewVisitsAndAlgorithmTwoPastThem) {
  const double eta = 0.2;
  auto run = [&](double soft, int visits_each) {
    RefTree t(eta, soft);
    const int root = t.add_history(0);
    MacroAction lucky, unlucky;
    lucky.moves = {0};
    unlucky.moves = {1};
    const int a = t.add_action(root, lucky, 1.0);
    const int b = t.add_action(root, unlucky, 1.0);
    for (int i = 0; i < visits_each; ++i)
      for (auto [act, value] : {std::pair{a, 300.0}, std::pair{b, -500.0}}) {
        const int hao = t.child(act, pomdp::ObsKey(0), 1);
        const auto pending = t.begin_update(act, hao, 0.0);
        t.finish_update(root, act, hao, pending, t.record_leaf(hao, value));
      }
    return t.history(root).V;
  };
  // Algorithm 2: log(0.5 e^60 + 0.5 e^-100) / 0.2, the maximum less log 2 / eta.
  const double soft_max = std::log(0.5 * std::exp(eta * 300) + 0.5 * std::exp(-eta * 500)) / eta;
  EXPECT_NEAR(run(0, 1), soft_max, 1e-9);
  EXPECT_NEAR(run(0, 1), 300 - std::log(2.0) / eta, 1e-6);
  // Two visits against a threshold of 1000: the temperature eta * 2 / 1000, so V is near the
  // mean, -100 (above it by about eta_h * variance / 2), far below the maximum's 300.
  const double eta_h = eta * 2 / 1000;
  const double few = run(1000, 1);
  EXPECT_NEAR(few, std::log(0.5 * std::exp(eta_h * 300) + 0.5 * std::exp(-eta_h * 500)) / eta_h,
              1e-6);
  EXPECT_GT(few, -100.0);
  EXPECT_LT(few, -50.0);
  // Past the threshold the backup is Algorithm 2's again (100 visits each, threshold 50).
  EXPECT_NEAR(run(50, 50), run(0, 50), 1e-9);
  EXPECT_NEAR(run(50, 50), soft_max, 1e-9);
}

// mean_backup: V(h) is the visit-weighted mean of the actions' Q, whatever eta; the root's
// policy weights keep eta.
TEST(RefTree, MeanBackupIsTheVisitWeightedMeanOfQ) {
  const double eta = 0.2;
  RefTree t(eta, 0, true);
  const int root = t.add_history(0);
  MacroAction m1, m2;
  m1.moves = {0};
  m2.moves = {1};
  const int a = t.add_action(root, m1, 1.0), b = t.add_action(root, m2, 1.0);
  auto backup = [&](int act, double r, double v) {
    const int hao = t.child(act, pomdp::ObsKey(0), 1);
    const auto p = t.begin_update(act, hao, r);
    return t.finish_update(root, act, hao, p, t.record_leaf(hao, v));
  };
  for (int i = 0; i < 3; ++i) backup(a, 0, 300);
  const double v = backup(b, -10, -490);
  EXPECT_NEAR(t.q(a), 300, 1e-12);
  EXPECT_NEAR(t.q(b), -500, 1e-12);
  EXPECT_NEAR(v, (3 * 300 - 500) / 4.0, 1e-9);
  EXPECT_NEAR(t.history(root).V, 100, 1e-9);
  EXPECT_NEAR(t.log_policy_weight(a), std::log(3.0) + eta * 300, 1e-12);
}

// mean_backup_visits: below that many visits a node's V(h) blends the soft maximum into the
// mean by w = N(h) / mean_backup_visits; at or past it, the mean alone.
TEST(RefTree, MeanBackupVisitsBlendsTheSoftMaximumInBelowThem) {
  const double eta = 0.2;
  auto run = [&](double blend_visits) {
    RefTree t(eta, 0, true, blend_visits);
    const int root = t.add_history(0);
    MacroAction m1, m2;
    m1.moves = {0};
    m2.moves = {1};
    const int a = t.add_action(root, m1, 1.0), b = t.add_action(root, m2, 1.0);
    for (auto [act, value] : {std::pair{a, 300.0}, std::pair{b, -500.0}}) {
      const int hao = t.child(act, pomdp::ObsKey(0), 1);
      const auto p = t.begin_update(act, hao, 0.0);
      t.finish_update(root, act, hao, p, t.record_leaf(hao, value));
    }
    return t.history(root).V;
  };
  const double mean = -100;
  const double soft_max = std::log(0.5 * std::exp(eta * 300) + 0.5 * std::exp(-eta * 500)) / eta;
  EXPECT_NEAR(run(0), mean, 1e-9);  // the default: the mean everywhere
  EXPECT_NEAR(run(2), mean, 1e-9);  // N(h) = 2 visits: w = 1
  EXPECT_NEAR(run(4), 0.5 * mean + 0.5 * soft_max, 1e-9);
  EXPECT_NEAR(run(1e9), soft_max, 1e-6);  // w -> 0: Algorithm 2's backup
}

// An action's prior (SolverOptions::action_probes) counts as prior_n visits in Q(ha), and so in
// the mean backup: Q = (prior_n * prior_q + N(ha) * (R + gamma^|a| D)) / (prior_n + N(ha)).
TEST(RefTree, AnActionsPriorCountsAsItsVisitsInQ) {
  RefTree t(0.2, 0, true);
  const int root = t.add_history(0);
  MacroAction m1, m2;
  m1.moves = {0};
  m2.moves = {1};
  const int a = t.add_action(root, m1, 0.5), b = t.add_action(root, m2, 0.5);
  t.action(a).prior_q = 100;
  t.action(a).prior_n = 3;
  EXPECT_NEAR(t.q(a), 100, 1e-12);  // no visit yet: the prior alone
  for (auto [act, r, v] : {std::tuple{a, -10.0, 300.0}, std::tuple{b, -10.0, 300.0}}) {
    const int hao = t.child(act, pomdp::ObsKey(0), 1);
    const auto p = t.begin_update(act, hao, r);
    t.finish_update(root, act, hao, p, t.record_leaf(hao, v));
  }
  EXPECT_NEAR(t.q(b), -10 + 0.5 * 300, 1e-12);  // no prior: the tree's estimate
  EXPECT_NEAR(t.q(a), (3 * 100 + 1 * 140) / 4.0, 1e-12);
  EXPECT_NEAR(t.history(root).V, (t.q(a) + t.q(b)) / 2, 1e-9);
}

TEST(RefTree, NoOverflowWhenOneActionDominatesThenCollapses) {
  const double eta = 0.2;
  RefTree t(eta);
  const int root = t.add_history(0);
  MacroAction a1, a2;
  a1.moves = {0};
  a2.moves = {1};
  const int good = t.add_action(root, a1, 1.0), bad = t.add_action(root, a2, 1.0);
  const int hg = t.child(good, 0, 1), hb = t.child(bad, 0, 1);
  auto backup = [&](int a, int h, double r, double v) {
    const auto p = t.begin_update(a, h, r);
    return t.finish_update(root, a, h, p, t.record_leaf(h, v));
  };
  backup(bad, hb, 0, 0);
  // eta * Q = +-320: exp would overflow a naive float sum, and the incremental subtraction of
  // Algorithm 2 would cancel; the log-space form stays exact.
  for (int i = 0; i < 3; ++i) backup(good, hg, 800, 800);
  EXPECT_NEAR(t.history(root).V, 1600 + std::log(3.0 / 4.0) / eta, 1e-9);
  // The dominant action's value collapses: V must follow it down, not keep residue.
  for (int i = 0; i < 2000; ++i) backup(good, hg, -800, -800);
  const double q_good = t.q(good);
  const double expected = std::log((2003.0 * std::exp(eta * q_good) + 1.0) / 2004.0) / eta;
  EXPECT_TRUE(std::isfinite(t.history(root).V));
  EXPECT_NEAR(t.history(root).V, expected, 1e-6);
}

// new_node_leaf: a node first valued as a leaf and then given an action backs up from that
// action alone; the leaf's visit (in N(h), in no N(ha)) would otherwise weigh its action's share
// down by N(ha) / N(h), taking log 2 / eta off V(h) at its second visit.
TEST(RefTree, ANewLeafsVisitIsNotPartOfTheReferenceEstimate) {
  const double eta = 0.2;
  for (const bool new_leaf : {false, true}) {
    RefTree t(eta);
    const int root = t.add_history(0);
    MacroAction m;
    m.moves = {0};
    const int a = t.add_action(root, m, 1.0);
    const int h = t.child(a, 0, 1);
    // First visit: h is valued as a leaf (400).
    auto p = t.begin_update(a, h, 0.0);
    t.finish_update(root, a, h, p, new_leaf ? t.record_new_leaf(h, 400) : t.record_leaf(h, 400));
    EXPECT_NEAR(t.history(h).V, 400, 1e-12);
    // Second visit: h gets one action whose return is 100.
    const int b = t.add_action(h, m, 1.0);
    const int hb = t.child(b, 0, 2);
    p = t.begin_update(a, h, 0.0);
    const auto pb = t.begin_update(b, hb, 0.0);
    const double v_h = t.finish_update(h, b, hb, pb, t.record_leaf(hb, 100));
    t.finish_update(root, a, h, p, v_h);
    if (new_leaf)
      EXPECT_NEAR(v_h, 100, 1e-9);
    else
      EXPECT_NEAR(v_h, 100 - std::log(2.0) / eta, 1e-9);
    EXPECT_EQ(t.history(h).n, 2);
  }
}

}  // namespace
}  // namespace ropras3::planner::solvers
