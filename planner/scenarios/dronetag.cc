// Multi-Drone Tag: four drones chase a target that flees; capture ends the episode. Its leaf
// value is the capture reward discounted by an estimate of the steps to an interception
// (dronetag_values.h), and its default sampling heuristic sends the nearest drone at the target.
#include "planner/scenarios/dronetag_model.h"
#include "planner/scenarios/dronetag_values.h"
#include "planner/scenarios/scenario.h"

namespace ropras3::planner::scenarios {
namespace {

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
    // Macro actions of up to 10 moves. The paper gives no length; it ends a run after 40 steps
    // and reports 171-390 primitive steps a run, which 40 calls of 5 moves cannot reach. With 5
    // the 40 calls bought at most 200 moves, too few to sweep the arena for a target that was
    // never sensed (planner/README.md).
    o.max_macro_steps = 10;
    o.primitive_depth = 20;
    return o;
  }
  LeafValue leaf_value(const pomdp::Model& m, const LeafSpaces&) const override {
    LeafValue leaf;
    // capture_leaf 1 (the default): the interception estimate under the target's rules
    // (PursuitValue); 0: the stationary-target estimate it replaced, kept to compare.
    if (m.params().extra_or("capture_leaf", 1, 0, 1, true) != 0)
      leaf.value = std::make_shared<PursuitValue>(m);
    else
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
