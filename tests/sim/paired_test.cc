// The paired report pairs runs episode by episode and reports the statistics of stats.h.
#include "sim/experiment/paired.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

namespace ropras3::sim::experiment {
namespace {
using nlohmann::json;

json record(const std::string& planner, int episode, bool success, double reward,
            const std::string& world = "worlds/maze2d.xml") {
  return {{"world", world},           {"planner", planner},    {"heuristic", "default"},
          {"budget", {{"sims", 20}}}, {"seed", 2026},          {"episode", episode},
          {"success", success},       {"total_reward", reward}};
}

// 12 episodes: rop succeeds in 10, pomcp in 2, both in 2: 8 discordant pairs for rop, 0 against.
std::vector<json> twelve_pairs() {
  std::vector<json> r;
  for (int k = 0; k < 12; ++k) {
    r.push_back(record("rop", k, k < 10, k < 10 ? 100.0 + k : -10.0));
    r.push_back(record("pomcp", k, k < 2, k < 2 ? 90.0 + k : -20.0));
  }
  return r;
}

TEST(PairedReport, PairsEpisodesAndReportsMcNemarAndIntervals) {
  const std::string csv = format_paired_report(twelve_pairs(), "rop", ReportFormat::Csv);
  const auto line = csv.substr(csv.find('\n') + 1);
  // world, budget, rop default vs pomcp default, 12 pairs, 83 % vs 17 %, +67 pp,
  // McNemar p = 2 / 2^8 (8 discordant, all one way).
  EXPECT_EQ(line.substr(0, line.find(",83.33")), "maze2d,20 sims,rop,default,pomcp,default,12");
  EXPECT_NE(line.find(",66.67,"), std::string::npos) << line;
  EXPECT_NE(line.find(",0.0078125,8,0,"), std::string::npos) << line;
  // Rewards: pairs 0-1 and 10-11 differ by +10, pairs 2-9 by 120 + k: mean 1044 / 12 = 87.
  EXPECT_NE(line.find(",87.000,"), std::string::npos) << line;
  const std::string md = format_paired_report(twelve_pairs(), "rop", ReportFormat::Markdown);
  EXPECT_NE(md.find("| maze2d | 20 sims | rop default | pomcp default | 12 | 83 ["),
            std::string::npos)
      << md;
}

TEST(PairedReport, OnlyMatchingEpisodesOfTheSameCellArePaired) {
  auto r = twelve_pairs();
  r.push_back(record("pomcp", 40, true, 1.0));                         // no rop episode 40
  r.push_back(record("pomcp", 0, true, 1.0, "worlds/lightdark.xml"));  // another world
  const std::string csv = format_paired_report(r, "rop", ReportFormat::Csv);
  EXPECT_NE(csv.find("rop,default,pomcp,default,12,"), std::string::npos) << csv;
  EXPECT_EQ(csv.find("lightdark"), std::string::npos) << "no rop run there to pair with";
  EXPECT_THROW(format_paired_report(r, "bvamp", ReportFormat::Csv), std::invalid_argument);
  EXPECT_THROW(format_paired_report(r, "rop:uniform", ReportFormat::Csv), std::invalid_argument);
}

TEST(PairedReport, ReportDoesNotDependOnRecordOrder) {
  auto a = twelve_pairs();
  auto b = a;
  std::mt19937 rng(7);
  std::shuffle(b.begin(), b.end(), rng);
  sort_records(a);
  sort_records(b);
  EXPECT_EQ(a, b);
  EXPECT_EQ(format_report(a, ReportFormat::Markdown), format_report(b, ReportFormat::Markdown));
}

}  // namespace
}  // namespace ropras3::sim::experiment
