// MacroSampler: SampleMacroActionSBMP of Algorithm 2. From a sampled particle it asks the
// sampling heuristic for one target per robot, plans each robot's path with the SBMP and
// fashions the joint macro action from the paths.
//
// A team's macro action is as long as its longest robot path (capped at max_steps); a robot
// whose path is shorter then moves back and forth by its last move's axis around its target
// (the vocabulary has no "stay"). An SBMP failure, or a path of no moves (the robot already at
// its target: not a failure), gives that robot one random primitive move instead, so every
// call returns a usable macro action.
//
// With contact_prob > 0 (SolverOptions::contact_macro_prob), a proposal is instead, with that
// probability, a contact move: each robot repeats one uniformly drawn cardinal move for
// max_steps, which ends against a wall for every particle that has one that near.
//
// aimed_push (SolverOptions::aimed_push_prob) sees a node's particles instead of one: of the
// cardinal moves it proposes the one that, repeated, narrows the belief most along its own axis
// (every particle stopped by the same wall), or none where no push does.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "planner/heuristics/targets.h"
#include "planner/pomdp/model.h"
#include "planner/solvers/solver.h"

namespace ropras3::planner::solvers {

class MacroSampler {
 public:
  MacroSampler(const pomdp::Model& model, const heuristics::TargetSampler& targets, PlanFn sbmp,
               int max_steps, double contact_prob = 0);
  // Every SBMP query is given `deadline` (the planning call's); one it stops counts as a failure
  // and in stats.sbmp_stopped. The solvers decide whether to sample at all past it.
  MacroAction sample(const pomdp::State& s, double entropy, Rng& rng, PlanStats& stats,
                     const Deadline& deadline) const;
  // A joint action of one random primitive move per robot.
  MacroAction random_primitive(Rng& rng) const;
  // From `particles` (draws from a node's belief): the cardinal move that, repeated k <=
  // max_steps times, narrows the belief's standard deviation along the move's axis the most per
  // step, to at most half of what it was, with no particle ending in a danger zone on the way;
  // repeated those k times. None for a robot team, for fewer than kMinPushParticles particles,
  // or when no move does that (a belief already within a step along the axis, no wall near).
  // The particles are run through the model, slips included, on `rng`.
  std::optional<MacroAction> aimed_push(std::span<const pomdp::State> particles, Rng& rng) const;
  static constexpr std::size_t kMinPushParticles = 16;

 private:
  // A joint action of one random cardinal move per robot, each repeated max_steps times.
  MacroAction contact_move(Rng& rng) const;
  const pomdp::Model& model_;
  const heuristics::TargetSampler& targets_;
  PlanFn sbmp_;
  int max_steps_;
  double contact_prob_;
};

}  // namespace ropras3::planner::solvers
