#include "planner/solvers/kit.h"

#include <fmt/format.h>

#include <stdexcept>

#include "planner/pomdp/lightdark_model.h"
#include "planner/solvers/keepout.h"

namespace ropras3::planner::solvers {

PlannerKit::PlannerKit(const Scene& scene, pomdp::FreeSpace free, PlanFn sbmp, KitOptions options) {
  model_ = pomdp::make_model(scene, free);
  const pomdp::Model& m = *model_;
  std::string kind = options.heuristic;
  if (kind.empty()) kind = m.name() == "dronetag" ? "drone" : "entropy";
  context_.model = model_.get();
  context_.sbmp = std::move(sbmp);
  context_.uncertainty = pomdp::Uncertainty::for_model(m);
  context_.uncertainty.measure = options.uncertainty;
  // The world (or run --set) may choose the measure: 0 spread, 1 the normalised entropy.
  if (const auto it = m.params().extra.find("uncertainty_measure"); it != m.params().extra.end())
    context_.uncertainty.measure = m.params().extra_or("uncertainty_measure", 0, 0, 1, true) != 0
                                       ? pomdp::Uncertainty::Measure::Entropy
                                       : pomdp::Uncertainty::Measure::Spread;
  const pomdp::FreeSpace reference_free =
      options.keepout_danger ? keepout_free_space(m.scene(), free) : free;
  context_.targets =
      std::make_shared<heuristics::TargetSampler>(m, reference_free, kind, options.targets);

  heuristics::MovesToGoal moves;
  double horizon_reward = 0;
  if (m.name() == "navigation") {
    const auto spawns = m.scene().regions_of(RegionKind::Spawn);
    Eigen::Vector3d anchor = spawns.front()->center;
    if (m.robot_dims() == 2) anchor.z() = m.scene().robot.fixed_z;
    // Keep-out band cells are filled in through the danger-free space (distance_field.h).
    // (`keepout_band` 0: band cells stay unreachable, the old behaviour, for ablations.)
    const bool fill = options.keepout_danger && m.params().extra_or("keepout_band", 1, 0, 1, true);
    const pomdp::FreeSpace danger_free =
        fill ? keepout_free_space(m.scene(), free, 0.0) : pomdp::FreeSpace{};
    field_ = std::make_unique<heuristics::DistanceField>(
        m.scene(), anchor, reference_free.step_valid, danger_free.step_valid);
    const heuristics::DistanceField* f = field_.get();
    moves = [f](const Eigen::Vector3d& p) { return f->moves_to_goal(p); };
  } else if (m.name() == "lightdark") {
    moves = heuristics::lightdark_moves_to_goal(m);
    horizon_reward = static_cast<const pomdp::LightDarkModel&>(m).horizon_reward();
  }
  if (m.name() == "dronetag") {
    // capture_leaf 1 (the default): the interception estimate under the target's rules
    // (heuristics/value.h); 0: the stationary-target estimate it replaced, kept to compare.
    if (m.params().extra_or("capture_leaf", 1, 0, 1, true) != 0)
      context_.value = std::make_shared<heuristics::PursuitValue>(m);
    else
      context_.value = std::make_shared<heuristics::CaptureValue>(m);
  } else {
    auto distance = std::make_shared<heuristics::GoalDistanceValue>(m, moves, horizon_reward);
    // The world (or run --set) may ask for the rollout: leaf_rollout_steps > 0.
    const int rollout_steps = int(m.params().extra_or(
        "leaf_rollout_steps", options.rollout ? options.rollout_steps : 0, 0, 100000, true));
    if (rollout_steps > 0)
      context_.value =
          std::make_shared<heuristics::RolloutValue>(m, moves, distance, rollout_steps);
    else
      context_.value = distance;
  }
}

SolverOptions PlannerKit::default_options() const {
  SolverOptions o;
  const std::string& n = model_->name();
  if (n == "lightdark") {
    o.depth = 4;
    o.max_macro_steps = 8;
    o.primitive_depth = 30;
  } else if (n == "navigation") {
    o.depth = 6;
    o.max_macro_steps = 10;
    o.primitive_depth = 40;
  } else {
    o.depth = 4;
    o.max_macro_steps = 5;
    o.primitive_depth = 20;
  }
  // World-file overrides (<custom> numerics), so a scenario is tuned without recompiling.
  const TaskParams& p = model_->scene().params;
  o.depth = int(p.extra_or("tree_depth", o.depth, 1, 1000, true));
  o.max_macro_steps = int(p.extra_or("max_macro_steps", o.max_macro_steps, 1, 10000, true));
  o.leaf_entropy_weight = p.extra_or("leaf_entropy_weight", o.leaf_entropy_weight, 0, 1);
  o.widening = p.extra_or("progressive_widening", o.widening ? 1 : 0, 0, 1, true) != 0;
  return o;
}

std::unique_ptr<Solver> PlannerKit::make_solver(const std::string& name) const {
  return make_solver(name, default_options());
}

std::unique_ptr<Solver> PlannerKit::make_solver(const std::string& name,
                                                const SolverOptions& o) const {
  return solvers::make_solver(name, context_, o);
}

pomdp::ParticleBelief PlannerKit::initial_belief(std::size_t particles, Rng& rng) const {
  return pomdp::ParticleBelief::initial(*model_, particles, rng);
}

}  // namespace ropras3::planner::solvers
