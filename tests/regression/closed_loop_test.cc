// Closed-loop regression gates (CTest label `regression`): ROP-RaS3 in MuJoCo on fixed seeds
// at a fixed simulation budget, so every run of the same binary gives the same episodes.
// Each gate is the success count and mean total reward measured with this exact setup
// (command beside each), written down here; a change that makes the agent worse fails it.
// Never lower a gate to make a change pass: investigate, or re-measure for a deliberate change
// and say why in the commit.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "sim/experiment/batch.h"

namespace ropras3::sim::experiment {
namespace {

struct Gate {
  const char* world;
  int episodes;
  int sims;
  std::size_t particles;
  std::uint64_t seed;
  int min_successes;
  double min_mean_reward;
};

// Runs the gate's episodes through run_batch, the code path of `ropras3 run`, so the command
// written beside each gate reproduces it. Two jobs: the episodes do not depend on the thread
// that runs them, only on their seeds.
void run_gate(const Gate& g) {
  BatchSettings b;
  b.world = std::string(ROPRAS3_SOURCE_DIR) + "/worlds/" + g.world + ".xml";
  b.episode.planner = "rop";
  b.episode.budget = planner::solvers::Budget::sims(g.sims);
  b.episode.particles = g.particles;
  b.episodes = g.episodes;
  b.seed = g.seed;
  b.jobs = 2;
  b.progress = false;
  b.out = ::testing::TempDir() + "ropras3-gate-" + g.world + ".jsonl";
  std::filesystem::remove(b.out);  // a fresh run, never a resumed one
  const BatchSummary summary = run_batch(b);
  ASSERT_EQ(summary.ran, g.episodes) << g.world;
  int successes = 0;
  double total = 0;
  for (const auto& rec : summary.records) {
    successes += rec["success"].get<bool>() ? 1 : 0;
    total += rec["total_reward"].get<double>();
  }
  const double mean = total / g.episodes;
  std::printf("%s: %d/%d successes, mean total reward %.2f\n", g.world, successes, g.episodes,
              mean);
  EXPECT_GE(successes, g.min_successes) << g.world;
  EXPECT_GE(mean, g.min_mean_reward) << g.world;
  std::filesystem::remove(b.out);
}

// Measured 2026-12-14 on the 2-core AMD EPYC dev machine:
//   ropras3 run --world lightdark --sims 200 --particles 500 --episodes 30 --seed 2026
//   -> 29/30 successes (97 %), mean total reward 91.3 (paper, 0.1 s per plan: 100 %, 97.2).
// Re-measured 2026-12-16 after histories with a reading became localised (entropy 0) in the
// tree: 29/30, 91.35 — the gate stays where it was.
// Re-set 2026-12-17 for a deliberate task change (issue 13): the world's bounds stopped moves at
// the 8 x 8 box's edge, and the agent localised against the edges (in these 30 episodes it never
// entered the light and bumped an edge 39 times). Now moves are free as in MAGIC's Light-Dark
// (bounds 8 m beyond the draw box, draw_xlo .. draw_yhi) and the same command gives 25/30 (83 %),
// mean total reward 63.54, 31 steps: one episode enters the light, the others search for the
// goal by its feedback, and the five failures are timeouts whose start lay 1.8-3.2 from its mean.
// Re-measured 2026-12-17 with the planner-fidelity fixes of issue 12 (the spread as the
// belief's uncertainty, observation keys on the lattice, the keep-out band escape, the new
// motion core): 29/30 (97 %), mean total reward 89.89, 34 steps; 27 of the 30 episodes enter
// the light and get a reading before heading for the goal, the one failure is a timeout.
TEST(ClosedLoop, LightDarkRopRas3) {
  run_gate({"lightdark", 30, 200, 500, 2026, 29, 89.89 - 0.05});
}

// Measured 2026-12-16 on the 2-core AMD EPYC dev machine, on the corridor maze (then
// worlds/maze2d.xml, now worlds/maze2d_corridors.xml unchanged, from `tools/worlds/maze2d.py
// --layout corridors`), with moves stepping from the robot's setpoint:
//   ropras3 run --world maze2d_corridors --sims 200 --episodes 10 --seed 2026   (1000 particles)
//   -> 7/10 successes (70 %), mean total reward 289.7, 303 steps (paper, 1 s per plan: 100 %,
//   761). The three failures end in a danger zone. The episodes took 362 s in all; the gate
//   took 228 s and 282 s in two fresh-machine ctest runs beside the other tests.
TEST(ClosedLoop, Maze2dCorridorsRopRas3) {
  run_gate({"maze2d_corridors", 10, 200, 1000, 2026, 7, 289.7 - 0.05});
}

}  // namespace
}  // namespace ropras3::sim::experiment
