// Closed-loop regression gates (CTest label `regression`): ROP-RaS3 in MuJoCo on fixed seeds
// at a fixed simulation budget, so every run of the same binary gives the same episodes.
// Each gate is the success count and mean total reward measured with this exact setup
// (command beside each), written down here; a change that makes the agent worse fails it.
// Never lower a gate to make a change pass: investigate, or re-measure for a deliberate change
// and say why in the commit.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "sim/episode.h"

namespace ropras3::sim {
namespace {

struct Gate {
  const char* world;
  int episodes;
  int sims;
  std::uint64_t seed;
  int min_successes;
  double min_mean_reward;
};

void run_gate(const Gate& g) {
  const World world = World::load(std::string(ROPRAS3_SOURCE_DIR) + "/worlds/" + g.world + ".xml");
  const WorldPlanning planning(world);
  EpisodeSettings s;
  s.planner = "rop";
  s.budget = planner::solvers::Budget::sims(g.sims);
  s.particles = 500;
  int successes = 0;
  double total = 0;
  for (int k = 0; k < g.episodes; ++k) {
    const auto rec = run_episode(world, planning, s, episode_seed(g.seed, k));
    successes += rec["success"].get<bool>() ? 1 : 0;
    total += rec["total_reward"].get<double>();
  }
  const double mean = total / g.episodes;
  std::printf("%s: %d/%d successes, mean total reward %.2f\n", g.world, successes, g.episodes,
              mean);
  EXPECT_GE(successes, g.min_successes) << g.world;
  EXPECT_GE(mean, g.min_mean_reward) << g.world;
}

// Measured 2026-12-14 on the 2-core AMD EPYC dev machine:
//   ropras3 run --world lightdark --sims 200 --particles 500 --episodes 30 --seed 2026
//   -> 29/30 successes (97 %), mean total reward 91.3 (paper, 0.1 s per plan: 100 %, 97.2).
// Re-measured 2026-12-16 after histories with a reading became localised (entropy 0) in the
// tree: 29/30, 91.35 — the gate stays where it was.
TEST(ClosedLoop, LightDarkRopRas3) {
  run_gate({"lightdark", 30, 200, 2026, 29, 91.3 - 0.05});
}

}  // namespace
}  // namespace ropras3::sim
