// One run writes a results file at a time (an advisory lock), and a report counts each episode
// of a run once however many files repeat it (issue 18: two runs on one --out both ran
// everything, and the report counted 80 runs for 40 episodes).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "sim/experiment/results.h"
#include "sim/experiment/run_identity.h"

namespace ropras3::sim::experiment {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

json identity() {
  return {{"world", "worlds/maze2d.xml"}, {"planner", "rop"}, {"heuristic", "entropy"},
          {"budget", {{"sims", 100}}},    {"seed", 1},        {"particles", 1000}};
}

fs::path temp_file(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("ropras3_lock_" + std::to_string(::getpid()) + "_" + name);
  fs::remove(p);
  return p;
}

TEST(ResultsLock, ASecondWriterIsRefusedWhileTheFirstRuns) {
  const fs::path p = temp_file("a.jsonl");
  {
    ResultsFile first(p.string(), identity());
    first.append({{"episode", 0}});
    try {
      ResultsFile second(p.string(), identity());
      FAIL() << "two writers on one file";
    } catch (const std::runtime_error& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(p.string()), std::string::npos) << m;
      EXPECT_NE(m.find("another ropras3 run"), std::string::npos) << m;
    }
    first.append({{"episode", 1}});
  }
  // Once the first has ended, the file resumes.
  ResultsFile again(p.string(), identity());
  EXPECT_EQ(again.done(), (std::set<int>{0, 1}));
  fs::remove(p);
}

TEST(ResultsLock, ARefusedWriterReleasesTheLock) {
  const fs::path p = temp_file("b.jsonl");
  { ResultsFile(p.string(), identity()).append({{"episode", 0}}); }
  json other = identity();
  other["particles"] = 10;
  EXPECT_THROW(ResultsFile(p.string(), other), std::runtime_error);
  EXPECT_NO_THROW(ResultsFile(p.string(), identity())) << "the refusal left no lock behind";
  fs::remove(p);
}

TEST(ReportDuplicates, RepeatedEpisodesCountOnceAndAreNamed) {
  auto rec = [](int episode, double reward) {
    json r = identity();
    r["episode"] = episode;
    r["total_reward"] = reward;
    return r;
  };
  json other_run = rec(0, 5);
  other_run["seed"] = 2;
  const std::vector<ResultsOf> files = {
      {"a.jsonl", {rec(0, 1), rec(1, 2), rec(1, 3)}},
      {"b.jsonl", {rec(0, 4), other_run}},
  };
  std::vector<std::string> dropped;
  const std::vector<json> kept = unique_episodes(files, dropped);
  ASSERT_EQ(kept.size(), 3u) << "episodes 0 and 1 of seed 1, episode 0 of seed 2";
  EXPECT_EQ(kept[0]["total_reward"], 1) << "the first is kept";
  EXPECT_EQ(kept[1]["total_reward"], 2);
  EXPECT_EQ(kept[2]["seed"], 2);
  ASSERT_EQ(dropped.size(), 2u);
  EXPECT_NE(dropped[0].find("a.jsonl: episode 1 of run ("), std::string::npos) << dropped[0];
  EXPECT_NE(dropped[0].find("already in a.jsonl"), std::string::npos) << dropped[0];
  EXPECT_NE(dropped[1].find("b.jsonl: episode 0"), std::string::npos) << dropped[1];
  EXPECT_NE(dropped[1].find("seed=1"), std::string::npos) << "names the run: " << dropped[1];
}

}  // namespace
}  // namespace ropras3::sim::experiment
