// Suite files: the committed suites load, bad files are refused naming file and field, and
// shards partition a suite's episodes.
#include "sim/experiment/suite.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

namespace ropras3::sim::experiment {
namespace {
namespace fs = std::filesystem;

fs::path write_suite(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("ropras3_suite_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

TEST(Suite, CommittedSuitesLoadAndPairEveryPlannerOnOneSeed) {
  const auto names = committed_suite_names();
  for (const char* want : {"smoke", "paper", "paper-tenth", "epsilon"})
    EXPECT_NE(std::find(names.begin(), names.end(), want), names.end()) << want;
  for (const std::string& name : names) {
    SCOPED_TRACE(name);
    const Suite s = load_suite(name, "out");
    ASSERT_FALSE(s.runs.empty());
    for (const SuiteRun& r : s.runs) {
      EXPECT_EQ(r.batch.seed, s.runs[0].batch.seed) << r.label;
      EXPECT_EQ(fs::path(r.batch.out).parent_path(), fs::path("out"));
    }
  }
  const Suite smoke = load_suite("smoke", "out");
  EXPECT_EQ(smoke.runs.size(), 4u * 5u);  // four scenarios x five planners
  EXPECT_EQ(smoke.runs[0].batch.episode.budget.simulations, 20);
  const Suite paper = load_suite("paper", "out");
  for (const SuiteRun& r : paper.runs) {
    EXPECT_EQ(r.batch.episodes, 30);
    EXPECT_EQ(r.batch.seed, 2026u);
    const bool light_dark = fs::path(r.batch.world).stem() == "lightdark";
    EXPECT_DOUBLE_EQ(r.batch.episode.budget.seconds, light_dark ? 0.1 : 1.0) << r.label;
  }
  const Suite eps = load_suite("epsilon", "out");
  ASSERT_EQ(eps.runs.size(), 6u);
  EXPECT_DOUBLE_EQ(eps.runs[5].batch.episode.epsilon, 0.5);
}

TEST(Suite, BadFilesAreRefusedNamingFileAndField) {
  struct Case {
    const char* text;
    const char* field;
  };
  const Case cases[] = {
      {R"({"groups": [{"worlds": ["lightdark"], "planners": ["rop", "magic"], "budgets": [1]}]})",
       "groups[0].planners[1]: unknown planner 'magic'"},
      {R"({"groups": [{"worlds": ["nowhere"], "planners": ["rop"], "budgets": [1]}]})",
       "groups[0].worlds[0]"},
      {R"({"groups": [{"worlds": ["lightdark"], "planners": ["rop"], "budgets": [-1]}]})",
       "groups[0].budgets[0]"},
      {R"({"groups": [{"worlds": ["lightdark"], "planners": ["rop"], "budgets": [{"sims": 0}]}]})",
       "groups[0].budgets[0].sims"},
      {R"({"groups": [{"worlds": ["lightdark"], "planners": ["rop"], "budgets": [1], "epsilons": [2]}]})",
       "groups[0].epsilons[0]"},
      {R"({"groups": [{"worlds": ["lightdark"], "planners": ["rop"], "budgets": [1], "heuristics": ["best"]}]})",
       "groups[0].heuristics[0]: unknown heuristic 'best'"},
      {R"({"groups": [{"worlds": ["lightdark"], "planners": ["rop"], "budget": [1]}]})",
       "groups[0].budget: unknown key"},
      {R"({"episodes": 0, "groups": [{"worlds": ["lightdark"], "planners": ["rop"], "budgets": [1]}]})",
       "episodes: must be a whole number >= 1"},
      {R"({"seed": -3, "groups": []})", "seed"},
      {R"({"groups": []})", "groups: must be a non-empty list"},
      {R"({"groups": [{"worlds": ["lightdark"], "planners": ["rop", "rop"], "budgets": [1]}]})",
       "listed twice"},
      {R"({"groups": [)", "not JSON"},
  };
  int i = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    const fs::path f = write_suite("bad" + std::to_string(i++) + ".json", c.text);
    try {
      load_suite(f.string(), "out");
      ADD_FAILURE() << "expected a refusal";
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(f.string()), std::string::npos) << what;
      EXPECT_NE(what.find(c.field), std::string::npos) << what;
    }
  }
  EXPECT_THROW(load_suite("no-such-suite", "out"), std::invalid_argument);
}

TEST(Suite, ShardsPartitionTheEpisodesDeterministically) {
  const fs::path f = write_suite("shard.json", R"({"episodes": 3, "groups": [
      {"worlds": ["lightdark"], "planners": ["rop", "pomcp"], "budgets": [{"sims": 5}]},
      {"worlds": ["maze2d"], "planners": ["rop"], "budgets": [0.5], "episodes": 2}]})");
  const Suite s = load_suite(f.string(), "out");
  ASSERT_EQ(s.runs.size(), 3u);
  EXPECT_EQ(s.episodes(), 8);
  for (int n : {1, 2, 3, 5, 9}) {
    SCOPED_TRACE(n);
    std::vector<std::set<int>> seen(s.runs.size());
    int total = 0;
    for (int i = 0; i < n; ++i) {
      const auto part = shard_episodes(s, Shard{i, n});
      EXPECT_EQ(part, shard_episodes(s, Shard{i, n}));
      int size = 0;
      for (std::size_t r = 0; r < part.size(); ++r)
        for (int k : part[r]) {
          EXPECT_TRUE(seen[r].insert(k).second) << "episode in two shards";
          ++size;
        }
      // Round-robin: shard sizes differ by at most one.
      EXPECT_LE(std::abs(size - 8 / n), 1);
      total += size;
    }
    EXPECT_EQ(total, 8);
  }
  // A shard's files are its own, beside the others'.
  const Suite one = load_suite(f.string(), "out", Shard{1, 4});
  EXPECT_NE(one.runs[0].batch.out.find(".shard-1-of-4.jsonl"), std::string::npos);
}

TEST(Suite, ShardTextIsChecked) {
  EXPECT_EQ(parse_shard("0/1").count, 1);
  EXPECT_EQ(parse_shard("3/4").index, 3);
  for (const char* bad : {"4/4", "-1/2", "1", "1/0", "a/b", "1/2/3", ""})
    EXPECT_THROW(parse_shard(bad), std::invalid_argument) << bad;
}

}  // namespace
}  // namespace ropras3::sim::experiment
