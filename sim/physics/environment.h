// sim::Environment: the ground truth of one episode in one MuJoCo world.
//
// The agent's model (planner::pomdp::Model) predicts; the environment decides. A commanded
// primitive action gets its slip drawn here (the scenario's rule), becomes waypoints for the
// position actuators, and physics runs until the bodies settle, so contacts really stop the
// robot. The true state is read back from MuJoCo's bodies, and the observation, reward and
// termination are computed from it with the scenario's rules (Model::arrive on the true state).
// What differs per scenario (its layout, slip and props, e.g. Drone Tag's target) comes
// through ScenarioPhysics.
#pragma once

#include <functional>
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

// What a scenario adds to the ground truth beyond moving robots: the episode's layout, the
// slip and props such as Drone Tag's target. sim/scenarios/ implements it once per scenario;
// the defaults do nothing.
class ScenarioPhysics {
 public:
  virtual ~ScenarioPhysics() = default;
  // The episode's scene, drawn with `rng` (default: the world's). A scenario whose layout is
  // drawn per episode moves the world's sites to match in the private copy of the model that
  // `episode_model()` returns (made on the first call), so the video shows the episode.
  virtual planner::Scene draw_scene(const world::World& world, planner::Rng& rng,
                                    const std::function<mjModel*()>& episode_model) const;
  // Turns the commanded joint move into the one attempted (the slip), drawing from `rng`.
  virtual void slip(std::vector<planner::Move>& /*moves*/, const planner::pomdp::Model&,
                    const planner::TaskParams&, planner::Rng&) const {}
  // Props besides the robots: put where the true start `s` has them, ...
  virtual void place_props(PhysicsRobots&, const planner::pomdp::Model&,
                           const planner::pomdp::State& /*s*/) const {}
  // ... moved once the robots have moved (drawing from `rng`), ...
  virtual void move_props(PhysicsRobots&, const planner::Scene&, const planner::pomdp::Model&,
                          planner::Rng&) const {}
  // ... and written from MuJoCo into the true state `s`.
  virtual void read_props(const PhysicsRobots&, const planner::pomdp::Model&,
                          planner::pomdp::State& /*s*/) const {}
};

class Environment {
 public:
  // `scenario` (the world's, sim/scenarios/) must outlive the environment.
  Environment(const world::World& world, const ScenarioPhysics& scenario,
              SettleSettings settle = {});

  // The episode's scene, drawn with `rng` by the scenario: the world's, or one with the
  // episode's own layout (Light-Dark's stripe, goal and start mean, moved in MuJoCo too).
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
  // The model the episode runs on (the world's, or the episode's copy with its sites moved).
  const mjModel* model() const { return physics_.model(); }

 private:
  planner::pomdp::State read_state() const;
  bool in_bounds(const Eigen::Vector3d& p) const;

  struct ModelDeleter {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
  };
  const world::World& world_;
  const ScenarioPhysics& scenario_;
  std::unique_ptr<mjModel, ModelDeleter> episode_model_;  // sites moved to the episode's layout
  PhysicsRobots physics_;
  planner::Scene scene_;
  const planner::pomdp::Model* model_ = nullptr;
  planner::pomdp::State state_;
};

}  // namespace ropras3::sim::physics
