// Multi-Drone Tag in MuJoCo: the target is a mocap body placed at the true start, moved by its
// scripted rule after the drones move (the rule the model predicts with), and read back into
// the true state. An episode ends captured or timed out; the arena is framed wide.
#include "planner/scenarios/dronetag_model.h"
#include "sim/scenarios/scenario.h"

namespace ropras3::sim::scenarios {
namespace {
namespace rules = planner::scenarios::rules;
using planner::scenarios::DroneTagModel;

const DroneTagModel& tag_model(const planner::pomdp::Model& model) {
  return dynamic_cast<const DroneTagModel&>(model);
}

class DroneTag final : public Scenario {
 public:
  std::string name() const override { return "dronetag"; }

  void place_props(physics::PhysicsRobots& physics, const planner::pomdp::Model& model,
                   const planner::pomdp::State& s) const override {
    physics.set_target(tag_model(model).target_position(s));
  }

  void move_props(physics::PhysicsRobots& physics, const planner::Scene& scene,
                  const planner::pomdp::Model& model, planner::Rng& rng) const override {
    // The target answers the drones' new positions, by the same rule the model predicts with.
    const std::vector<Eigen::Vector3d> drones = physics.positions();
    const auto tag_rules = rules::DroneTagRules::from_scene(scene);
    const Eigen::Vector3d next = rules::target_step(tag_rules, physics.target(), drones, rng,
                                                    tag_model(model).free_space().valid);
    physics.set_target(next);
  }

  void read_props(const physics::PhysicsRobots& physics, const planner::pomdp::Model& model,
                  planner::pomdp::State& s) const override {
    tag_model(model).set_target_position(s, physics.target());
  }

  Outcome outcome(const planner::pomdp::Model&, const planner::pomdp::State&,
                  double last_reward) const override {
    return last_reward > 0 ? Outcome{"captured", true} : Outcome{"timeout", false};
  }

  render::CameraPreset camera(const planner::Scene&) const override {
    return render::CameraPreset::Wide;
  }
};

}  // namespace

const Scenario& dronetag() {
  static const DroneTag scenario;
  return scenario;
}

}  // namespace ropras3::sim::scenarios
