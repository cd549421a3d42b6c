// Episodes run end to end against MuJoCo at a small fixed simulation budget; the same seed
// gives the same trajectory; an interrupted batch resumes without duplicates.
#include "sim/experiment/episode.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "sim/experiment/batch.h"
#include "sim/experiment/results.h"
#include "sim/world/world_files.h"
#include "world_test_util.h"

namespace ropras3::sim::experiment {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

std::string world_path(const std::string& name) {
  return ropras3::sim::world::source_tree() + "/worlds/" + name + ".xml";
}

EpisodeSettings small(int sims) {
  EpisodeSettings s;
  s.budget = planner::solvers::Budget::sims(sims);
  s.particles = 200;
  return s;
}

// The trajectory without the wall-clock fields (those differ run to run).
json strip_timing(json traj) {
  for (auto& step : traj)
    if (step.contains("plan")) {
      step["plan"].erase("seconds");
      step["plan"].erase("wall_seconds");
      step["plan"].erase("sbmp_seconds");
    }
  return traj;
}

TEST(Episode, LightDarkRunsToTheEndAndIsDeterministic) {
  const world::World world = world::World::load(world_path("lightdark"));
  const WorldPlanning planning(world);
  const json a = to_json(run_episode(world, planning, small(50), 1234));
  ASSERT_GT(a["steps"].get<int>(), 0);
  EXPECT_NE(a["outcome"], "unfinished");
  EXPECT_EQ(a["trajectory"].size(), a["steps"].get<std::size_t>());
  EXPECT_GE(a["plans"].get<int>(), 1);
  const json& first = a["trajectory"][0];
  for (const char* f : {"t", "plan", "action", "actual", "true", "obs", "reward", "belief"})
    EXPECT_TRUE(first.contains(f)) << "a step records " << f;
  EXPECT_EQ(first["belief"]["particles"].size(), 32u);
  double total = 0;
  for (const auto& s : a["trajectory"]) total += s["reward"].get<double>();
  EXPECT_NEAR(total, a["total_reward"].get<double>(), 1e-9);

  const json b = to_json(run_episode(world, planning, small(50), 1234));
  EXPECT_EQ(strip_timing(a["trajectory"]), strip_timing(b["trajectory"]));
  const json c = to_json(run_episode(world, planning, small(50), 99));
  EXPECT_NE(strip_timing(a["trajectory"]), strip_timing(c["trajectory"]));
}

// The record's particle sample has its own random stream: how many particles are recorded
// changes nothing about the episode itself.
TEST(Episode, RecordingFewerParticlesChangesNothingElse) {
  const world::World world = world::World::load(world_path("maze2d"));
  const WorldPlanning planning(world);
  EpisodeSettings s = small(10);
  s.max_steps = 15;  // the belief's particles slip: every update draws from the agent's stream
  const EpisodeRecord a = run_episode(world, planning, s, 5);
  s.recorded_particles = 0;
  const EpisodeRecord b = run_episode(world, planning, s, 5);
  s.recorded_particles = 200;  // the whole belief, with its weights (what a video records)
  const EpisodeRecord c = run_episode(world, planning, s, 5);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  ASSERT_EQ(a.trajectory.size(), c.trajectory.size());
  bool weights_differ = false;
  for (std::size_t k = 0; k < a.trajectory.size(); ++k) {
    const StepRecord &x = a.trajectory[k], &y = b.trajectory[k], &z = c.trajectory[k];
    EXPECT_EQ(x.belief.particles.size(), 32u);
    EXPECT_TRUE(x.belief.weights.empty()) << "a sample drawn by weight has equal shares";
    EXPECT_TRUE(y.belief.particles.empty());
    ASSERT_EQ(z.belief.particles.size(), 200u);
    ASSERT_EQ(z.belief.weights.size(), 200u);
    EXPECT_DOUBLE_EQ(*std::max_element(z.belief.weights.begin(), z.belief.weights.end()), 1.0);
    for (double w : z.belief.weights) weights_differ = weights_differ || w < 0.999;
    for (const StepRecord* o : {&y, &z}) {
      EXPECT_EQ(x.belief.mean, o->belief.mean) << "step " << k;
      EXPECT_EQ(x.actual, o->actual) << "step " << k;
      EXPECT_EQ(x.truth.robots, o->truth.robots) << "step " << k;
    }
  }
  EXPECT_TRUE(weights_differ) << "readings reweight the belief between resamplings";
  EXPECT_EQ(a.total_reward, b.total_reward);
  EXPECT_EQ(a.total_reward, c.total_reward);
}

TEST(Episode, Maze2dClosesTheLoop) {
  const world::World world = world::World::load(world_path("maze2d"));
  const WorldPlanning planning(world);
  EpisodeSettings s = small(20);
  s.max_steps = 60;  // enough to plan, act, sense and replan many times, in seconds
  const json a = to_json(run_episode(world, planning, s, 7));
  EXPECT_GT(a["plans"].get<int>(), 1);
  EXPECT_GT(a["sbmp_calls"].get<long>(), 0);
  // The robot really moved in MuJoCo.
  const auto& start = a["start"]["robots"][0];
  const auto& end = a["trajectory"].back()["true"]["robots"][0];
  EXPECT_NE(start, end);
  const json b = to_json(run_episode(world, planning, s, 7));
  EXPECT_EQ(strip_timing(a["trajectory"]), strip_timing(b["trajectory"]));
}

// Steps from each plan to the next (the last plan: to the episode's end), and whether a
// reading arrived before a macro action's last step.
struct MacroRuns {
  std::vector<int> planned, executed;
  bool reading_mid_macro = false;
};
MacroRuns macro_runs(const json& rec) {
  MacroRuns r;
  const json& traj = rec["trajectory"];
  for (std::size_t i = 0; i < traj.size(); ++i) {
    if (!traj[i].contains("plan")) continue;
    const auto& p = traj[i]["plan"];
    const int len = int(p["macro"].get<std::string>().size()) / p["robots"].get<int>();
    std::size_t j = i + 1;
    while (j < traj.size() && !traj[j].contains("plan")) ++j;
    r.planned.push_back(len);
    r.executed.push_back(int(j - i));
    for (std::size_t k = i; k < j && int(k - i) < len - 1; ++k)
      if (traj[k]["obs"]["reading"].get<bool>()) r.reading_mid_macro = true;
  }
  return r;
}

// Drone Tag's world says replan_on_reading 0: a run is 40 macro actions, each executed whole
// even when the drones sense the target midway (every step then brings a reading). With the
// rule forced on, the same episode replans at the first reading.
TEST(Episode, DroneTagExecutesWholeMacroActionsDespiteReadings) {
  const world::World world = world::World::load(world_path("dronetag"));
  const WorldPlanning planning(world);
  EpisodeSettings s = small(30);
  s.max_plans = 12;
  const std::uint64_t seed = 7437057917263961963ULL;  // senses the target at plan 2, captures at 5
  const json a = to_json(run_episode(world, planning, s, seed));
  EXPECT_FALSE(a["replan_on_reading"].get<bool>());
  const MacroRuns ra = macro_runs(a);
  ASSERT_TRUE(ra.reading_mid_macro) << "the seed should sense the target within a macro action";
  for (std::size_t i = 0; i + 1 < ra.planned.size(); ++i)
    EXPECT_EQ(ra.executed[i], ra.planned[i]) << "plan " << i;
  s.replan_on_reading = 1;
  const json b = to_json(run_episode(world, planning, s, seed));
  EXPECT_TRUE(b["replan_on_reading"].get<bool>());
  const MacroRuns rb = macro_runs(b);
  bool cut = false;
  for (std::size_t i = 0; i + 1 < rb.planned.size(); ++i) cut |= rb.executed[i] < rb.planned[i];
  EXPECT_TRUE(cut) << "replanning on readings cuts a macro action short";
}

// With no budget given, a batch plans for its world's time: Light-Dark's 0.1 s (the paper's),
// 1 s elsewhere; a budget given is kept.
TEST(Batch, AnUnsetBudgetIsTheWorldsPlanningTime) {
  BatchSettings s;
  s.world = world_path("lightdark");
  EXPECT_DOUBLE_EQ(Batch(s).settings().episode.budget.seconds, 0.1);
  s.world = world_path("maze2d");
  EXPECT_DOUBLE_EQ(Batch(s).settings().episode.budget.seconds, 1.0);
  s.episode.budget = planner::solvers::Budget::sims(7);
  EXPECT_EQ(Batch(s).settings().episode.budget.simulations, 7);
  EXPECT_EQ(Batch(s).settings().episode.budget.seconds, 0);
}

TEST(Batch, InterruptedRunResumesWithoutDuplicates) {
  const fs::path out =
      fs::temp_directory_path() / ("ropras3_batch_" + std::to_string(::getpid()) + ".jsonl");
  fs::remove(out);
  BatchSettings s;
  s.world = world_path("lightdark");
  s.episode = small(20);
  s.episodes = 2;
  s.jobs = 2;
  s.out = out.string();
  s.progress = false;
  const BatchSummary first = run_batch(s);
  EXPECT_EQ(first.ran, 2);
  s.episodes = 4;  // the "interrupted" run asked for 4 and got 2
  const BatchSummary second = run_batch(s);
  EXPECT_EQ(second.skipped, 2);
  EXPECT_EQ(second.ran, 2);
  const auto recs = read_results(out.string());
  std::multiset<int> eps;
  for (const auto& r : recs) eps.insert(r["episode"].get<int>());
  EXPECT_EQ(eps, (std::multiset<int>{0, 1, 2, 3}));
  // A resumed episode is the one a fresh run would have produced.
  fs::path fresh = out;
  fresh += ".fresh";
  fs::remove(fresh);
  s.out = fresh.string();
  const BatchSummary all = run_batch(s);
  for (const auto& r : recs) {
    for (const auto& q : all.records) {
      if (q["episode"] == r["episode"]) {
        EXPECT_EQ(strip_timing(q["trajectory"]), strip_timing(r["trajectory"]));
      }
    }
  }
  fs::remove(out);
  fs::remove(fresh);
}

}  // namespace
}  // namespace ropras3::sim::experiment

namespace ropras3::sim::experiment {
namespace {
using nlohmann::json;

TEST(WorldPlanning, ReadsTheReferencePlannerSettingsFromTheWorld) {
  const world::World maze = world::World::load(testing::world_path("maze2d_corridors"));
  const WorldPlanning planning(maze);
  const auto& s = planning.motion().settings();
  EXPECT_EQ(s.max_iterations, 30000);
  EXPECT_DOUBLE_EQ(s.range, 4.0);
  EXPECT_TRUE(s.extend_to_collision);
  EXPECT_LE(s.max_seconds, 0) << "no clock cap: the same seed plans the same";
  const world::World plain = world::World::load(testing::world_path("random3d_1"));
  const WorldPlanning plain_planning(plain);
  EXPECT_EQ(plain_planning.motion().settings().max_iterations, 4000);
}

TEST(WorldPlanning, RefusesABadIterationCapByName) {
  const std::string path = testing::write_temp_world(
      testing::mini_world("", R"(<numeric name="rrt_max_iterations" data="0"/>)"));
  const world::World w = world::World::load(path);
  try {
    WorldPlanning p(w);
    FAIL() << "rrt_max_iterations = 0 was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rrt_max_iterations"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(Episode, DroneTagEndsAfterTheWorldsPlanningCalls) {
  const world::World world = world::World::load(testing::world_path("dronetag"));
  const WorldPlanning planning(world);
  EpisodeSettings s;
  s.budget = planner::solvers::Budget::sims(4);
  s.particles = 100;
  const json a = to_json(run_episode(world, planning, s, 3));
  EXPECT_EQ(a["max_plans"].get<int>(), 40) << "worlds/dronetag.xml: max_plans";
  EXPECT_LE(a["plans"].get<int>(), 40);
  if (a["outcome"] != "captured") {
    EXPECT_EQ(a["plans"].get<int>(), 40);
  }
  EXPECT_GT(a["steps"].get<int>(), 40) << "macro actions of several steps per planning call";
  s.max_plans = 3;  // an explicit cap wins over the world's
  EXPECT_LE(run_episode(world, planning, s, 3).plans, 3);
}

}  // namespace
}  // namespace ropras3::sim::experiment

namespace ropras3::sim::experiment {
namespace {

TEST(WorldPlanning, ABadWorldEntryNamesTheFileWhenAnEpisodeStarts) {
  const std::string path = testing::write_temp_world(
      testing::mini_world("", R"(<numeric name="max_plans" data="2.5"/>)"));
  const world::World w = world::World::load(path);
  const WorldPlanning planning(w);
  EpisodeSettings s;
  s.budget = planner::solvers::Budget::sims(2);
  s.particles = 20;
  try {
    (void)run_episode(w, planning, s, 1);
    FAIL() << "max_plans = 2.5 was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path), std::string::npos) << m;
    EXPECT_NE(m.find("max_plans"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace ropras3::sim::experiment
