// States and observations of the generative models: fixed-size, allocation-free values, so
// particle sets are flat arrays and a simulation step never touches the heap.
#pragma once

#include <array>
#include <cstdint>

namespace ropras3::planner::pomdp {

// The largest state: four drones and the target, three coordinates each.
inline constexpr int kMaxStateDims = 15;

// A state of one of the models. Its layout (which entries of x are used, and how) belongs to
// the model that made it; `t` counts primitive steps since the episode began (the horizon) and
// `terminal` marks absorbing states (goal, danger, capture, horizon).
struct State {
  std::array<double, kMaxStateDims> x{};
  std::int32_t t = 0;
  bool terminal = false;
};

// One primitive step's observation. `reading` says whether a sensor reading was received;
// its values sit in v[0 .. n) with a layout the model defines (a position reading, or the
// drones' own positions followed by the target reading).
struct Observation {
  std::array<double, kMaxStateDims> v{};
  std::uint8_t n = 0;
  bool reading = false;
  bool terminal = false;  // the agent is told when the episode ends (goal reached, etc.)
};

// A discretised observation, used as the edge label from an action node to a history node.
using ObsKey = std::uint64_t;

}  // namespace ropras3::planner::pomdp
