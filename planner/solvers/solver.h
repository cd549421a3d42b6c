// The one solver interface: plan(belief, budget, seed) -> macro action + statistics, and the
// registry make_solver(name, ...). Same seed and simulation budget give the same macro action.
//
// A solver instance is used by one thread at a time (one per episode thread); everything it
// reads through SolverContext (model, SBMP, heuristics) is shared read-only.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "planner/cpu_clock.h"
#include "planner/heuristics/targets.h"
#include "planner/heuristics/value.h"
#include "planner/moves.h"
#include "planner/pomdp/belief.h"
#include "planner/pomdp/model.h"
#include "planner/random.h"

namespace ropras3::planner::solvers {

// Stop after `seconds` of the planning thread's CPU time (planner/cpu_clock.h) or after
// `simulations` simulations, whichever is set (if both are, the first reached). Only a
// simulation budget is reproducible; a time budget is what the paper compares planners by.
//
// A simulation budget also stops after cap_seconds of CPU time (checked between simulations,
// as `seconds` is): a simulation budget in a world where simulations are slow
// (a large rrt_max_iterations, a hopeless goal) ends in a minute instead of running on for
// hours. No committed world comes near it; a call it stops says so (PlanStats::capped).
inline constexpr double kPlanCapSeconds = 60;
struct Budget {
  double seconds = 0;
  std::int64_t simulations = 0;
  double cap_seconds = kPlanCapSeconds;
  static Budget time(double s) { return {s, 0}; }
  static Budget sims(std::int64_t n) { return {0, n}; }
  // Whether a call that has run `cpu` seconds is stopped by the cap (a time budget is its
  // own bound: the cap stops simulation budgets only).
  bool capped(double cpu) const { return seconds <= 0 && cap_seconds > 0 && cpu >= cap_seconds; }
  // Where the work inside a call timed by `clock` must stop: the end of a time budget, else the
  // cap of a simulation budget (none when neither is set). Every SBMP query of the call is
  // given it (PlanFn), and past it a solver starts no new one (see the solvers), so a call
  // ends within about one SBMP query's last 32 RRT-Connect iterations of its budget.
  Deadline deadline(const PlanClock& clock) const {
    if (seconds > 0) return clock.after(seconds);
    if (cap_seconds > 0) return clock.after(cap_seconds);
    return {};
  }
};

struct PlanStats {
  std::int64_t simulations = 0;
  std::int64_t tree_nodes = 0;  // history + action nodes
  int depth_reached = 0;        // deepest history node, in macro levels below the root
  int root_actions = 0;         // distinct macro actions at the root
  std::int64_t sbmp_calls = 0;
  std::int64_t sbmp_failures = 0;
  std::int64_t sbmp_stopped = 0;  // SBMP calls the plan's deadline stopped (also failures)
  double sbmp_seconds = 0;        // wall (steady-clock) seconds inside SBMP calls
  double total_seconds = 0;       // CPU seconds of the planning call (what the budget limits)
  double wall_seconds = 0;        // wall time of the planning call
  double root_value = 0;          // the solver's value estimate of the belief
  bool capped = false;            // stopped by Budget::cap_seconds before its budget was spent
};

struct Plan {
  MacroAction action;
  PlanStats stats;
};

// One SBMP query for one robot: a path from start towards goal, fashioned into at most
// max_steps cardinal moves. `solved` false when no path was found; `stopped` when the search
// was cut off by the deadline (the planning call's budget is spent: the query gives up at once,
// without the fallbacks an unbounded one would try). A default Deadline is none.
struct SbmpResult {
  bool solved = false;
  MacroAction action;
  bool stopped = false;
};
using PlanFn = std::function<SbmpResult(const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                                        Rng& rng, int max_steps, const Deadline& deadline)>;

struct SolverOptions {
  double eta = 0.2;          // temperature (ROP-RaS3, Ref-Basic)
  int depth = 8;             // D: history nodes deeper than D are leaves (macro levels)
  int max_macro_steps = 10;  // cap on a macro action's primitive steps
  // Action progressive widening (ours, not in the paper): at most ceil(beta * N^alpha) macro
  // actions at a node visited N times, an existing one drawn by its reference weight at the
  // cap. Off, every visit samples the reference policy afresh, as Algorithm 2 is written (an
  // equal proposal still reuses its node).
  bool widening = true;
  double pw_beta = 6;
  double pw_alpha = 0.05;
  double ucb_c = 0;          // POMCP exploration constant; 0: |goal reward| / 4
  int rpomcp_actions = 6;    // R-POMCP: macro actions fixed per node
  int primitive_depth = 40;  // POMCP / Ref-Basic depth, in primitive steps
  // ROP-RaS3 / Ref-Basic leaves: a leaf's value v becomes v - kappa * H * |v|, H the normalised
  // entropy of the leaf's history node. 0 (the default) is Algorithm 2's state-only leaf;
  // > 0 makes a look-ahead that ends localised worth more than one that ends lost, which the
  // state-only value cannot see (it scores every particle as if its position were known).
  double leaf_entropy_weight = 0;
  // ROP-RaS3: where a new macro action is planned from. Algorithm 2 plans it from the
  // simulation's own state s, so the first simulations through a node try actions fitted to
  // their own hidden state: the tree credits a history with the hindsight of knowing it, and a
  // split belief looks as good as a known one. True: from another draw of the history's
  // particles (the belief at the root), so what the tree proposes depends on the history alone.
  bool macro_from_history = false;
  // ROP-RaS3: the share of macro-action proposals that are contact moves instead of SBMP paths:
  // every robot repeats one cardinal move (drawn uniformly) for max_macro_steps. A path ends at
  // a free target fitted to one particle, so the reference policy asks only by chance for what
  // localises a belief a few cells wide where no landmark is: pushing against a wall until every
  // particle has stopped at it (moves into walls are blocked alike in the model and in physics).
  // Ours, not in the paper; 0 (the default) proposes SBMP paths alone, as Algorithm 2 does.
  double contact_macro_prob = 0;
  // ROP-RaS3: the share of macro-action proposals that are aimed pushes, where the node's belief
  // allows one (MacroSampler::aimed_push): of the cardinal moves, the one that, repeated, stops
  // the node's particles against one wall and so narrows the belief along the wall's normal the
  // most. Unlike a contact move it is fitted to the history's particles, not to one drawn
  // blindly; where no push narrows the belief the proposal is the SBMP path. Ours, not in the
  // paper; 0 (the default) proposes SBMP paths alone.
  double aimed_push_prob = 0;
  // ROP-RaS3 / Ref-Basic: a history node visited N(h) < this many times backs up with the
  // temperature eta * N(h) / this instead of eta, so its V(h) lies between the visit-weighted
  // mean of its actions' Q (the reference policy's own value) and their soft maximum. Why: with
  // eta * Q spanning tens, Algorithm 2's backup is close to a maximum, and at a node of a few
  // visits each action's Q is one or two simulations, each from another particle, with a macro
  // action fitted to it; the maximum then picks the luckiest particle, so a node whose particles
  // are spread (a split belief) is valued as if the tree knew which one is true. Ours, not in
  // the paper; 0 (the default) is Algorithm 2's fixed eta.
  double soft_backup_visits = 0;
  // ROP-RaS3: V(h) is the mean of its actions' Q weighted by their visits, sum_a N(ha)
  // Q(ha) / N(h), as POMCP backs up, instead of Algorithm 2's soft maximum (1 / eta) log sum_a
  // (N(ha) / N(h)) exp(eta Q(ha)), its eta -> 0 end (soft_backup_visits then only tempers the soft
  // maximum that mean_backup_visits blends in). The root still chooses by log N(ha) + eta Q(ha);
  // Ref-Basic keeps the soft maximum (its visits follow its uniform reference, whose mean is a
  // random walk's value). Why: with eta Q spanning tens, the soft maximum is close to a maximum
  // over each action's few simulations, so a node is worth what its luckiest particle found; with
  // value_visits the visits already go to the actions of high Q, so their mean follows the best one
  // without that bias. Meant with value_visits: without them (or without widening) the visits are
  // the reference's draws, and their mean the reference policy's value; Algorithm 2 as written is
  // value_visits = false, mean_backup = false. Ours, not in the paper. The default since 2026-12-24
  // (measured in planner/README.md).
  bool mean_backup = true;
  // With mean_backup: a history node visited N(h) < this many times backs up as w * mean +
  // (1 - w) * Algorithm 2's soft maximum, w = N(h) / this. Why: at a node of few visits the
  // widening adds a fresh reference draw at almost every visit, so the mean of its actions is
  // a random continuation's value, and near danger zones under a spread belief every approach
  // then looks alike (Random3D #2: 9 of 30 with the mean everywhere, the agent circling short of
  // the goal); once the visits are several times the widening cap (7-9 actions), UCB1 has sent
  // them to the actions of high Q and their mean follows the best one. Ours, not in the paper;
  // 0 is the mean everywhere. The default 50 since 2026-12-24, a trade measured in
  // planner/README.md: Random3D #2 at 0.1 s 22 of 30 against 9, the Figure 1(b) maze worse (at
  // 0.1 s 23 against 26, 84 of 100 against 88 at 200 simulations), even over all paired runs.
  double mean_backup_visits = 50;
  // ROP-RaS3, at the widening cap: true spends the visit on the existing macro action with the
  // largest UCB1 score Q(ha) + c sqrt(log N(h) / N(ha)) (c as ucb_c), as R-POMCP does, instead
  // of drawing one in proportion to its reference weight (Ref-Basic samples its reference at
  // every visit, so this does not touch it). Why: drawn by reference weight, the visits follow
  // how often the reference proposed each action, whatever its value, so one action can get a
  // fifth of the simulations of another proposed more often, and the choice between them rests
  // on its few draws (planner/README.md's first-plan probe). Ours, not in the paper (Algorithm 2
  // visits as the reference draws, which false restores). The default since 2026-12-24: on the
  // Figure 1(b) maze 73 of 100 episodes against 56 at 200 simulations (exact McNemar p 0.012),
  // and at 1 s no episode lost that Algorithm 2's visits won (planner/README.md).
  bool value_visits = true;
  // ROP-RaS3 / Ref-Basic: a simulation that reaches a history node never visited before values
  // it with the leaf heuristic and stops there, as POMCP and R-POMCP do, so each simulation adds
  // one node (and asks the reference policy for at most one macro action below the root).
  // Algorithm 2 (false, the default) carries every simulation down to depth D, a new node at
  // each level, and values the state it reaches there: its return then rests on up to D macro
  // actions drawn for one hidden state, each one SBMP query. Ours, not in the paper.
  bool new_node_leaf = false;
  // ROP-RaS3: when a new macro action joins a node, it is first scored on this many draws of the
  // node's belief (the root's weighted particles, a node's kept ones): each draw goes through the
  // macro action in the model (slips, walls, danger zones) and is valued by the leaf heuristic
  // where it ends, and the draws' mean becomes a prior on Q(ha) counted as action_probe_visits
  // visits (RefActionNode::prior_q). Why: without it an action's first estimate is one
  // simulation from one particle, with a macro action fitted to that particle, so at a node of
  // few visits the choice between actions rests on which particle each drew. The probes cost a
  // macro step and a leaf value each, not an SBMP query, but in Random3D that is much of a
  // simulation (sims/plan at 0.1 s: #1 1,399 against 2,549). Ours, not in the paper; 0 is none
  // (`--set action_probes=0` gives the planner of before). The default since 2026-12-24, 4
  // probes counted as 1 visit (planner/README.md): at the paper's 1 s the Figure 1(b) maze 30 of
  // 30 against 28 and Random3D #2 (uniform) 24 of 30 against 16 (p 0.039), the targets the
  // planner without them missed; at 0.1 s the maze 55 of 60 against 46 (two runs, p 0.064) but
  // Random3D even (95 of 120 against 94) and at 200 simulations the maze 82 of 100 against 84.
  // Counted as 4 visits: worse on Random3D #2.
  int action_probes = 4;
  // The visits the probes' mean counts as in Q(ha); 0: as many as action_probes.
  double action_probe_visits = 1;
};

// The UCB1 exploration constant of R-POMCP, POMCP and ROP-RaS3's value visits: ucb_c, or
// |goal reward| / 4 when it is 0, so the bonus is on the scale of the task's rewards.
inline double exploration_constant(const SolverOptions& o, const pomdp::Model& model) {
  return o.ucb_c > 0 ? o.ucb_c : std::abs(model.params().goal_reward) / 4;
}

// What a solver plans with: all shared, read-only, and outliving the solver.
// When a tree node works out its own uncertainty from its particles (ROP-RaS3's rule, the
// POMCPs' too): nodes with fewer than kUncertaintyParticles take their parent's (a handful of
// particles says little about the spread of the belief they sample), and a node recomputes it
// once its particles have grown by a quarter since the last time (every visit adds one), which
// keeps the cost linear in the visits. `last`: the particles at the last computation, 0 if none.
inline constexpr std::size_t kUncertaintyParticles = 16;
inline bool uncertainty_due(std::size_t particles, std::size_t last) {
  return particles >= kUncertaintyParticles && double(particles) >= 1.25 * double(last);
}

struct SolverContext {
  const pomdp::Model* model = nullptr;
  PlanFn sbmp;
  std::shared_ptr<const heuristics::ValueHeuristic> value;
  std::shared_ptr<const heuristics::TargetSampler> targets;
  // How unsure a node's particles are (the entropy heuristic's H, the leaf entropy weight's H).
  pomdp::Uncertainty uncertainty;
};

class Solver {
 public:
  virtual ~Solver() = default;
  virtual std::string name() const = 0;
  virtual Plan plan(const pomdp::ParticleBelief& belief, const Budget& budget,
                    std::uint64_t seed) = 0;
};

// "rop" (ROP-RaS3), "bvamp", "refbasic", "pomcp", "rpomcp". Throws std::invalid_argument
// listing the valid names when `name` is not one, or when the context is incomplete.
std::unique_ptr<Solver> make_solver(const std::string& name, const SolverContext& context,
                                    const SolverOptions& options = {});
const std::vector<std::string>& solver_names();

}  // namespace ropras3::planner::solvers
