// Light-Dark: noise-free moves in an 8 x 8 box, position readings only in the light stripe,
// a goal drawn per episode. Its leaf value is the Manhattan distance to the goal.
#include <cmath>

#include "planner/scenarios/lightdark_model.h"
#include "planner/scenarios/lightdark_rules.h"
#include "planner/scenarios/scenario.h"

namespace ropras3::planner::scenarios {
namespace {

// Light-Dark's moves to its goal: the Manhattan distance to within the goal radius, in steps.
heuristics::MovesToGoal lightdark_moves_to_goal(const pomdp::Model& model) {
  const auto& ld = static_cast<const scenarios::LightDarkModel&>(model);
  const Eigen::Vector2d goal = ld.episode().goal;
  const double step = model.params().step_size;
  const double radius = rules::LightDarkRules::from_params(model.params()).goal_radius;
  return [goal, step, radius](const Eigen::Vector3d& p) {
    const double manhattan = std::abs(p.x() - goal.x()) + std::abs(p.y() - goal.y());
    // Within the radius the goal is reached; the last move only has to cross its edge.
    return std::ceil(std::max(0.0, manhattan - radius) / step);
  };
}

class LightDark final : public Scenario {
 public:
  std::string name() const override { return "lightdark"; }
  WorldNeeds needs() const override {
    return {false, {RegionKind::Goal, RegionKind::Spawn, RegionKind::Light}};
  }
  std::unique_ptr<pomdp::Model> make_model(const Scene& scene,
                                           const pomdp::FreeSpace&) const override {
    return std::make_unique<LightDarkModel>(scene);
  }
  solvers::SolverOptions default_options() const override {
    solvers::SolverOptions o;
    o.depth = 4;
    o.max_macro_steps = 8;
    o.primitive_depth = 30;
    return o;
  }
  LeafValue leaf_value(const pomdp::Model& m, const LeafSpaces&) const override {
    LeafValue leaf;
    leaf.moves = lightdark_moves_to_goal(m);
    leaf.horizon_reward = static_cast<const LightDarkModel&>(m).horizon_reward();
    return leaf;
  }
};

}  // namespace

const Scenario& lightdark() {
  static const LightDark scenario;
  return scenario;
}

}  // namespace ropras3::planner::scenarios
