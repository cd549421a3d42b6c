// The scenarios' noise, sensing and reward rules (../shared/SCENARIOS.md) as plain functions.
//
// The planner's generative models and the MuJoCo environment both call these, so the slip
// the environment draws, the target's flight, the readings and the rewards follow one rule.
// Nothing here keeps state; randomness comes from the Rng passed in.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "planner/moves.h"
#include "planner/random.h"
#include "planner/scene.h"

namespace ropras3::planner::pomdp::rules {

// ---- Regions -------------------------------------------------------------------------------

// Whether p lies in one of `regions`. In 2-D worlds (planar) each region is tested in the
// plane: p is moved to the region's own centre height first, so a region's z extent never
// matters there.
bool in_any(const std::vector<const Region*>& regions, const Eigen::Vector3d& p, bool planar);

// Distance from p to the nearest point of the region (0 inside); planar as above.
double distance_to(const Region& region, const Eigen::Vector3d& p, bool planar);

// ---- Navigation (Maze2D, Random3D) ----------------------------------------------------------

// The move actually made when `intended` is commanded. With probability slip_prob the robot
// slips: in 2-D (dims == 2) to one of the two orthogonal moves, each equally likely (Maze2D);
// in 3-D to one of the other five cardinal moves, each equally likely (Random3D: "error
// directions drawn from the other cardinal directions").
Move draw_slip(Move intended, int dims, double slip_prob, Rng& rng);
// The probability draw_slip returns `actual` (for exact filters and tests).
double slip_probability(Move actual, Move intended, int dims, double slip_prob);

// A position reading: p plus independent N(0, sd^2) noise on the first `dims` axes (the rest
// copied from p).
Eigen::Vector3d noisy_reading(const Eigen::Vector3d& p, int dims, double sd, Rng& rng);
// Log-density of `reading` given the true position p (first `dims` axes).
double reading_log_density(const Eigen::Vector3d& reading, const Eigen::Vector3d& p, int dims,
                           double sd);

// The reward of one primitive step that ends at p, and whether the episode ends there.
// `steps_after` is the number of primitive steps taken including this one; at max_steps the
// episode ends with `horizon_reward` added (Light-Dark: -100, as MAGIC; others 0).
struct Outcome {
  double reward = 0;
  bool terminal = false;
  bool goal = false;
  bool danger = false;
};
Outcome navigation_outcome(const std::vector<const Region*>& goals,
                           const std::vector<const Region*>& dangers, const Eigen::Vector3d& p,
                           bool planar, const TaskParams& params, int steps_after,
                           double horizon_reward);

// ---- Light-Dark ----------------------------------------------------------------------------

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

// ---- Multi-Drone Tag -----------------------------------------------------------------------

struct DroneTagRules {
  Bounds bounds;
  double step = 0.5;            // drones and target
  double flee_radius = 4.0;     // the target flees when a drone is this close
  double sense_radius = 5.0;    // a drone reads the target's position within this
  double capture_radius = 1.5;  // capture when a drone is this close
  double reading_sd = 0.5;      // std. dev. of the shared target reading, per axis
  double capture_reward = 500;
  // From scene.bounds and params (step_size, obs_noise, goal_reward) and the extra entries
  // flee_radius, sense_radius, capture_radius when present.
  static DroneTagRules from_scene(const Scene& scene);
};

// Index of the drone closest to the target, and its distance.
std::pair<int, double> closest_drone(std::span<const Eigen::Vector3d> drones,
                                     const Eigen::Vector3d& target);
// The target's next position. If a drone is within flee_radius it moves `step` straight
// away from the closest one; otherwise one of the six cardinal moves at random. Leaving the
// box in x or y teleports it to the opposite side (it wraps around); z is clamped (the floor
// and ceiling are not "sides"). `free` (may be empty) rejects positions inside obstacles: the
// target then stays where it was.
Eigen::Vector3d target_step(const DroneTagRules& rules, const Eigen::Vector3d& target,
                            std::span<const Eigen::Vector3d> drones, Rng& rng,
                            const std::function<bool(const Eigen::Vector3d&)>& free = {});
// Where the target is after moving to p: leaving the box in x or y teleports it to the
// opposite side (it wraps around), z is clamped. The part of target_step after the move.
Eigen::Vector3d teleport(const DroneTagRules& rules, Eigen::Vector3d p);
bool target_captured(const DroneTagRules& rules, std::span<const Eigen::Vector3d> drones,
                     const Eigen::Vector3d& target);
bool target_sensed(const DroneTagRules& rules, std::span<const Eigen::Vector3d> drones,
                   const Eigen::Vector3d& target);

}  // namespace ropras3::planner::pomdp::rules
