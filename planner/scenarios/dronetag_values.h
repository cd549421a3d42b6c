// Drone Tag's leaf values (the kit uses one, chosen by the world's capture_leaf).
#pragma once

#include "planner/heuristics/value.h"
#include "planner/pomdp/model.h"

namespace ropras3::planner::scenarios {

// Drone Tag: the capture reward discounted by the steps the closest drone needs to come within
// capture radius (distance / step, the target standing still), minus the step costs.
class CaptureValue final : public heuristics::ValueHeuristic {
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
class PursuitValue final : public heuristics::ValueHeuristic {
 public:
  explicit PursuitValue(const pomdp::Model& model, int lookahead = 80);
  double value(const pomdp::State& s, Rng& rng) const override;
  // The estimated steps to a capture from s (+infinity: none within the lookahead).
  double steps_to_capture(const pomdp::State& s) const;

 private:
  const pomdp::Model& model_;
  int lookahead_;
};

}  // namespace ropras3::planner::scenarios
