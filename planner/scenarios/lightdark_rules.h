// Light-Dark's rules (../shared/SCENARIOS.md): one episode's layout and the start draw.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "planner/random.h"
#include "planner/scenarios/rules.h"
#include "planner/scene.h"

namespace ropras3::planner::scenarios::rules {

// One episode's layout, drawn as MAGIC's code does, in the rules' draw box (8 by 8 in
// worlds/lightdark), else the scene's x-y bounds: start mean, goal and light x uniform, redrawn
// until the start is at least min_start_goal from the goal and both x coordinates at least
// min_light_offset from the light's.
struct LightDarkEpisode {
  Eigen::Vector2d start_mean = Eigen::Vector2d::Zero();
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
  double light_x = 0;
};

// The scenario's constants; each is read from the world file's <custom> numeric of the same
// name when present (worlds/lightdark.xml sets all of them), else the default here (MAGIC's).
struct LightDarkRules {
  double light_half_width = 0.3;  // |x - x_light| <= this is lit
  double goal_radius = 0.5;
  double start_sigma = 1.0;  // per-axis std. dev. of the true start and the initial belief
  double min_start_goal = 4;
  double min_light_offset = 4;
  double timeout_reward = -100;  // paid when max_steps ends the episode
  // The box episodes are drawn in, x-y: the world's draw_xlo, draw_ylo, draw_xhi, draw_yhi
  // (all four or none). MAGIC draws in its 8 x 8 box but lets the agent move freely, so a world
  // may put `bounds`, which stop moves, far outside it. Unset: the scene's bounds.
  std::optional<Bounds> draw_box;
  // Throws std::invalid_argument naming the entry when a value is out of range.
  static LightDarkRules from_params(const TaskParams& params);
};

LightDarkEpisode draw_lightdark_episode(const Bounds& bounds, Rng& rng,
                                        const LightDarkRules& rules = {});
// Replaces the scene's light and goal regions by the episode's (a box stripe `light` and a
// sphere `goal` at the robot's height) and records the layout in params.extra as start_x,
// start_y, goal_x, goal_y and light_x, so a model built from the scene sees the same episode.
void apply_lightdark_episode(Scene& scene, const LightDarkEpisode& episode);
// Reads the layout apply_lightdark_episode recorded; throws std::invalid_argument naming the
// missing params.extra entry.
LightDarkEpisode lightdark_episode_of(const Scene& scene);
// A start position (true start or initial-belief particle): per axis N(mean, sigma), redrawn
// until inside the bounds (the box is 8 wide, so this ends quickly). Returns z = robot.fixed_z.
Eigen::Vector3d draw_lightdark_start(const Scene& scene, const Eigen::Vector2d& mean, double sigma,
                                     Rng& rng);

}  // namespace ropras3::planner::scenarios::rules
