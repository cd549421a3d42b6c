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
#include "sim/world/world_files.h"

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
  b.world = ropras3::sim::world::source_tree() + "/worlds/" + g.world + ".xml";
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
// Re-measured 2026-12-17 after the step record's particle sample got its own random stream
// (issue 16: the agent's stream no longer pays for what is recorded, so every seed's episode
// changed): 29/30, 89.88.
// Re-set 2026-12-24 for value visits, now the default (SolverOptions::value_visits: at the
// widening cap a node's visit goes to the macro action of the largest UCB1 score, not to one
// drawn by reference weight; planner/README.md): 29/30, 89.85, 35 steps.
// Re-set 2026-12-24 for the mean backup, now the default (SolverOptions::mean_backup: V(h) the
// visit-weighted mean of its actions' Q instead of Algorithm 2's soft maximum; planner/README.md):
// 29/30, 89.77, 36 steps.
// Re-set 2026-12-24 for the mean backup's blend below 50 visits, now the default
// (SolverOptions::mean_backup_visits: a node of fewer visits mixes the soft maximum into the
// mean by N(h) / 50; planner/README.md): 29/30, 89.89, 34 steps (paired with the
// 29/30 above: one won only with the blend, one only without).
// Re-set 2026-12-24 for action probes, now the default (SolverOptions::action_probes: a new
// macro action is first scored on 4 draws of its node's belief, their mean a prior on its Q
// counted as one visit; planner/README.md): 29/30, 90.02, 33 steps (the one
// failure a timeout, as before); 5.8 planning calls an episode.
// Re-set 2026-12-24 for the belief's re-seeding when a reading leaves it on a handful of
// distinct states under noise-free motion (ParticleBelief::collapse_ess, pomdp/belief.h):
// 30/30, 96.72, 33 steps. The one failure above (episode 24) had its belief collapse onto a
// point 0.57 m from a reading, for good (copies of a point never spread without motion noise),
// and timed out short of the goal.
TEST(ClosedLoop, LightDarkRopRas3) {
  run_gate({"lightdark", 30, 200, 500, 2026, 30, 96.72 - 0.05});
}

// Measured 2026-12-16 on the 2-core AMD EPYC dev machine, on the corridor maze (then
// worlds/maze2d.xml, now worlds/maze2d_corridors.xml unchanged, from `tools/worlds/maze2d.py
// --layout corridors`), with moves stepping from the robot's setpoint:
//   ropras3 run --world maze2d_corridors --sims 200 --episodes 10 --seed 2026   (1000 particles)
//   -> 7/10 successes (70 %), mean total reward 289.7, 303 steps (paper, 1 s per plan: 100 %,
//   761). The three failures end in a danger zone.
// Doubled 2026-12-17 (issue 12): ten episodes cannot tell a change from noise (the fixed
// planner's first ten gave 7/10 again with 286.8, its next ten 8/10), so the gate runs 20
// episodes, and its thresholds are the planner *before* the fixes on those 20 (the same
// command with --episodes 20, at commit 62fc8e7): 15/20 (75 %), mean total reward 362.46, 375
// steps; all five failures in a danger zone. The fixed planner: 15/20, 368.44, 316 steps (its
// five failures also in danger zones). The gate took 386 s in a fresh-machine run of
// tools/test.sh and 934 s beside other work at load 5-8.
// Re-set 2026-12-17 for the record's own random stream (issue 16), which re-draws every
// seed's episode and changes nothing else (tests/sim/episode_test.cc shows recording 0 or 32
// particles gives the same episode): the same planner now gives 10/20 (50 %, Wilson 95 %
// [30, 70]), mean total reward 82.53, against 15/20 ([53, 89]) on the old streams. The two
// intervals overlap: that is the spread of 20 episodes of this maze, and why this gate reads
// a regression only when it is large. All ten failures are danger zones.
// Re-measured 2026-12-23 with re-seeded particles that no longer keep an ended copy's flag
// (pomdp/belief.cc): 11/20, mean total reward 122.81; 703 s beside two other runs on 2 cores.
// Re-set 2026-12-24 for value visits, now the default (SolverOptions::value_visits: at the
// widening cap a node's visit goes to the macro action of the largest UCB1 score, not to one
// drawn by reference weight; planner/README.md): 10/20, 37.11, 429
// steps (eight danger zones, two timeouts); paired with the 11/20 above, 4 won only with
// value visits and 5 only without (exact McNemar p 1.0).
// Re-set 2026-12-24 for the mean backup, now the default (SolverOptions::mean_backup: V(h) the
// visit-weighted mean of its actions' Q instead of Algorithm 2's soft maximum; planner/README.md):
// 14/20, 350.26, 497 steps (four danger zones, two timeouts); paired with the 10/20 above, 6 won
// only with the mean backup and 2 only without (exact McNemar p 0.29).
// Re-set 2026-12-24 for the mean backup's blend below 50 visits, now the default
// (SolverOptions::mean_backup_visits: a node of fewer visits mixes the soft maximum into the
// mean by N(h) / 50; planner/README.md): 13/20, 276.02, 440 steps (five danger zones, two
// timeouts); paired with the 14/20 above, 4 won only with the blend and 5 only without (p 1.0).
// Re-set 2026-12-24 for action probes, now the default (SolverOptions::action_probes: a new
// macro action is first scored on 4 draws of its node's belief, their mean a prior on its Q
// counted as one visit; planner/README.md): 10/20, 2.32, 377 steps (nine
// danger zones, one timeout); paired with the 13/20 above, 4 won only with the probes, 7
// only without (exact McNemar p 0.55). 14 minutes
// of wall time on one core beside another run.
// Re-set 2026-12-25 for balanced trees, now the default (motion::RrtSettings::balance: each
// RRT-Connect iteration grows the smaller tree, as VAMP's does; bench/README.md): 11/20,
// 116.38, 436 steps (seven danger zones, two timeouts); paired with the 10/20 above, 6 won only
// with balanced trees, 5 only without (exact McNemar p 1.0).
TEST(ClosedLoop, Maze2dCorridorsRopRas3) {
  run_gate({"maze2d_corridors", 20, 200, 1000, 2026, 11, 116.38 - 0.05});
}

// Measured 2026-12-17 on the 2-core AMD EPYC dev machine (loaded), on the Figure 1(b) maze
// (worlds/maze2d.xml, no planner entries) with the fixes of issue 12:
//   ropras3 run --world maze2d --sims 200 --episodes 10 --seed 2026   (1000 particles)
//   -> 6/10 successes (60 %), mean total reward 270.7, 493 steps: 5 of 6 from the northern
//   spawn, 1 of 4 from the southern; failures two danger zones, two timeouts (before the fixes,
//   the same command: 5/10, 261.5, 585 steps, four timeouts; paper, 1 s per plan: 100 %).
// Re-measured 2026-12-17 with the record's own random stream (issue 16): 6/10, 265.90.
// Re-set 2026-12-24 for value visits, now the default (SolverOptions::value_visits: at the
// widening cap a node's visit goes to the macro action of the largest UCB1 score, not to one
// drawn by reference weight; planner/README.md): 10/10, 760.68, 393
// steps. Over 100 episodes of seed 3031 at the same 200 simulations: 73 against 56 (29 won only
// with value visits, 12 only without, exact McNemar p 0.012).
// Re-set 2026-12-24 for the mean backup, now the default (SolverOptions::mean_backup: V(h) the
// visit-weighted mean of its actions' Q instead of Algorithm 2's soft maximum; planner/README.md):
// 10/10, 767.89, 321 steps. Over 100 episodes of seed 3031 at the same 200 simulations: 88
// against 73 (24 won only with the mean backup, 9 only without, exact McNemar p 0.014).
// Re-set 2026-12-24 for the mean backup's blend below 50 visits, now the default
// (SolverOptions::mean_backup_visits: a node of fewer visits mixes the soft maximum into the
// mean by N(h) / 50; planner/README.md): 8/10, 587.61, 524 steps (two timeouts). Over 100
// episodes of seed 3031 at 200 simulations: 84 against the mean's 88 (9 won only with the
// blend, 13 only without, exact McNemar p 0.52) and the soft maximum's 73.
// Re-set 2026-12-24 for action probes, now the default (SolverOptions::action_probes: a new
// macro action is first scored on 4 draws of its node's belief, their mean a prior on its Q
// counted as one visit; planner/README.md): 10/10, 761.21, 388 steps
// (against the 8/10 above, two timeouts). At the paper's 1 s: 30 of 30 against 28 (the
// README's rows).
// Re-set 2026-12-25 for balanced trees, now the default (motion::RrtSettings::balance: each
// RRT-Connect iteration grows the smaller tree, as VAMP's does; bench/README.md): 8/10,
// 598.86, 411 steps (two timeouts). Over 100 episodes of seed 3031 at the same 200
// simulations: 84 against 82 (11 won only with balanced trees, 9 only without, exact McNemar
// p 0.82); these 10 are among 30 of seed 2026, 25 against 27 (3 and 5, p 0.73); at the paper's
// 1 s, 28 of 30 both.
TEST(ClosedLoop, Maze2dFigure1bRopRas3) {
  run_gate({"maze2d", 10, 200, 1000, 2026, 8, 598.86 - 0.05});
}

// Measured 2026-12-17 on the 2-core AMD EPYC dev machine (loaded), with the planner-fidelity
// fixes of issue 12 (the localisation radius ten steps, navigation's default):
//   ropras3 run --world random3d_1 --sims 100 --episodes 20 --seed 1   (1000 particles)
//   -> 16/20 successes (80 %), mean total reward 519.3, 407 steps (before the fixes, the same
//   command: 7/20, -150.2; paper, 1 s per plan: 50 % entropy, 60 % uniform). The four failures:
//   two danger zones, two timeouts. The 20 episodes took 52 s of wall time on one core.
// Re-measured 2026-12-17 with the record's own random stream (issue 16): 16/20, 491.70.
// Re-measured 2026-12-23 with re-seeded particles that no longer keep an ended copy's flag
// (pomdp/belief.cc): 18/20, 611.69 (episodes 4 and 13 now reach the goal, a timeout and a
// danger zone before; what changed is only that a re-seeded copy of an ended particle, one in a
// danger zone or at the goal, is no longer refused after a landmark reading no particle explains).
// Re-set 2026-12-24 for value visits, now the default (SolverOptions::value_visits: at the
// widening cap a node's visit goes to the macro action of the largest UCB1 score, not to one
// drawn by reference weight; planner/README.md): 15/20, 445.90, 341
// steps (three danger zones, two timeouts): one episode won only with value visits, four only
// without (exact McNemar p 0.375, no difference 20 episodes can show). At the paper's budgets
// see the README's rows.
// Re-set 2026-12-24 for the mean backup, now the default (SolverOptions::mean_backup: V(h) the
// visit-weighted mean of its actions' Q instead of Algorithm 2's soft maximum; planner/README.md):
// 18/20, 650.31, 297 steps (one danger zone, one timeout); paired with the 15/20 above, 5 won
// only with the mean backup, 2 only without (exact McNemar p 0.45).
// Re-set 2026-12-24 for the mean backup's blend below 50 visits, now the default
// (SolverOptions::mean_backup_visits: a node of fewer visits mixes the soft maximum into the
// mean by N(h) / 50; planner/README.md): 17/20, 573.35, 266 steps (two danger zones, one
// timeout); paired with the 18/20 above, 2 won only with the blend, 3 only without (p 1.0).
// Re-set 2026-12-24 for action probes, now the default (SolverOptions::action_probes: a new
// macro action is first scored on 4 draws of its node's belief, their mean a prior on its Q
// counted as one visit; planner/README.md): 16/20, 488.64, 314 steps (three
// danger zones, one timeout); paired with the 17/20 above, 2 won only with the probes, 3 only
// without (p 1.0). Under a minute on one core.
// Re-set 2026-12-25 for balanced trees, now the default (motion::RrtSettings::balance: each
// RRT-Connect iteration grows the smaller tree, as VAMP's does; bench/README.md): 18/20,
// 647.82, 322 steps (one danger zone, one timeout); paired with the 16/20 above, 2 won only with
// balanced trees, none only without (exact McNemar p 0.5).
TEST(ClosedLoop, Random3d1RopRas3) {
  run_gate({"random3d_1", 20, 100, 1000, 1, 18, 647.82 - 0.05});
}

// Measured 2026-12-17 on the 2-core AMD EPYC dev machine (loaded): Drone Tag replans when a
// macro action ends and values leaves by the pursuit estimate (issue 12, defect 6):
//   ropras3 run --world dronetag --sims 1000 --episodes 20 --seed 1   (1000 particles)
//   -> 14/20 captures (70 %), mean total reward 338.6, 114 steps, 23 plans (before the fixes,
//   the same command: 10/20, 239.0, 36 plans; paper, 1 s per plan: 89 %, 423). The six
//   failures run out of the 40 planning calls. The 20 episodes took 55 s on one core.
// Re-measured 2026-12-17 with the record's own random stream (issue 16): 14/20, 338.02.
// Re-measured 2026-12-23 (2-core AMD EPYC, AVX-512) after four changes (planner/README.md):
// macro actions of up to 10 moves (5 before); a belief that re-seeds when every
// particle predicted a capture the truth did not make; the target wrapping at the drones'
// centre box, as the paper's does (before, it could stop for good in a strip along each wall,
// easy prey: a harder task than the old threshold measured); and the sampling heuristic
// sending, half the time, a second drone to where the fleeing target comes back in through
// the boundary. The same command: 20/20 captures, mean total reward 486.765, 132 steps, 13.8
// plans. On the paper's target without the last change: 14/20, 328.18 (six lost only then,
// exact McNemar p 0.031); the old planner on the old target: 14/20, 338.0. The 20 episodes
// took 20 s on one core.
// Re-set 2026-12-24 for value visits, now the default (SolverOptions::value_visits: at the
// widening cap a node's visit goes to the macro action of the largest UCB1 score, not to one
// drawn by reference weight; planner/README.md): 20/20, 487.25, 128
// steps.
// Re-set 2026-12-24 for the mean backup, now the default (SolverOptions::mean_backup: V(h) the
// visit-weighted mean of its actions' Q instead of Algorithm 2's soft maximum; planner/README.md):
// 20/20, 491.43, 86 steps.
// Re-set 2026-12-24 for the mean backup's blend below 50 visits, now the default
// (SolverOptions::mean_backup_visits: a node of fewer visits mixes the soft maximum into the
// mean by N(h) / 50; planner/README.md): 20/20, 491.02, 90 steps.
// Re-set 2026-12-24 for action probes, now the default (SolverOptions::action_probes: a new
// macro action is first scored on 4 draws of its node's belief, their mean a prior on its Q
// counted as one visit; planner/README.md): 20/20, 490.21, 98 steps,
// 10.3 planning calls. Under a minute on one core.
TEST(ClosedLoop, DroneTagRopRas3) {
  run_gate({"dronetag", 20, 1000, 1000, 1, 20, 490.21 - 0.05});
}

}  // namespace
}  // namespace ropras3::sim::experiment
