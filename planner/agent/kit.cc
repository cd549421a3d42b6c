#include "planner/agent/kit.h"

#include <fmt/format.h>

#include <stdexcept>

#include "planner/agent/keepout.h"
#include "planner/scenarios/scenario.h"

namespace ropras3::planner::agent {

PlannerKit::PlannerKit(const Scene& scene, pomdp::FreeSpace free, solvers::PlanFn sbmp,
                       KitOptions options)
    : scenario_(&scenarios::find(scene.params.scenario)) {
  model_ = scenario_->make_model(scene, free);
  const pomdp::Model& m = *model_;
  std::string kind = options.heuristic;
  if (kind.empty()) kind = scenario_->default_heuristic();
  context_.model = model_.get();
  context_.sbmp = std::move(sbmp);
  context_.uncertainty = pomdp::Uncertainty::for_model(m);
  context_.uncertainty.measure = options.uncertainty;
  // The world (or run --set) may choose the measure: 0 spread, 1 the normalised entropy.
  if (const auto it = m.params().extra.find("uncertainty_measure"); it != m.params().extra.end())
    context_.uncertainty.measure = m.params().extra_or("uncertainty_measure", 0, 0, 1, true) != 0
                                       ? pomdp::Uncertainty::Measure::Entropy
                                       : pomdp::Uncertainty::Measure::Spread;
  scenarios::LeafSpaces spaces;
  spaces.reference = options.keepout_danger ? keepout_free_space(m.scene(), free) : free;
  heuristics::TargetOptions targets = options.targets;
  targets.intercept_prob = m.params().extra_or("intercept_prob", targets.intercept_prob, 0, 1);
  context_.targets =
      std::make_shared<heuristics::TargetSampler>(m, spaces.reference, kind, targets);
  // The keep-out band: the cells beside a danger zone, outside it (distance_field.h fills them
  // in through this space). (`keepout_band` 0: band cells stay unreachable, the old
  // behaviour, for ablations.)
  if (scenario_->leaf_reads_band() && options.keepout_danger &&
      m.params().extra_or("keepout_band", 1, 0, 1, true))
    spaces.band = keepout_free_space(m.scene(), free, 0.0);

  scenarios::LeafValue leaf = scenario_->leaf_value(m, spaces);
  field_ = std::move(leaf.field);
  via_field_ = std::move(leaf.via_field);
  if (leaf.value) {
    context_.value = std::move(leaf.value);
  } else {
    auto distance =
        std::make_shared<heuristics::GoalDistanceValue>(m, leaf.moves, leaf.horizon_reward);
    // The world (or run --set) may ask for the rollout: leaf_rollout_steps > 0.
    const int rollout_steps = int(m.params().extra_or(
        "leaf_rollout_steps", options.rollout ? options.rollout_steps : 0, 0, 100000, true));
    // leaf_rollout_anchor 1: the rollout is steered by another particle of the leaf's history
    // (heuristics::BeliefRolloutValue) instead of by the state itself.
    const bool anchored = m.params().extra_or("leaf_rollout_anchor", 0, 0, 1, true) != 0;
    if (rollout_steps > 0 && anchored)
      context_.value =
          std::make_shared<heuristics::BeliefRolloutValue>(m, leaf.moves, distance, rollout_steps);
    else if (rollout_steps > 0)
      context_.value =
          std::make_shared<heuristics::RolloutValue>(m, leaf.moves, distance, rollout_steps);
    else if (leaf.via_landmark && m.params().extra_or("leaf_landmark_detour", 0, 0, 1, true) != 0)
      // An unsure leaf is worth the way to the goal by a landmark (LandmarkDetourValue).
      context_.value =
          std::make_shared<heuristics::LandmarkDetourValue>(distance, leaf.via_landmark);
    else
      context_.value = distance;
  }
}

solvers::SolverOptions PlannerKit::default_options() const {
  solvers::SolverOptions o = scenario_->default_options();
  // World-file overrides (<custom> numerics), so a scenario is tuned without recompiling.
  const TaskParams& p = model_->scene().params;
  o.depth = int(p.extra_or("tree_depth", o.depth, 1, 1000, true));
  o.max_macro_steps = int(p.extra_or("max_macro_steps", o.max_macro_steps, 1, 10000, true));
  o.leaf_entropy_weight = p.extra_or("leaf_entropy_weight", o.leaf_entropy_weight, 0, 1);
  o.soft_backup_visits = p.extra_or("soft_backup_visits", o.soft_backup_visits, 0, 1e9);
  o.widening = p.extra_or("progressive_widening", o.widening ? 1 : 0, 0, 1, true) != 0;
  o.macro_from_history =
      p.extra_or("macro_from_history", o.macro_from_history ? 1 : 0, 0, 1, true) != 0;
  o.contact_macro_prob = p.extra_or("contact_macros", o.contact_macro_prob, 0, 1);
  o.aimed_push_prob = p.extra_or("aimed_pushes", o.aimed_push_prob, 0, 1);
  o.value_visits = p.extra_or("value_visits", o.value_visits ? 1 : 0, 0, 1, true) != 0;
  o.mean_backup = p.extra_or("mean_backup", o.mean_backup ? 1 : 0, 0, 1, true) != 0;
  o.mean_backup_visits = p.extra_or("mean_backup_visits", o.mean_backup_visits, 0, 1e9);
  o.new_node_leaf = p.extra_or("new_node_leaf", o.new_node_leaf ? 1 : 0, 0, 1, true) != 0;
  o.action_probes = int(p.extra_or("action_probes", o.action_probes, 0, 10000, true));
  o.action_probe_visits = p.extra_or("action_probe_visits", o.action_probe_visits, 0, 1e6);
  return o;
}

std::unique_ptr<solvers::Solver> PlannerKit::make_solver(const std::string& name) const {
  return make_solver(name, default_options());
}

std::unique_ptr<solvers::Solver> PlannerKit::make_solver(const std::string& name,
                                                         const solvers::SolverOptions& o) const {
  return solvers::make_solver(name, context_, o);
}

pomdp::ParticleBelief PlannerKit::initial_belief(std::size_t particles, Rng& rng) const {
  return pomdp::ParticleBelief::initial(*model_, particles, rng);
}

}  // namespace ropras3::planner::agent
