// UctSolver: the POMCP baselines. "pomcp": POMCP over primitive joint actions (every action
// tried once, in turn from a random one, then UCB1; a node's action nodes are created as they
// are first tried, so Drone Tag's 6^4 joint actions cost nothing until used), the value heuristic
// standing in for the random rollout at new nodes and at the depth limit. "rpomcp": R-POMCP, the
// same search over a fixed set of rpomcp_actions SBMP macro actions sampled when a history
// node is first expanded: each from a particle of the node (the root: drawn from the belief;
// the first one is the particle that reached the node), with the sampling heuristic told the
// node's uncertainty as ROP-RaS3's is (a node with fewer than 16 particles takes its parent's).
#pragma once

#include <optional>
#include <vector>

#include "planner/solvers/macro_sampler.h"
#include "planner/solvers/node_store.h"
#include "planner/solvers/solver.h"

namespace ropras3::planner::solvers {

class UctSolver final : public Solver {
 public:
  enum class Actions { Primitive, SbmpMacro };
  UctSolver(const SolverContext& context, const SolverOptions& options, Actions actions);
  std::string name() const override { return actions_ == Actions::Primitive ? "pomcp" : "rpomcp"; }
  Plan plan(const pomdp::ParticleBelief& belief, const Budget& budget, std::uint64_t seed) override;

 private:
  struct ActionNode {
    MacroAction action;
    std::int64_t n = 0;
    double q = 0;
    std::vector<std::pair<pomdp::ObsKey, int>> children;
    void reset();  // as default-constructed, keeping small buffers (NodeStore)
  };
  struct HistoryNode {
    int depth = 0;
    std::int64_t n = 0;
    bool expanded = false;
    std::uint64_t first_untried = 0;  // POMCP: primitive actions are added from here, in turn
    std::vector<int> actions;
    std::vector<pomdp::State> particles;  // kept as node_particles.h says (at most kNodeParticles)
    std::uint64_t particles_reached = 0;  // states that reached the node (>= particles.size())
    double entropy = 0;                 // uncertainty, the parent's until the node has 16 particles
    std::size_t entropy_particles = 0;  // particles_reached when a leaf value last worked it out
    void reset();                       // as default-constructed, keeping small buffers (NodeStore)
  };
  // The value heuristic at a leaf (the depth limit, or a new node): told the node's uncertainty
  // when it reads one (ROP-RaS3's rule: from the node's particles once it has 16, re-worked
  // as they grow by a quarter, else the parent's; 0 after a reading).
  double leaf_value(int h, const pomdp::State& s);
  double node_uncertainty(int h);
  double simulate(int h, const pomdp::State& s);
  void expand(int h, const pomdp::State& s);
  int ucb(int h);

  SolverContext context_;
  SolverOptions options_;
  Actions actions_;
  std::optional<MacroSampler> sampler_;
  int depth_;
  double c_;
  NodeStore<HistoryNode> histories_;  // nodes that never move, kept from plan to plan
  NodeStore<ActionNode> action_nodes_;
  std::vector<MacroAction> primitive_;
  Rng rng_;
  PlanStats stats_;
  Deadline deadline_;                              // the budget's end (Budget::deadline)
  const pomdp::ParticleBelief* belief_ = nullptr;  // during plan()
};

}  // namespace ropras3::planner::solvers
