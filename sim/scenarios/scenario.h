// sim::scenarios::Scenario: what the simulator knows of one scenario family, in one object
// registered once under the world file's `scenario` name: its part in the ground truth (the
// environment's hooks: the episode's layout, the slip, props such as Drone Tag's target), how
// an episode's end is named, what the record keeps of the layout, the camera that frames its
// worlds and its default planning time. Its planner half (planner/scenarios/) has the same
// name; nothing else in sim/ tells scenarios apart.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "planner/pomdp/model.h"
#include "planner/scenarios/scenario.h"
#include "planner/scene.h"
#include "sim/physics/environment.h"
#include "sim/render/camera.h"
#include "sim/world/world.h"

namespace ropras3::sim::scenarios {

// How an episode ended: "goal", "danger", "captured", "timeout", "unfinished".
struct Outcome {
  std::string name;
  bool success = false;
};

class Scenario : public physics::ScenarioPhysics {
 public:
  virtual std::string name() const = 0;
  // The planner's half of the scenario (the same name).
  const planner::scenarios::Scenario& planning() const;

  // How an episode that reached a terminal state ended. The default judges robot 0's final
  // position: in a goal, in a danger zone, else the horizon ran out.
  virtual Outcome outcome(const planner::pomdp::Model& model, const planner::pomdp::State& final,
                          double last_reward) const;
  // What the episode's record keeps of the layout drawn for it (null: nothing).
  virtual nlohmann::json layout(const planner::Scene&) const { return nullptr; }
  // The camera preset `--camera auto` stands for in a world (scene) of this scenario.
  virtual render::CameraPreset camera(const planner::Scene& scene) const = 0;
  // What a top-down view of an episode frames (unset: the whole world).
  virtual std::optional<render::Extent> camera_focus(const planner::Scene&) const {
    return std::nullopt;
  }
  // Planning seconds per call when no flag says (a world's <custom> plan_seconds overrides).
  virtual double plan_seconds() const { return 1.0; }
};

// The scenario registered under `name`; throws std::invalid_argument listing the valid names.
const Scenario& find(const std::string& name);
// The scenario of a loaded world.
const Scenario& of(const world::World& world);

// Seconds per planning call in `world`: its <custom> plan_seconds, else its scenario's default.
// Throws std::invalid_argument naming the file and entry when the entry is out of range.
double plan_seconds(const world::World& world);
// `preset`, or for CameraPreset::Auto the preset the scene's scenario frames it with.
render::CameraPreset camera_for(const planner::Scene& scene, render::CameraPreset preset);
// What the scene's scenario wants a top-down view to frame (Scenario::camera_focus).
std::optional<render::Extent> camera_focus(const planner::Scene& scene);

}  // namespace ropras3::sim::scenarios
