#include "planner/pomdp/rules.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ropras3::planner::pomdp::rules {
namespace {

Eigen::Vector3d planar_point(const Region& r, const Eigen::Vector3d& p, bool planar) {
  Eigen::Vector3d q = p;
  if (planar) q.z() = r.center.z();
  return q;
}

}  // namespace

bool in_any(const std::vector<const Region*>& regions, const Eigen::Vector3d& p, bool planar) {
  for (const Region* r : regions)
    if (r->contains(planar_point(*r, p, planar))) return true;
  return false;
}

double distance_to(const Region& region, const Eigen::Vector3d& p, bool planar) {
  const Eigen::Vector3d local =
      region.rot.transpose() * (planar_point(region, p, planar) - region.center);
  switch (region.shape) {
    case RegionShape::Box:
      return (local.array().abs() - region.half.array()).max(0.0).matrix().norm();
    case RegionShape::Sphere:
      return std::max(0.0, local.norm() - region.half.x());
    case RegionShape::Cylinder: {
      const double radial = std::max(0.0, local.head<2>().norm() - region.half.x());
      const double axial = std::max(0.0, std::abs(local.z()) - region.half.z());
      return std::hypot(radial, axial);
    }
  }
  return std::numeric_limits<double>::infinity();
}

Move draw_slip(Move intended, int dims, double slip_prob, Rng& rng) {
  if (!rng.bernoulli(slip_prob)) return intended;
  if (dims == 2) {
    // The two orthogonal moves: the other axis of the plane, either sign.
    const int axis = 1 - move_axis(intended);
    return make_move(axis, rng.bernoulli(0.5) ? 1 : -1);
  }
  // One of the other five: draw from 0..4 and skip the intended one.
  Move m = Move(rng.below(5));
  if (m >= intended) ++m;
  return m;
}

double slip_probability(Move actual, Move intended, int dims, double slip_prob) {
  if (actual == intended) return 1 - slip_prob;
  if (dims == 2) return move_axis(actual) != move_axis(intended) ? slip_prob / 2 : 0.0;
  return slip_prob / 5;
}

Eigen::Vector3d noisy_reading(const Eigen::Vector3d& p, int dims, double sd, Rng& rng) {
  Eigen::Vector3d r = p;
  for (int a = 0; a < dims; ++a) r[a] += rng.normal(0, sd);
  return r;
}

double reading_log_density(const Eigen::Vector3d& reading, const Eigen::Vector3d& p, int dims,
                           double sd) {
  constexpr double kLogSqrt2Pi = 0.91893853320467274178;
  double lp = 0;
  for (int a = 0; a < dims; ++a) {
    const double z = (reading[a] - p[a]) / sd;
    lp += -0.5 * z * z - std::log(sd) - kLogSqrt2Pi;
  }
  return lp;
}

Outcome navigation_outcome(const std::vector<const Region*>& goals,
                           const std::vector<const Region*>& dangers, const Eigen::Vector3d& p,
                           bool planar, const TaskParams& params, int steps_after,
                           double horizon_reward) {
  return navigation_outcome(RegionSet(goals, planar), RegionSet(dangers, planar), p, params,
                            steps_after, horizon_reward);
}

Outcome navigation_outcome(const RegionSet& goals, const RegionSet& dangers,
                           const Eigen::Vector3d& p, const TaskParams& params, int steps_after,
                           double horizon_reward) {
  Outcome out;
  out.reward = params.step_reward;
  // Danger is checked first: a point in both is a loss (the conservative reading).
  if (dangers.contains(p)) {
    out.reward += params.danger_reward;
    out.terminal = out.danger = true;
  } else if (goals.contains(p)) {
    out.reward += params.goal_reward;
    out.terminal = out.goal = true;
  } else if (steps_after >= params.max_steps) {
    out.reward += horizon_reward;
    out.terminal = true;
  }
  return out;
}

}  // namespace ropras3::planner::pomdp::rules
