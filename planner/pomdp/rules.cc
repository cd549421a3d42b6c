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
  Outcome out;
  out.reward = params.step_reward;
  // Danger is checked first: a point in both is a loss (the conservative reading).
  if (in_any(dangers, p, planar)) {
    out.reward += params.danger_reward;
    out.terminal = out.danger = true;
  } else if (in_any(goals, p, planar)) {
    out.reward += params.goal_reward;
    out.terminal = out.goal = true;
  } else if (steps_after >= params.max_steps) {
    out.reward += horizon_reward;
    out.terminal = true;
  }
  return out;
}

LightDarkRules LightDarkRules::from_params(const TaskParams& params) {
  LightDarkRules r;
  const double inf = std::numeric_limits<double>::infinity();
  auto read = [&](const char* name, double& field, double lo, double hi) {
    field = params.extra_or(name, field, lo, hi);
  };
  read("light_half_width", r.light_half_width, 1e-6, inf);
  read("goal_radius", r.goal_radius, 1e-6, inf);
  read("start_sigma", r.start_sigma, 0, inf);
  read("min_start_goal", r.min_start_goal, 0, inf);
  read("min_light_offset", r.min_light_offset, 0, inf);
  read("timeout_reward", r.timeout_reward, -inf, inf);
  const char* const box[4] = {"draw_xlo", "draw_ylo", "draw_xhi", "draw_yhi"};
  const int given = int(std::count_if(std::begin(box), std::end(box),
                                      [&](const char* n) { return params.extra.count(n) > 0; }));
  if (given > 0) {
    for (const char* n : box)
      if (!params.extra.count(n))
        throw std::invalid_argument(
            fmt::format("custom numeric '{}': missing (the Light-Dark draw box needs all four of "
                        "draw_xlo, draw_ylo, draw_xhi, draw_yhi)",
                        n));
    Bounds b;
    b.lo = {params.extra.at(box[0]), params.extra.at(box[1]), 0};
    b.hi = {params.extra.at(box[2]), params.extra.at(box[3]), 0};
    if (!(b.lo.x() < b.hi.x() && b.lo.y() < b.hi.y()))
      throw std::invalid_argument("custom numeric 'draw_xlo' .. 'draw_yhi': lo must be below hi");
    r.draw_box = b;
  }
  return r;
}

LightDarkEpisode draw_lightdark_episode(const Bounds& bounds, Rng& rng,
                                        const LightDarkRules& rules) {
  const Bounds& box = rules.draw_box ? *rules.draw_box : bounds;
  const Eigen::Vector2d lo = box.lo.head<2>(), hi = box.hi.head<2>();
  if ((lo.array() < bounds.lo.head<2>().array()).any() ||
      (hi.array() > bounds.hi.head<2>().array()).any())
    throw std::invalid_argument(fmt::format(
        "Light-Dark: the draw box x [{}, {}] y [{}, {}] (draw_xlo .. draw_yhi) must lie inside "
        "the bounds",
        lo.x(), hi.x(), lo.y(), hi.y()));
  auto uniform_point = [&] {
    return Eigen::Vector2d(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()));
  };
  for (int attempt = 0; attempt < 100000; ++attempt) {
    LightDarkEpisode e;
    e.start_mean = uniform_point();
    e.goal = uniform_point();
    e.light_x = rng.uniform(lo.x(), hi.x());
    if ((e.start_mean - e.goal).norm() >= rules.min_start_goal &&
        std::abs(e.start_mean.x() - e.light_x) >= rules.min_light_offset &&
        std::abs(e.goal.x() - e.light_x) >= rules.min_light_offset)
      return e;
  }
  throw std::invalid_argument(
      fmt::format("Light-Dark: the draw box x [{}, {}] y [{}, {}] is too small to place the start "
                  "{} from the goal "
                  "and both {} from the light",
                  lo.x(), hi.x(), lo.y(), hi.y(), rules.min_start_goal, rules.min_light_offset));
}

void apply_lightdark_episode(Scene& scene, const LightDarkEpisode& episode) {
  const LightDarkRules rules = LightDarkRules::from_params(scene.params);
  std::erase_if(scene.regions, [](const Region& r) {
    return r.kind == RegionKind::Light || r.kind == RegionKind::Goal;
  });
  const double z = scene.robot.fixed_z;
  Region light;
  light.kind = RegionKind::Light;
  light.shape = RegionShape::Box;
  light.center = {episode.light_x, 0.5 * (scene.bounds.lo.y() + scene.bounds.hi.y()), z};
  light.half = {rules.light_half_width, 0.5 * (scene.bounds.hi.y() - scene.bounds.lo.y()), 0.5};
  light.name = "light";
  Region goal;
  goal.kind = RegionKind::Goal;
  goal.shape = RegionShape::Sphere;
  goal.center = {episode.goal.x(), episode.goal.y(), z};
  goal.half = {rules.goal_radius, 0, 0};
  goal.name = "goal";
  scene.regions.push_back(light);
  scene.regions.push_back(goal);
  auto& extra = scene.params.extra;
  extra["start_x"] = episode.start_mean.x();
  extra["start_y"] = episode.start_mean.y();
  extra["goal_x"] = episode.goal.x();
  extra["goal_y"] = episode.goal.y();
  extra["light_x"] = episode.light_x;
}

LightDarkEpisode lightdark_episode_of(const Scene& scene) {
  auto get = [&](const char* name) {
    const auto it = scene.params.extra.find(name);
    if (it == scene.params.extra.end())
      throw std::invalid_argument(
          fmt::format("Light-Dark scene has no params.extra[\"{}\"]: draw the episode with "
                      "apply_lightdark_episode first",
                      name));
    return it->second;
  };
  LightDarkEpisode e;
  e.start_mean = {get("start_x"), get("start_y")};
  e.goal = {get("goal_x"), get("goal_y")};
  e.light_x = get("light_x");
  return e;
}

Eigen::Vector3d draw_lightdark_start(const Scene& scene, const Eigen::Vector2d& mean, double sd,
                                     Rng& rng) {
  Eigen::Vector3d p(mean.x(), mean.y(), scene.robot.fixed_z);
  for (int a = 0; a < 2; ++a) {
    const double lo = scene.bounds.lo[a], hi = scene.bounds.hi[a];
    double v = rng.normal(mean[a], sd);
    for (int attempt = 0; attempt < 1000 && (v < lo || v > hi); ++attempt)
      v = rng.normal(mean[a], sd);
    p[a] = std::clamp(v, lo, hi);
  }
  return p;
}

DroneTagRules DroneTagRules::from_scene(const Scene& scene) {
  DroneTagRules r;
  r.bounds = scene.bounds;
  r.step = scene.params.step_size;
  r.reading_sd = scene.params.obs_noise;
  r.capture_reward = scene.params.goal_reward;
  const double inf = std::numeric_limits<double>::infinity();
  r.flee_radius = scene.params.extra_or("flee_radius", r.flee_radius, 0, inf);
  r.sense_radius = scene.params.extra_or("sense_radius", r.sense_radius, 0, inf);
  r.capture_radius = scene.params.extra_or("capture_radius", r.capture_radius, 0, inf);
  return r;
}

std::pair<int, double> closest_drone(std::span<const Eigen::Vector3d> drones,
                                     const Eigen::Vector3d& target) {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < drones.size(); ++i) {
    const double d = (drones[i] - target).norm();
    if (d < best_d) {
      best_d = d;
      best = int(i);
    }
  }
  return {best, best_d};
}

Eigen::Vector3d target_step(const DroneTagRules& rules, const Eigen::Vector3d& target,
                            std::span<const Eigen::Vector3d> drones, Rng& rng,
                            const std::function<bool(const Eigen::Vector3d&)>& free) {
  Eigen::Vector3d next = target;
  const auto [closest, dist] = closest_drone(drones, target);
  if (closest >= 0 && dist <= rules.flee_radius && dist > 0) {
    next += rules.step * (target - drones[closest]) / dist;
  } else {
    next += move_delta(Move(rng.below(kMaxMoves)), rules.step);
  }
  next = teleport(rules, next);
  if (free && !free(next)) return target;
  return next;
}

Eigen::Vector3d teleport(const DroneTagRules& rules, Eigen::Vector3d p) {
  for (int a = 0; a < 2; ++a) {
    const double lo = rules.bounds.lo[a], hi = rules.bounds.hi[a], span = hi - lo;
    if (p[a] > hi) p[a] = lo + std::fmod(p[a] - hi, span);
    if (p[a] < lo) p[a] = hi - std::fmod(lo - p[a], span);
  }
  p.z() = std::clamp(p.z(), rules.bounds.lo.z(), rules.bounds.hi.z());
  return p;
}

bool target_captured(const DroneTagRules& rules, std::span<const Eigen::Vector3d> drones,
                     const Eigen::Vector3d& target) {
  return closest_drone(drones, target).second <= rules.capture_radius;
}

bool target_sensed(const DroneTagRules& rules, std::span<const Eigen::Vector3d> drones,
                   const Eigen::Vector3d& target) {
  return closest_drone(drones, target).second <= rules.sense_radius;
}

}  // namespace ropras3::planner::pomdp::rules
