// Leaf values for the belief tree (ValueHeuristic of Algorithm 2): what a state at the depth
// limit is worth when the search stops there.
//
// The default for goal-reaching tasks is the goal reward discounted by the moves still to make
// (from the distance field: the shortest collision-free number of primitive moves), minus the
// step costs on the way: V(s) = gamma^d * R_goal + r_step * (1 - gamma^d) / (1 - gamma). It is
// optimistic (no slips, no localisation), which is what lets a tree of a few macro levels act
// on horizons of hundreds of steps. A goal out of reach, in distance or in remaining horizon,
// is worth the step costs to the horizon plus the horizon reward. The rollout option follows
// the distance field downhill through the real generative model (slips, danger zones) for a
// number of steps first, and then adds the discounted distance value.
#pragma once

#include <functional>
#include <memory>

#include "planner/pomdp/model.h"
#include "planner/random.h"

namespace ropras3::planner::heuristics {

class ValueHeuristic {
 public:
  virtual ~ValueHeuristic() = default;
  virtual double value(const pomdp::State& s, Rng& rng) const = 0;
};

// Moves from a position to the goal (+infinity when unreachable).
using MovesToGoal = std::function<double(const Eigen::Vector3d& p)>;

// The discounted goal value above, for navigation and Light-Dark.
class GoalDistanceValue final : public ValueHeuristic {
 public:
  GoalDistanceValue(const pomdp::Model& model, MovesToGoal moves, double horizon_reward = 0);
  double value(const pomdp::State& s, Rng& rng) const override;
  // The value of a state d moves from the goal with `remaining` steps of horizon left.
  double value_at(double d, int remaining) const;

 private:
  const pomdp::Model& model_;
  MovesToGoal moves_;
  double horizon_reward_;
};

// Rolls out `steps` primitive moves greedily down `moves` (ties broken at random) through the
// model, then adds the discounted value of `tail` at the state reached.
class RolloutValue final : public ValueHeuristic {
 public:
  RolloutValue(const pomdp::Model& model, MovesToGoal moves,
               std::shared_ptr<const ValueHeuristic> tail, int steps);
  double value(const pomdp::State& s, Rng& rng) const override;

 private:
  const pomdp::Model& model_;
  MovesToGoal moves_;
  std::shared_ptr<const ValueHeuristic> tail_;
  int steps_;
};

// Drone Tag: the capture reward discounted by the steps the closest drone needs to come within
// capture radius (distance / step, the target standing still), minus the step costs.
class CaptureValue final : public ValueHeuristic {
 public:
  explicit CaptureValue(const pomdp::Model& model);
  double value(const pomdp::State& s, Rng& rng) const override;

 private:
  const pomdp::Model& model_;
};

// Drone Tag with the target's rules: it flees from the nearest drone as fast as a drone flies
// and teleports through the boundary (drones cannot), so the chasing drone alone never closes
// in: a capture takes a drone ahead of the target on its line of flight, or waiting where it
// comes out of the other side. The value is the capture reward discounted by an estimate of
// the steps to that interception: the nearest drone first closes to the flee radius (the
// target wandering meanwhile, taken as standing still), then the target flies straight away
// from it (wrapped through the boundary, z clamped at the floor and ceiling), and the capture
// happens at the first step t of the flight at which some drone can, in cardinal moves, be
// within capture radius of where the target then is. No interception within `lookahead`
// flight steps is worth the step costs of the remaining horizon.
class PursuitValue final : public ValueHeuristic {
 public:
  explicit PursuitValue(const pomdp::Model& model, int lookahead = 80);
  double value(const pomdp::State& s, Rng& rng) const override;
  // The estimated steps to a capture from s (+infinity: none within the lookahead).
  double steps_to_capture(const pomdp::State& s) const;

 private:
  const pomdp::Model& model_;
  int lookahead_;
};

// Light-Dark's moves to its goal: the Manhattan distance to within the goal radius, in steps.
MovesToGoal lightdark_moves_to_goal(const pomdp::Model& model);

}  // namespace ropras3::planner::heuristics
