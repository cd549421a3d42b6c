// Multi-Drone Tag: four drones chase a target that flees; capture ends the episode. Its leaf
// value is the capture reward discounted by the closest drone's steps to the target, and its
// default sampling heuristic sends the nearest drone at the target.
#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/scenarios/dronetag_model.h"
#include "planner/scenarios/scenario.h"

namespace ropras3::planner::scenarios {
namespace {

// Drone Tag: the capture reward discounted by the steps the closest drone needs to come within
// capture radius (distance / step, the target standing still), minus the step costs.
class CaptureValue final : public heuristics::ValueHeuristic {
 public:
  explicit CaptureValue(const pomdp::Model& model);
  double value(const pomdp::State& s, Rng& rng) const override;

 private:
  const pomdp::Model& model_;
};

CaptureValue::CaptureValue(const pomdp::Model& model) : model_(model) {}

double CaptureValue::value(const pomdp::State& s, Rng&) const {
  using heuristics::geometric;
  if (s.terminal) return 0;
  const auto& dt = static_cast<const scenarios::DroneTagModel&>(model_);
  const auto& r = dt.rules();
  const Eigen::Vector3d target = dt.target_position(s);
  double dmin = std::numeric_limits<double>::infinity();
  for (int i = 0; i < dt.robots(); ++i)
    dmin = std::min(dmin, (dt.robot_position(s, i) - target).norm());
  const double k = std::ceil(std::max(0.0, dmin - r.capture_radius) / r.step);
  const int remaining = std::max(0, model_.params().max_steps - s.t);
  const double g = model_.discount();
  const double steps = model_.params().step_reward;
  if (k > remaining) return steps * geometric(g, remaining);
  return steps * geometric(g, std::max(k, 1.0)) +
         std::pow(g, std::max(k - 1, 0.0)) * r.capture_reward;
}

class DroneTag final : public Scenario {
 public:
  std::string name() const override { return "dronetag"; }
  WorldNeeds needs() const override { return {true, {}}; }
  std::unique_ptr<pomdp::Model> make_model(const Scene& scene,
                                           const pomdp::FreeSpace& free) const override {
    return std::make_unique<DroneTagModel>(scene, free);
  }
  std::string default_heuristic() const override { return "drone"; }
  solvers::SolverOptions default_options() const override {
    solvers::SolverOptions o;
    o.depth = 4;
    o.max_macro_steps = 5;
    o.primitive_depth = 20;
    return o;
  }
  LeafValue leaf_value(const pomdp::Model& m, const pomdp::FreeSpace&) const override {
    LeafValue leaf;
    leaf.value = std::make_shared<CaptureValue>(m);
    return leaf;
  }
};

}  // namespace

const Scenario& dronetag() {
  static const DroneTag scenario;
  return scenario;
}

}  // namespace ropras3::planner::scenarios
