// RefTree: the belief tree of the reference-based solvers (ROP-RaS3, Ref-Basic) and the
// MaintainExpectation backup of Algorithm 2.
//
// History nodes h hold particles, N(h), W(h) and V(h) = log W(h) / eta; action nodes ha hold
// their macro action, N(ha), the running means R(ha) (discounted macro reward) and D(ha)
// (the visit-weighted mean of V over the history children hao), and the reference weight
// (how often the reference policy proposed this macro action; widening draws by it).
//
// Numerical stability. Algorithm 2 keeps W(h) = sum_a N(ha)/N(h) exp(eta [R(ha) + gamma^|a|
// D(ha)]) by subtracting one action's old term and adding its new one. With eta * Q up to
// +-160 that subtraction cancels catastrophically (a term of e^160 leaves nothing of an e^0
// neighbour), so we hold the same sum in log space, log W(h) = logsumexp_a(log N(ha) + eta
// Q(ha)) - log N(h), evaluated max-shifted over the action children: progressive widening
// bounds them (about ten), so this is as cheap as the incremental form and exact. R and D are
// plain running means (no exponentials) and are updated incrementally as in the algorithm.
#pragma once

#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "planner/moves.h"
#include "planner/pomdp/state.h"
#include "planner/solvers/node_store.h"

namespace ropras3::planner::solvers {

struct RefActionNode {
  MacroAction action;
  double discount_k = 1;  // gamma^|a|
  std::int64_t n = 0;
  double R = 0, D = 0;
  double ref_weight = 0;
  // A prior on Q(ha) from probes when the action joined the tree (SolverOptions::action_probes):
  // prior_q the probes' mean, counted as prior_n visits; 0 visits: no prior.
  double prior_q = 0, prior_n = 0;
  std::vector<std::pair<pomdp::ObsKey, int>> children;  // observation key -> history node
  // As default-constructed, keeping small buffers (NodeStore reuses nodes across plans).
  void reset();
};

struct RefHistoryNode {
  int depth = 0;
  std::int64_t n = 0;
  double log_w = -std::numeric_limits<double>::infinity();
  double V = 0;
  std::vector<int> actions;
  std::vector<pomdp::State> particles;  // kept as node_particles.h says (at most kNodeParticles)
  std::uint64_t particles_reached = 0;  // states that reached the node (>= particles.size())
  double entropy = 0;  // uncertainty, inherited from the parent until the node has particles
                       // of its own
  std::size_t entropy_particles = 0;  // particles_reached when `entropy` was last computed
  // Visits that valued the node as a new leaf before it had actions (SolverOptions::
  // new_node_leaf): counted in n, left out of the reference estimate N(ha) / N(h) once it has.
  std::int64_t leaf_visits = 0;
  // As default-constructed, keeping small buffers (NodeStore reuses nodes across plans).
  void reset();
};

class RefTree {
 public:
  // soft_backup_visits > 0: a node visited fewer times backs up with eta * N(h) / that
  // (SolverOptions::soft_backup_visits); 0: eta everywhere, as Algorithm 2. mean_backup: V(h)
  // is the visit-weighted mean of its actions' Q instead (SolverOptions::mean_backup; the
  // temperature then only enters the root's policy weights). mean_backup_visits > 0 (with
  // mean_backup): a node visited N(h) < that many times backs up as w * mean + (1 - w) * soft
  // maximum, w = N(h) / mean_backup_visits (SolverOptions::mean_backup_visits).
  explicit RefTree(double eta, double soft_backup_visits = 0, bool mean_backup = false,
                   double mean_backup_visits = 0)
      : eta_(eta),
        soft_backup_visits_(soft_backup_visits),
        mean_backup_(mean_backup),
        mean_backup_visits_(mean_backup_visits) {}
  void clear();

  int add_history(int depth, double entropy = 0);
  int add_action(int h, MacroAction a, double discount_k);
  // The history child of action node a for observation key k, created at `depth` (with the
  // inherited entropy) if new.
  int child(int a, pomdp::ObsKey k, int depth, double entropy = 0);
  int find_action(int h, const MacroAction& a) const;

  RefHistoryNode& history(int h) { return histories_[std::size_t(h)]; }
  const RefHistoryNode& history(int h) const { return histories_[std::size_t(h)]; }
  RefActionNode& action(int a) { return actions_[std::size_t(a)]; }
  const RefActionNode& action(int a) const { return actions_[std::size_t(a)]; }
  std::size_t history_count() const { return histories_.size(); }
  std::size_t action_count() const { return actions_.size(); }

  // MaintainExpectation(h, a, o, r) around the recursive Simulate(hao):
  // begin_update does lines 1-4 (remembers N(hao), V(hao); N(ha) += 1; R(ha) running mean),
  // finish_update lines 5-7 given Simulate's return value, and returns V(h).
  struct Pending {
    std::int64_t n_old = 0;
    double v_old = 0;
  };
  Pending begin_update(int a, int hao, double r);
  double finish_update(int h, int a, int hao, const Pending& p, double v_hao);
  // A leaf or terminal history node's visit: N += 1 and V becomes the running mean of v.
  double record_leaf(int h, double v);
  // A new node's first visit under SolverOptions::new_node_leaf: as record_leaf, and once the
  // node has actions its W(h) is theirs alone (the leaf's estimate is not one of its actions).
  double record_new_leaf(int h, double v);

  // eta * Q(ha) + log N(ha): the log of an action's share in W(h) and in the root policy
  // pi*(a | b) ∝ pi_ref(a | b) exp(eta Q(ha)), pi_ref estimated by N(ha) / N(h).
  double log_policy_weight(int a) const;
  // Q(ha) = R(ha) + gamma^|a| D(ha), averaged with the action's prior (prior_q, counted as
  // prior_n visits) where it has one.
  double q(int a) const {
    const RefActionNode& an = action(a);
    const double tree_q = an.R + an.discount_k * an.D;
    if (!(an.prior_n > 0)) return tree_q;
    return (an.prior_n * an.prior_q + double(an.n) * tree_q) / (an.prior_n + double(an.n));
  }
  // log W(h) from its children, from scratch, at the node's temperature.
  double log_w_from_children(int h) const;
  // The temperature node h backs up with: eta, or less below soft_backup_visits visits.
  double node_eta(int h) const;
  double eta() const { return eta_; }

 private:
  // log N(ha) + eta Q(ha) at a given temperature (-inf for an unvisited action).
  double log_weight_at(int a, double eta) const;
  // V(h) = sum_a N(ha) Q(ha) / (N(h) - leaf visits), the mean_backup rule.
  double mean_from_children(int h) const;
  double eta_;
  double soft_backup_visits_;
  bool mean_backup_;
  double mean_backup_visits_;
  NodeStore<RefHistoryNode> histories_;
  NodeStore<RefActionNode> actions_;
};

}  // namespace ropras3::planner::solvers
