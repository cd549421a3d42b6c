#include "sim/experiment/step_overlay.h"

#include <algorithm>
#include <cmath>

namespace ropras3::sim::experiment {

StepOverlay::StepOverlay(std::string planner, double step_size, double plane_z)
    : step_size_(step_size), plane_z_(plane_z) {
  o_.planner = std::move(planner);
  o_.outcome = "running";
  o_.step = 0;
}

void StepOverlay::set_plan(const PlanRecord& plan, const Eigen::Vector3d& from) {
  // The macro action's polyline: robot 0's moves, every `robots` moves.
  const std::vector<planner::Move>& moves = plan.action.moves;
  const std::size_t robots = std::size_t(std::max(1, plan.action.robots));
  full_plan_ = {from};
  Eigen::Vector3d p = from;
  for (std::size_t i = 0; i < moves.size(); i += robots) {
    p += planner::move_delta(moves[i], step_size_);
    full_plan_.push_back(p);
  }
}

const render::OverlayData& StepOverlay::during(const StepRecord& step) {
  const int t = step.t;
  o_.step = t;
  const BeliefRecord& b = step.belief;
  o_.particles.clear();
  o_.weights.clear();  // the record samples particles by weight: draw them alike
  o_.particles = b.particles;
  if (b.of_target) {
    // The belief is of a target the robots chase: show where it is believed to be.
    o_.target_belief = b.mean;
    o_.target_spread = std::sqrt(b.spread.x() * b.spread.x() + b.spread.y() * b.spread.y());
  }
  if (step.plan) {
    Eigen::Vector3d from = have_true_ ? last_true_ : Eigen::Vector3d(0, 0, plane_z_);
    if (!have_true_ && !b.of_target) from = b.mean;
    set_plan(*step.plan, from);
    plan_start_t_ = t;
  }
  // Show what is left of the macro action: from the current step's start on.
  const std::size_t done = std::size_t(std::max(0, t - plan_start_t_));
  o_.plan.assign(full_plan_.begin() + std::ptrdiff_t(std::min(done, full_plan_.size())),
                 full_plan_.end());
  return o_;
}

const render::OverlayData& StepOverlay::after(const StepRecord& step) {
  during(step);
  o_.reward += step.reward;
  o_.step = step.t + 1;
  if (!step.truth.robots.empty()) {
    last_true_ = step.truth.robots.front();
    if (step.truth.dims < 3) last_true_.z() = plane_z_;
    have_true_ = true;
  }
  o_.readings.clear();
  if (step.obs.reading && step.obs.n > 0) {
    // The reading's first (up to three) values, at the plane's height in 2-D worlds.
    render::Reading r;
    r.value = Eigen::Vector3d(step.obs.v[0], step.obs.n > 1 ? step.obs.v[1] : 0,
                              step.obs.n > 2 ? step.obs.v[2] : plane_z_);
    if (have_true_) r.sensor = last_true_;
    o_.readings.push_back(r);
  }
  return o_;
}

const render::OverlayData& StepOverlay::finished(const std::string& outcome) {
  o_.outcome = outcome;
  return o_;
}

}  // namespace ropras3::sim::experiment
