// PhysicsRobots: the MuJoCo side of moving robots by primitive moves. One mjData over the
// world's shared mjModel; a move becomes a waypoint for the position actuators, and physics
// runs until the bodies settle, so contacts — not the planner's model — decide where a robot
// ends up. A move that contacts stop short is undone (the robot is driven back to where it
// started), which is what "a move into an obstacle leaves it in place" means on real hardware.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <functional>
#include <span>
#include <vector>

#include "planner/moves.h"
#include "sim/world/world.h"

namespace ropras3::sim::physics {

// How physics is run for one primitive move.
struct SettleSettings {
  double position_tolerance = 0.02;  // m: a robot this close to its waypoint has arrived
  double velocity_tolerance = 0.05;  // m/s: and this slow has settled
  double max_seconds = 3.0;          // simulated-time cap per phase (go, and retreat if blocked)
  double blocked_fraction = 0.1;     // ended farther than this × step from the waypoint: blocked
};

// Called after every physics sub-step (for video frames); gets the data and the sim time.
using SubstepCallback = std::function<void(const mjData& data)>;

class PhysicsRobots {
 public:
  explicit PhysicsRobots(const world::World& world, SettleSettings settle = {});
  ~PhysicsRobots();
  PhysicsRobots(const PhysicsRobots&) = delete;
  PhysicsRobots& operator=(const PhysicsRobots&) = delete;

  const world::World& world() const { return world_; }
  // The model physics runs on: the world's, or an episode's private copy (use_model).
  const mjModel* model() const { return model_; }
  // Run on `model` from now on: a copy of the world's model with the same sizes (Light-Dark
  // moves its stripe and goal sites per episode). The caller keeps it alive.
  void use_model(const mjModel* model);
  const mjData* data() const { return data_; }
  mjData* mutable_data() { return data_; }

  // Put robot r at world position p (z ignored for 2-D robots), at rest, with its actuators
  // holding it there; and the target mocap at `target` when the world has one.
  void place(std::span<const Eigen::Vector3d> robots);
  void set_target(const Eigen::Vector3d& target);
  Eigen::Vector3d target() const;

  // World position of robot r from MuJoCo (its body frame), z = fixed height in 2-D.
  Eigen::Vector3d position(int r) const;
  std::vector<Eigen::Vector3d> positions() const;

  // Make one joint primitive move (one Move per robot) of `step` metres from each robot's
  // setpoint (where place() put it, moved by every unblocked move since); robots with
  // hold[r] set stay where they are. Returns, per robot, whether contacts blocked it (it was
  // then driven back to its start).
  std::vector<bool> move(std::span<const planner::Move> joint, double step,
                         const SubstepCallback& on_substep = {},
                         const std::vector<bool>& hold = {});

  // Simulated seconds run so far.
  double time() const { return data_->time; }

 private:
  // Step physics until every robot is within tolerance of `goal` and slow, or the cap.
  void settle(const std::vector<Eigen::Vector3d>& goal, const SubstepCallback& on_substep);
  void command(int r, const Eigen::Vector3d& p);

  const world::World& world_;
  const mjModel* model_;
  SettleSettings settle_;
  mjData* data_ = nullptr;
  // Per robot, the waypoint it holds: placed, then moved by each move that was not blocked.
  std::vector<Eigen::Vector3d> setpoints_;
};

}  // namespace ropras3::sim::physics
