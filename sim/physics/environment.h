// sim::Environment: the ground truth of one episode in one MuJoCo world.
//
// The agent's model (planner::pomdp::Model) predicts; the environment decides. A commanded
// primitive action gets its slip drawn here (the scenario's rule), becomes waypoints for the
// position actuators, and physics runs until the bodies settle, so contacts really stop the
// robot. The true state is read back from MuJoCo's bodies, and the observation, reward and
// termination are computed from it with the scenario's rules (Model::arrive on the true state).
// The Drone Tag target is a mocap body moved by its scripted rule after the drones move.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "planner/pomdp/model.h"
#include "planner/random.h"
#include "planner/scene.h"
#include "sim/physics/robots.h"
#include "sim/world/world.h"

namespace ropras3::sim::physics {

// What one primitive step did in the world.
struct TrueStep {
  planner::pomdp::State state;      // the true state reached (positions from MuJoCo)
  planner::pomdp::Observation obs;  // what the agent senses there
  double reward = 0;
  bool terminal = false;
  std::vector<planner::Move> actual;  // the moves actually attempted (after slip)
  std::vector<bool> blocked;          // per robot: contacts (or the map's edge) stopped it
};

class Environment {
 public:
  explicit Environment(const world::World& world, SettleSettings settle = {});

  // The episode's scene, drawn with `rng`: the world's scene, except Light-Dark, whose stripe,
  // goal and start mean are drawn per episode (SCENARIOS.md) and moved in MuJoCo too.
  planner::Scene draw_scene(planner::Rng& rng);

  // Begin the episode against `model` (built from draw_scene's scene): the true start is a
  // draw from the model's initial belief, placed in MuJoCo at rest.
  void reset(const planner::pomdp::Model& model, planner::Rng& rng);

  // Execute one joint primitive action (one move per robot).
  TrueStep step(std::span<const planner::Move> intended, planner::Rng& rng,
                const SubstepCallback& on_substep = {});

  const planner::pomdp::State& state() const { return state_; }
  // The episode's scene as drawn; tests and what-if runs may change its parameters (e.g. turn
  // the slip off) between draw_scene() and step().
  planner::Scene& scene() { return scene_; }
  const world::World& world() const { return world_; }
  PhysicsRobots& physics() { return physics_; }
  const mjData* data() const { return physics_.data(); }
  // The model the episode runs on (the world's, or Light-Dark's per-episode copy).
  const mjModel* model() const { return physics_.model(); }

 private:
  planner::pomdp::State read_state() const;
  bool in_bounds(const Eigen::Vector3d& p) const;

  struct ModelDeleter {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
  };
  const world::World& world_;
  std::unique_ptr<mjModel, ModelDeleter> episode_model_;  // Light-Dark: sites moved
  PhysicsRobots physics_;
  planner::Scene scene_;
  const planner::pomdp::Model* model_ = nullptr;
  planner::pomdp::State state_;
};

}  // namespace ropras3::sim::physics
