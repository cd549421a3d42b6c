#include "sim/physics/robots.h"

#include <cmath>

#include "sim/world/mujoco_errors.h"

namespace ropras3::sim::physics {

PhysicsRobots::PhysicsRobots(const world::World& world, SettleSettings settle)
    : world_(world), model_(world.model()), settle_(settle) {
  world::install_mujoco_handlers();
  data_ = mj_makeData(model_);
  mj_forward(model_, data_);
}

void PhysicsRobots::use_model(const mjModel* model) {
  model_ = model;
  mj_forward(model_, data_);
}

PhysicsRobots::~PhysicsRobots() {
  mj_deleteData(data_);
}

void PhysicsRobots::command(int r, const Eigen::Vector3d& p) {
  const world::RobotHandle& h = world_.robots()[std::size_t(r)];
  for (int a = 0; a < h.dims(); ++a) data_->ctrl[h.actuator[a]] = p[a] - h.home[a];
}

void PhysicsRobots::place(std::span<const Eigen::Vector3d> robots) {
  const mjModel* m = model_;
  for (std::size_t r = 0; r < robots.size() && r < world_.robots().size(); ++r) {
    const world::RobotHandle& h = world_.robots()[r];
    for (int a = 0; a < h.dims(); ++a) {
      data_->qpos[h.qpos_adr[a]] = robots[r][a] - h.home[a];
      data_->qvel[h.dof_adr[a]] = 0;
    }
    command(int(r), robots[r]);
  }
  mj_forward(m, data_);
  setpoints_ = positions();  // exactly the placed positions, with a 2-D robot's own height
}

void PhysicsRobots::set_target(const Eigen::Vector3d& target) {
  const int k = world_.target_mocap();
  if (k < 0) return;
  for (int a = 0; a < 3; ++a) data_->mocap_pos[3 * k + a] = target[a];
  mj_forward(model_, data_);
}

Eigen::Vector3d PhysicsRobots::target() const {
  const int k = world_.target_mocap();
  if (k < 0) return Eigen::Vector3d::Zero();
  return {data_->mocap_pos[3 * k], data_->mocap_pos[3 * k + 1], data_->mocap_pos[3 * k + 2]};
}

Eigen::Vector3d PhysicsRobots::position(int r) const {
  const world::RobotHandle& h = world_.robots()[std::size_t(r)];
  Eigen::Vector3d p = h.home;
  for (int a = 0; a < h.dims(); ++a) p[a] += data_->qpos[h.qpos_adr[a]];
  return p;
}

std::vector<Eigen::Vector3d> PhysicsRobots::positions() const {
  std::vector<Eigen::Vector3d> out;
  for (std::size_t r = 0; r < world_.robots().size(); ++r) out.push_back(position(int(r)));
  return out;
}

void PhysicsRobots::settle(const std::vector<Eigen::Vector3d>& goal,
                           const SubstepCallback& on_substep) {
  const mjModel* m = model_;
  const double t_end = data_->time + settle_.max_seconds;
  while (data_->time < t_end) {
    mj_step(m, data_);
    if (on_substep) on_substep(*data_);
    bool settled = true;
    for (std::size_t r = 0; r < goal.size() && settled; ++r) {
      const world::RobotHandle& h = world_.robots()[r];
      const Eigen::Vector3d p = position(int(r));
      for (int a = 0; a < h.dims(); ++a) {
        if (std::abs(p[a] - goal[r][a]) > settle_.position_tolerance ||
            std::abs(data_->qvel[h.dof_adr[a]]) > settle_.velocity_tolerance) {
          settled = false;
          break;
        }
      }
    }
    // A blocked robot never reaches its waypoint, but it does come to rest against the
    // obstacle: stop then too, so blocked moves cost no more than the time they take.
    if (!settled) {
      bool all_still = data_->time > t_end - settle_.max_seconds + 0.2;
      for (int i = 0; i < m->nv && all_still; ++i)
        if (std::abs(data_->qvel[i]) > settle_.velocity_tolerance * 0.2) all_still = false;
      if (all_still) return;
    } else {
      return;
    }
  }
}

std::vector<bool> PhysicsRobots::move(std::span<const planner::Move> joint, double step,
                                      const SubstepCallback& on_substep,
                                      const std::vector<bool>& hold) {
  const std::size_t n = world_.robots().size();
  // Waypoints step from the last setpoint, not from where the body came to rest: a settled
  // robot stops within position_tolerance of its waypoint, and stepping from there would
  // add those residuals up (about 0.1 m over forty moves in one direction), walking the
  // robot off the lattice the model and the landmarks' readings assume.
  if (setpoints_.size() != n) setpoints_ = positions();
  std::vector<Eigen::Vector3d> start = setpoints_, goal = start;
  for (std::size_t r = 0; r < n && r < joint.size(); ++r) {
    if (r < hold.size() && hold[r]) continue;
    goal[r] += planner::move_delta(joint[r], step);
    command(int(r), goal[r]);
  }
  settle(goal, on_substep);
  std::vector<bool> blocked(n, false);
  bool any = false;
  for (std::size_t r = 0; r < n; ++r) {
    blocked[r] = (position(int(r)) - goal[r]).norm() > settle_.blocked_fraction * step;
    any = any || blocked[r];
  }
  if (any) {
    // Undo the blocked moves; robots that were free keep theirs.
    std::vector<Eigen::Vector3d> back = goal;
    for (std::size_t r = 0; r < n; ++r)
      if (blocked[r]) {
        back[r] = start[r];
        command(int(r), start[r]);
      }
    settle(back, on_substep);
  }
  for (std::size_t r = 0; r < n; ++r)
    if (!blocked[r]) setpoints_[r] = goal[r];
  return blocked;
}

}  // namespace ropras3::sim::physics
