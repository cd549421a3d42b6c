// The particles a tree node keeps of the states that reached it (the sample its simulations
// start from, its uncertainty and its leaf values are worked out from).
//
// Every state up to kNodeParticles, then a uniform sample of all that reached the node
// (reservoir sampling): the n-th state replaces a random kept one with probability
// kNodeParticles / n, so a draw from the kept particles is still a draw from every state that
// reached the node. Why bounded: the busiest nodes of a 1 s plan are reached tens of thousands
// of times, and a vector of states that doubles from 16 k to 32 k copies 2 MB into 4 MB of fresh
// pages: measured (bench_deadline, POMCP in Maze2D at 1 s, about 120 k simulations a plan),
// 4-5 ms inside one simulation, past the plan's deadline; the memory (128 bytes a state) and
// the cost of an uncertainty estimate grew the same way. Below the bound nothing is drawn from
// the generator, so plans of small trees are unchanged.
#pragma once

#include <cstdint>
#include <vector>

#include "planner/pomdp/state.h"
#include "planner/random.h"

namespace ropras3::planner::solvers {

inline constexpr std::size_t kNodeParticles = 4096;

// Adds s, which just reached the node, to its kept particles; `reached` counts every state that
// reached it (this one included, after the call).
inline void keep_particle(std::vector<pomdp::State>& kept, std::uint64_t& reached,
                          const pomdp::State& s, Rng& rng) {
  ++reached;
  if (kept.size() < kNodeParticles) {
    kept.push_back(s);
    return;
  }
  const std::uint64_t j = rng.below(reached);
  if (j < kNodeParticles) kept[std::size_t(j)] = s;
}

}  // namespace ropras3::planner::solvers
