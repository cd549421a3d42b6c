#include "sim/experiment/step_overlay.h"

#include <algorithm>
#include <cmath>

namespace ropras3::sim::experiment {

StepOverlay::StepOverlay(std::string planner, double step_size, double plane_z,
                         const Positions& start)
    : step_size_(step_size), plane_z_(plane_z) {
  o_.planner = std::move(planner);
  o_.outcome = "running";
  o_.step = 0;
  if (!start.robots.empty()) set_truth(start);
}

void StepOverlay::set_truth(const Positions& p) {
  true_robots_ = p.robots;
  if (p.dims < 3)
    for (Eigen::Vector3d& r : true_robots_) r.z() = plane_z_;
  have_true_ = !true_robots_.empty();
}

void StepOverlay::set_plan(const PlanRecord& plan) {
  // Robot r's moves are every `robots`-th move from the r-th.
  const std::vector<planner::Move>& moves = plan.action.moves;
  const std::size_t robots = std::size_t(std::max(1, plan.action.robots));
  plan_moves_.assign(robots, {});
  for (std::size_t i = 0; i < moves.size(); ++i) plan_moves_[i % robots].push_back(moves[i]);
}

const render::OverlayData& StepOverlay::during(const StepRecord& step) {
  const int t = step.t;
  o_.step = t;
  const BeliefRecord& b = step.belief;
  o_.particles = b.particles;
  o_.weights = b.weights;  // empty: a sample drawn by weight, drawn alike
  if (b.of_target) {
    // The belief is of a target the robots chase: show where it is believed to be.
    o_.target_belief = b.mean;
    o_.target_spread = b.spread;
  }
  if (step.plan) {
    if (!have_true_) {
      // No true position given (a caller without the episode's start): the belief mean
      // stands for robot 0, as the planner's own estimate.
      true_robots_ = {b.of_target ? Eigen::Vector3d(0, 0, plane_z_) : b.mean};
      have_true_ = !b.of_target;
    }
    set_plan(*step.plan);
    plan_start_t_ = t;
  }
  // What is left of the macro action, from where each robot truly is now (a slip moves the
  // robot off the plan's line; the rest of the plan starts from where it went).
  const std::size_t done = std::size_t(std::max(0, t - plan_start_t_));
  o_.plans.assign(plan_moves_.size(), {});
  for (std::size_t r = 0; r < plan_moves_.size(); ++r) {
    Eigen::Vector3d p = r < true_robots_.size() ? true_robots_[r] : Eigen::Vector3d(0, 0, plane_z_);
    o_.plans[r].push_back(p);
    for (std::size_t i = done; i < plan_moves_[r].size(); ++i) {
      p += planner::move_delta(plan_moves_[r][i], step_size_);
      o_.plans[r].push_back(p);
    }
  }
  return o_;
}

render::Reading StepOverlay::reading_of(const StepRecord& step) const {
  const planner::pomdp::Observation& obs = step.obs;
  render::Reading r;
  if (step.belief.of_target) {
    // Drone Tag: the drones' own positions first, then the target reading, sensed by the
    // drone nearest the target.
    const int off = 3 * int(step.truth.robots.size());
    r.value = Eigen::Vector3d(obs.v[off], obs.v[off + 1], obs.v[off + 2]);
    const Eigen::Vector3d target = step.truth.target.value_or(r.value);
    double best = 1e300;
    for (const Eigen::Vector3d& d : step.truth.robots)
      if ((d - target).norm() < best) {
        best = (d - target).norm();
        r.sensor = d;
      }
    return r;
  }
  // A position reading of robot 0, at the plane's height in 2-D worlds.
  r.value = Eigen::Vector3d(obs.v[0], obs.n > 1 ? obs.v[1] : 0, obs.n > 2 ? obs.v[2] : plane_z_);
  if (have_true_) r.sensor = true_robots_.front();
  return r;
}

const render::OverlayData& StepOverlay::after(const StepRecord& step) {
  during(step);
  o_.reward += step.reward;
  o_.step = step.t + 1;
  if (!step.truth.robots.empty()) set_truth(step.truth);
  o_.readings.clear();
  const int needed = step.belief.of_target ? 3 * int(step.truth.robots.size()) + 3 : 1;
  if (step.obs.reading && step.obs.n >= needed) o_.readings.push_back(reading_of(step));
  return o_;
}

const render::OverlayData& StepOverlay::finished(const std::string& outcome) {
  o_.outcome = outcome;
  return o_;
}

}  // namespace ropras3::sim::experiment
