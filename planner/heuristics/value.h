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
#include <span>

#include "planner/pomdp/model.h"
#include "planner/random.h"

namespace ropras3::planner::heuristics {

class ValueHeuristic {
 public:
  virtual ~ValueHeuristic() = default;
  virtual double value(const pomdp::State& s, Rng& rng) const = 0;
  // ValueHeuristic(h, s) of Algorithm 2: the value of s at the leaf history h, whose particles
  // are `history` (s among them). State-only heuristics ignore h.
  virtual double value(const pomdp::State& s, std::span<const pomdp::State> /*history*/,
                       Rng& rng) const {
    return value(s, rng);
  }
  // Whether value(s, history, uncertainty, rng) reads the uncertainty (the solver then works it
  // out for every leaf, as it does for the entropy sampling heuristic).
  virtual bool reads_uncertainty() const { return false; }
  // The same, given how unsure the leaf history is (pomdp::Uncertainty, 0 sure .. 1 unsure).
  virtual double value(const pomdp::State& s, std::span<const pomdp::State> history,
                       double /*uncertainty*/, Rng& rng) const {
    return value(s, history, rng);
  }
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
  const pomdp::Model& model() const { return model_; }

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

// The rollout above, but steered by what the agent believes rather than by where s is: the
// moves go down the distance field from an anchor, another particle of the leaf's history (the
// agent acts on its belief, not on the state it cannot see), and the anchor follows them without
// slips (the belief's likeliest outcome); s moves through the model with slips, blocking and
// danger zones. A reading at s (a landmark) moves the anchor onto s: the agent has localised.
// Where the history is sure (all its particles at s) this is the plain rollout less the
// divergence that unobserved slips bring; where it is unsure, s pays for the moves meant for
// another state: a lane beside a danger zone walked while lost, a wall walked into, time
// spent. The state-only values cannot see either, and so value localising at nothing.
class BeliefRolloutValue final : public ValueHeuristic {
 public:
  BeliefRolloutValue(const pomdp::Model& model, MovesToGoal moves,
                     std::shared_ptr<const ValueHeuristic> tail, int steps);
  double value(const pomdp::State& s, Rng& rng) const override;
  double value(const pomdp::State& s, std::span<const pomdp::State> history,
               Rng& rng) const override;

 private:
  bool inside(const Eigen::Vector3d& p) const;
  const pomdp::Model& model_;
  MovesToGoal moves_;
  std::shared_ptr<const ValueHeuristic> tail_;
  int steps_;
};

// A leaf value that knows a lost robot must localise before it can go to the goal: with the
// leaf history's uncertainty u, V = (1 - u) * V(moves to the goal) + u * V(moves to the goal
// by way of a landmark), both discounted as GoalDistanceValue does. A sure leaf (u = 0, e.g.
// just after a reading) is worth the direct value, an unsure one the detour's; the difference
// is what reaching a landmark is worth, which a state-only leaf values at nothing: it scores
// every particle as if its position were known. Where no landmark is reachable the detour is
// not counted (the direct value alone).
class LandmarkDetourValue final : public ValueHeuristic {
 public:
  LandmarkDetourValue(std::shared_ptr<const GoalDistanceValue> goal, MovesToGoal via_landmark);
  double value(const pomdp::State& s, Rng& rng) const override;
  bool reads_uncertainty() const override { return true; }
  double value(const pomdp::State& s, std::span<const pomdp::State> history, double uncertainty,
               Rng& rng) const override;

 private:
  std::shared_ptr<const GoalDistanceValue> goal_;
  MovesToGoal via_;
};

// sum_{k<n} gamma^k: the discounted count of n steps (the scenarios' leaf values use it too).
double geometric(double gamma, double n);

}  // namespace ropras3::planner::heuristics
