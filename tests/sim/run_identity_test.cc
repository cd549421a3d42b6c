// A results file holds one run: resuming with any setting that changes results (particles,
// epsilon, max-plans, an edited world, …) is refused naming the file and the setting, and the
// file is left as it was. Defaults are named, so asking for the default is the same run.
#include "sim/experiment/run_identity.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>

#include "sim/experiment/batch.h"
#include "sim/experiment/results.h"
#include "world_test_util.h"

namespace ropras3::sim::experiment {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

std::string contents(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string mini(double goal_reward) {
  return testing::mini_world(
      "", fmt::format(R"(<numeric name="goal_reward" data="{}"/>)", goal_reward));
}

BatchSettings tiny(const std::string& world, const fs::path& out) {
  BatchSettings s;
  s.world = world;
  s.episode.budget = planner::solvers::Budget::sims(2);
  s.episode.particles = 20;
  s.episode.max_steps = 2;
  s.episodes = 1;
  s.jobs = 1;
  s.out = out.string();
  s.progress = false;
  return s;
}

TEST(RunIdentity, ModelHashFollowsTheWorldsContents) {
  const std::string a = testing::write_temp_world(mini(100), "a");
  const std::string h1 = model_hash(world::World::load(a).model());
  EXPECT_EQ(h1, model_hash(world::World::load(a).model())) << "the same file, the same hash";
  EXPECT_EQ(h1.rfind("fnv1a64:", 0), 0u) << h1;
  const std::string b = testing::write_temp_world(mini(5000), "b");
  EXPECT_NE(h1, model_hash(world::World::load(b).model()));
}

TEST(RunIdentity, ResumeRefusesEverySettingThatChangesResults) {
  const fs::path out =
      fs::temp_directory_path() / ("ropras3_identity_" + std::to_string(::getpid()) + ".jsonl");
  fs::remove(out);
  const std::string world = testing::write_temp_world(mini(100));
  const BatchSettings base = tiny(world, out);
  ASSERT_EQ(run_batch(base).ran, 1);
  const std::string before = contents(out);
  const json rec = read_results(out.string()).at(0);
  for (const char* f : {"particles", "epsilon", "max_plans", "world_hash", "heuristic"})
    EXPECT_TRUE(rec.contains(f)) << "a record carries " << f;
  EXPECT_EQ(rec["heuristic"], "entropy") << "the default heuristic is named as resolved";
  EXPECT_EQ(rec["max_plans"], 0) << "the world sets no cap: 0 (none)";

  struct Case {
    const char* field;
    std::function<void(BatchSettings&)> change;
  };
  const std::vector<Case> cases = {
      {"particles", [](BatchSettings& s) { s.episode.particles = 30; }},
      {"epsilon", [](BatchSettings& s) { s.episode.epsilon = 0.2; }},
      {"max_plans", [](BatchSettings& s) { s.episode.max_plans = 5; }},
      {"heuristic", [](BatchSettings& s) { s.episode.heuristic = "uniform"; }},
      {"budget", [](BatchSettings& s) { s.episode.budget = planner::solvers::Budget::sims(3); }},
      {"seed", [](BatchSettings& s) { s.seed = 2; }},
      // The same path, its goal_reward edited (issue 18: 100 and 5000 were mixed in a report).
      {"world_hash", [&](BatchSettings&) { std::ofstream(world) << mini(5000); }},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.field);
    BatchSettings s = base;
    s.episodes = 2;  // a resume that would run episode 1
    c.change(s);
    try {
      (void)Batch(s).run();
      FAIL() << "resumed with another " << c.field;
    } catch (const std::runtime_error& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(out.string()), std::string::npos) << m;
      EXPECT_NE(m.find(c.field), std::string::npos) << m;
    }
    EXPECT_EQ(contents(out), before) << "the file is left as it was";
    std::ofstream(world) << mini(100);  // as it was
  }

  // Asking for what the defaults resolve to is the same run: it resumes.
  BatchSettings same = base;
  same.episodes = 2;
  same.episode.heuristic = "entropy";
  same.episode.max_plans = 0;
  const BatchSummary resumed = run_batch(same);
  EXPECT_EQ(resumed.skipped, 1);
  EXPECT_EQ(resumed.ran, 1);
  fs::remove(out);
}

// A file written before these settings were recorded cannot be checked against them: refused.
TEST(RunIdentity, ARecordWithoutASettingIsRefused) {
  const fs::path out =
      fs::temp_directory_path() / ("ropras3_identity_old_" + std::to_string(::getpid()) + ".jsonl");
  json id = {{"world", "w.xml"},
             {"planner", "rop"},
             {"heuristic", "entropy"},
             {"budget", {{"sims", 2}}},
             {"seed", 1}};
  {
    std::ofstream o(out);
    json old = id;
    old["episode"] = 0;
    o << old.dump() << "\n";
  }
  const std::string before = contents(out);
  id["particles"] = 1000;
  try {
    ResultsFile f(out.string(), id);
    FAIL() << "an old file was resumed unchecked";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("particles"), std::string::npos) << m;
    EXPECT_NE(m.find("not recorded"), std::string::npos) << m;
    EXPECT_NE(m.find(out.string()), std::string::npos) << m;
  }
  EXPECT_EQ(contents(out), before);
  fs::remove(out);
}

}  // namespace
}  // namespace ropras3::sim::experiment
