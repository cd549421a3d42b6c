// PlannerKit: everything the solvers of one scene share, built once and read-only after:
// the generative model, the leaf value (with its distance field where the scenario has one)
// and the sampling heuristic, each as the scene's scenario (planner/scenarios/) says. Episode
// threads share one kit and each makes its own solver from it.
//
//   // the motion core's checks, and RRT-Connect on keepout_scene(scene) as the SBMP
//   agent::MotionWiring w = agent::wire_motion(scene, motion::reference_settings(scene));
//   agent::PlannerKit kit(scene, w.free, w.sbmp, {.heuristic = "entropy"});
//   auto solver = kit.make_solver("rop");             // one per thread
//   auto belief = kit.initial_belief(1000, rng);
//   auto plan = solver->plan(belief, solvers::Budget::time(1.0), seed);
#pragma once

#include <memory>
#include <string>

#include "planner/heuristics/distance_field.h"
#include "planner/scenarios/scenario.h"
#include "planner/solvers/solver.h"

namespace ropras3::planner::agent {

struct KitOptions {
  // Sampling heuristic: uniform | distance | entropy | drone; empty: the scenario's default.
  std::string heuristic;
  heuristics::TargetOptions targets;
  bool rollout = false;  // leaf value by a greedy rollout down the moves to the goal first
  int rollout_steps = 20;
  // Danger zones are keep-out space for the distance field and the sampling heuristic (see
  // keepout.h; give the SBMP keepout_scene(scene) too).
  bool keepout_danger = true;
  // The entropy heuristic's measure of a belief's uncertainty (pomdp::Uncertainty; its radius
  // comes from the world's localisation_radius, default two steps).
  pomdp::Uncertainty::Measure uncertainty = pomdp::Uncertainty::Measure::Spread;
};

class PlannerKit {
 public:
  // Throws std::invalid_argument (from the model, heuristic or field) when the scene does not
  // fit its scenario.
  PlannerKit(const Scene& scene, pomdp::FreeSpace free, solvers::PlanFn sbmp,
             KitOptions options = {});

  const pomdp::Model& model() const { return *model_; }
  const heuristics::DistanceField* distance_field() const { return field_.get(); }
  const solvers::SolverContext& context() const { return context_; }
  const std::string& heuristic() const { return context_.targets->kind(); }
  // The scenario's default solver options (depth, macro length; the paper's eta and widening).
  solvers::SolverOptions default_options() const;
  std::unique_ptr<solvers::Solver> make_solver(const std::string& name) const;
  std::unique_ptr<solvers::Solver> make_solver(const std::string& name,
                                               const solvers::SolverOptions& o) const;
  pomdp::ParticleBelief initial_belief(std::size_t particles, Rng& rng) const;

 private:
  const scenarios::Scenario* scenario_;  // the scene's (planner/scenarios/)
  std::unique_ptr<pomdp::Model> model_;
  std::unique_ptr<heuristics::DistanceField> field_;
  std::unique_ptr<heuristics::DistanceField> via_field_;  // read by a LandmarkDetourValue leaf
  solvers::SolverContext context_;
};

}  // namespace ropras3::planner::agent
