#include "planner/agent/kit.h"

#include <fmt/format.h>

#include <stdexcept>

#include "planner/agent/keepout.h"
#include "planner/scenarios/lightdark_model.h"

namespace ropras3::planner::agent {

PlannerKit::PlannerKit(const Scene& scene, pomdp::FreeSpace free, solvers::PlanFn sbmp,
                       KitOptions options) {
  model_ = pomdp::make_model(scene, free);
  const pomdp::Model& m = *model_;
  std::string kind = options.heuristic;
  if (kind.empty()) kind = m.name() == "dronetag" ? "drone" : "entropy";
  context_.model = model_.get();
  context_.sbmp = std::move(sbmp);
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
    field_ =
        std::make_unique<heuristics::DistanceField>(m.scene(), anchor, reference_free.step_valid);
    const heuristics::DistanceField* f = field_.get();
    moves = [f](const Eigen::Vector3d& p) { return f->moves_to_goal(p); };
  } else if (m.name() == "lightdark") {
    moves = heuristics::lightdark_moves_to_goal(m);
    horizon_reward = static_cast<const scenarios::LightDarkModel&>(m).horizon_reward();
  }
  if (m.name() == "dronetag") {
    context_.value = std::make_shared<heuristics::CaptureValue>(m);
  } else {
    auto distance = std::make_shared<heuristics::GoalDistanceValue>(m, moves, horizon_reward);
    if (options.rollout)
      context_.value =
          std::make_shared<heuristics::RolloutValue>(m, moves, distance, options.rollout_steps);
    else
      context_.value = distance;
  }
}

solvers::SolverOptions PlannerKit::default_options() const {
  solvers::SolverOptions o;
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
