// RefSolver: ROP-RaS3 (Algorithm 2) and, with a uniform primitive reference policy instead of
// the SBMP, Ref-Basic (the reference-based planner of kkk23 without VAMP).
//
// Each simulation samples a particle at the root, descends by Simulate to depth D (history
// nodes deeper than D are leaves valued by the ValueHeuristic) and backs up with
// MaintainExpectation (ref_tree.h). At a node visited N times at most ceil(beta N^alpha)
// macro actions are kept (action progressive widening); below the cap the reference policy is
// sampled afresh (SampleMacroActionSBMP: a new SBMP call) and a proposal equal to an existing
// child reuses it, at the cap an existing child is drawn in proportion to its reference weight.
// With SolverOptions::value_visits (the default) the cap's choice is UCB1 on Q instead (ours).
// The executed macro action maximises pi*(a | b) ∝ N(ha) exp(eta Q(ha)) at the root.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "planner/solvers/macro_sampler.h"
#include "planner/solvers/ref_tree.h"
#include "planner/solvers/solver.h"

namespace ropras3::planner::solvers {

class RefSolver final : public Solver {
 public:
  enum class Reference { Sbmp, UniformPrimitive };
  RefSolver(const SolverContext& context, const SolverOptions& options, Reference reference);

  std::string name() const override { return reference_ == Reference::Sbmp ? "rop" : "refbasic"; }
  Plan plan(const pomdp::ParticleBelief& belief, const Budget& budget, std::uint64_t seed) override;

  // The tree of the last plan() call (tests read its root estimates).
  const RefTree& tree() const { return tree_; }
  int depth_limit() const { return depth_; }

 private:
  double simulate(int h);
  // The value heuristic at history node h; new_node: a first visit under new_node_leaf.
  double leaf(int h, const pomdp::State& s, bool new_node = false);
  // The leaf heuristic of a state whose history has these particles and this uncertainty.
  double leaf_value(const pomdp::State& s, std::span<const pomdp::State> particles,
                    double uncertainty);
  // Node h's uncertainty if the leaf value reads it (or leaf_entropy_weight does), else 0.
  double leaf_uncertainty(int h);
  // Scores new action a of node h on SolverOptions::action_probes draws of h's belief.
  void probe_action(int h, int a);
  int select_action(int h, const pomdp::State& s);
  // The state a new macro action is planned from (SolverOptions::macro_from_history).
  const pomdp::State& macro_start(int h, const pomdp::State& s);
  // One draw of history h's belief: the root's weighted particles, a node's kept ones.
  const pomdp::State& history_particle(int h);
  // An aimed push from history h's belief (SolverOptions::aimed_push_prob), if one narrows it.
  std::optional<MacroAction> aimed_push(int h);
  double node_entropy(int h);
  // At the widening cap with SolverOptions::value_visits: the UCB1 choice among h's actions.
  int ucb_action(int h) const;

  SolverContext context_;
  SolverOptions options_;
  Reference reference_;
  std::optional<MacroSampler> sampler_;
  RefTree tree_;
  int depth_;
  double ucb_c_;  // value_visits' exploration constant (SolverOptions::ucb_c, or its default)
  // Per plan() call:
  const pomdp::ParticleBelief* belief_ = nullptr;
  Rng rng_;
  PlanStats stats_;
  Deadline deadline_;  // the budget's end (Budget::deadline)
  double root_entropy_ = 0;
  std::vector<pomdp::State> push_draws_;  // aimed_push's draws, kept to reuse the allocation
};

}  // namespace ropras3::planner::solvers
