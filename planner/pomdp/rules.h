// The rules the scenarios share (../shared/SCENARIOS.md) as plain functions: regions, the
// slip, position readings, goal/danger/horizon outcomes. Each scenario's own rules are in
// planner/scenarios/ (lightdark_rules.h, dronetag_rules.h), under scenarios::rules.
//
// The planner's generative models and the MuJoCo environment both call these, so the slip
// the environment draws, the readings and the rewards follow one rule. Nothing here keeps
// state; randomness comes from the Rng passed in.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <span>
#include <vector>

#include "planner/moves.h"
#include "planner/pomdp/region_set.h"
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
Outcome navigation_outcome(const RegionSet& goals, const RegionSet& dangers,
                           const Eigen::Vector3d& p, const TaskParams& params, int steps_after,
                           double horizon_reward);
// The same for region lists (each set planar or not).
Outcome navigation_outcome(const std::vector<const Region*>& goals,
                           const std::vector<const Region*>& dangers, const Eigen::Vector3d& p,
                           bool planar, const TaskParams& params, int steps_after,
                           double horizon_reward);

}  // namespace ropras3::planner::pomdp::rules
