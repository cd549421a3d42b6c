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

// sum_{k<n} gamma^k: the discounted count of n steps (the scenarios' leaf values use it too).
double geometric(double gamma, double n);

}  // namespace ropras3::planner::heuristics
