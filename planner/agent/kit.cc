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
  const pomdp::FreeSpace reference_free =
      options.keepout_danger ? keepout_free_space(m.scene(), free) : free;
  context_.targets =
      std::make_shared<heuristics::TargetSampler>(m, reference_free, kind, options.targets);

  scenarios::LeafValue leaf = scenario_->leaf_value(m, reference_free);
  field_ = std::move(leaf.field);
  if (leaf.value) {
    context_.value = std::move(leaf.value);
  } else {
    auto distance =
        std::make_shared<heuristics::GoalDistanceValue>(m, leaf.moves, leaf.horizon_reward);
    if (options.rollout)
      context_.value = std::make_shared<heuristics::RolloutValue>(m, leaf.moves, distance,
                                                                  options.rollout_steps);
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
