#include "planner/scenarios/lightdark_rules.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <stdexcept>

namespace ropras3::planner::scenarios::rules {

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

}  // namespace ropras3::planner::scenarios::rules
