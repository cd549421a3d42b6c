// Navigation (Maze2D, Random3D) in MuJoCo: the slip is drawn here, by the scenario's rule,
// before the move goes to the actuators. Maze2D is framed from above, a 3-D robot followed.
#include "planner/pomdp/rules.h"
#include "sim/scenarios/scenario.h"

namespace ropras3::sim::scenarios {
namespace {

class Navigation final : public Scenario {
 public:
  std::string name() const override { return "navigation"; }

  void slip(std::vector<planner::Move>& moves, const planner::pomdp::Model& model,
            const planner::TaskParams& params, planner::Rng& rng) const override {
    for (auto& m : moves)
      m = planner::pomdp::rules::draw_slip(m, model.robot_dims(), params.slip_prob, rng);
  }

  render::CameraPreset camera(const planner::Scene&) const override {
    // Following the robot: a top view of a 50 m maze shows a 3 px robot and sub-pixel particles.
    return render::CameraPreset::Follow;
  }
};

}  // namespace

const Scenario& navigation() {
  static const Navigation scenario;
  return scenario;
}

}  // namespace ropras3::sim::scenarios
