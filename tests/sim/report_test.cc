// The results table: every column a researcher needs, and rows that never merge runs whose
// settings differ (issue 17, "Report").
#include "sim/experiment/report.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

namespace ropras3::sim::experiment {
namespace {
using nlohmann::json;

json base_record(int episode) {
  return {{"world", "worlds/maze2d.xml"},
          {"world_hash", "fnv1a64:aaaa000000000000"},
          {"planner", "rop"},
          {"heuristic", "entropy"},
          {"budget", {{"sims", 100}}},
          {"seed", 1},
          {"particles", 1000},
          {"epsilon", 0.0},
          {"max_plans", 0},
          {"episode", episode}};
}

// The table's body rows (Markdown: lines starting "| " after the two header lines).
std::vector<std::string> body_rows(const std::string& md) {
  std::vector<std::string> rows;
  std::istringstream in(md);
  std::string line;
  int n = 0;
  while (std::getline(in, line))
    if (line.rfind("| ", 0) == 0 && n++ > 0) rows.push_back(line);
  return rows;
}

std::vector<json> four_episodes() {
  std::vector<json> recs;
  const double rewards[] = {700, 700, -100, 500};
  for (int i = 0; i < 4; ++i) {
    json r = base_record(i);
    r["success"] = rewards[i] > 0;
    r["outcome"] = rewards[i] > 0 ? "goal" : "danger";
    r["total_reward"] = rewards[i];
    r["discounted_reward"] = rewards[i] / 2;
    r["steps"] = 100 + 10 * i;
    r["plans"] = 10;
    r["plan_seconds"] = 2.0;
    r["sbmp_calls"] = 50;
    r["sbmp_failures"] = i == 0 ? 10 : 0;
    // Two plans with stats and one step without a plan: 100 and 120 simulations, mean 110.
    r["trajectory"] = json::array({{{"plan", {{"simulations", 100}}}},
                                   {{"action", "N"}},
                                   {{"plan", {{"simulations", 120}}}}});
    recs.push_back(r);
  }
  return recs;
}

TEST(Report, HasEveryColumnAResearcherNeeds) {
  const std::vector<json> recs = four_episodes();
  const std::string md = format_report(recs, ReportFormat::Markdown);
  // Total reward: mean 450; deviations 250, 250, -550, 50: sample sd = sqrt(430000 / 3) =
  // 378.6, se = 189.3; discounted: half of it. Steps 100..130: sd 12.91, se 6.45. 3 of 4:
  // Wilson 95 % interval [30.06, 95.44] %. 2 s over 10 plans: 200 ms a plan.
  EXPECT_NE(md.find("| maze2d | rop | entropy | 100 sims | 1000 | 1 | 4 | 75 [30, 95] | 3 goal, "
                    "1 danger | 450.0 (189.3) | 225.0 (94.6) | 115.0 (6.5) | 10.0 | 200.00 | 110 | "
                    "5.0 |"),
            std::string::npos)
      << md;
  const std::string csv = format_report(recs, ReportFormat::Csv);
  EXPECT_NE(csv.find("world,world_hash,planner,heuristic,epsilon,budget,max_plans,particles,seed,"
                     "episodes,success_pct,success_lo_pct,success_hi_pct,outcome_goal,outcome_"
                     "danger,mean_reward,reward_stderr,mean_discounted_reward,discounted_reward_"
                     "stderr,steps,steps_stderr,planning_calls,plan_seconds,sims_per_plan,ref_"
                     "fail_pct\n"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find("maze2d,fnv1a64:aaaa000000000000,rop,entropy,0,100 sims,0,1000,1,4,75.00,"
                     "30.06,95.44,3,1,450.000,189.297,225.000,94.648,115.000,6.455,10.00,0.200000,"
                     "110.0,5.00\n"),
            std::string::npos)
      << csv;
}

// The paper's "# episodes" is planning calls per episode: the column says so, and the footnote
// keeps the paper's name; "episodes" counts episodes.
TEST(Report, ColumnNamesSayWhatTheyAre) {
  const std::string md = format_report(four_episodes(), ReportFormat::Markdown);
  const std::string header = md.substr(0, md.find('\n'));
  EXPECT_NE(header.find("| planning calls ¹ |"), std::string::npos) << header;
  EXPECT_EQ(header.find("# episodes"), std::string::npos) << header;
  EXPECT_NE(md.find("¹ planning calls per episode (mean): the paper's \"# episodes\""),
            std::string::npos)
      << md;
  const std::string csv = format_report(four_episodes(), ReportFormat::Csv);
  EXPECT_NE(csv.find(",planning_calls,"), std::string::npos) << csv;
}

// Records that differ in any setting that changes results are separate rows, each saying the
// setting; records of one run merge into one row.
TEST(Report, NeverMergesRunsWithDifferentSettings) {
  std::vector<json> recs = {base_record(0), base_record(1)};
  auto variant = [&](const char* field, json value) {
    json r = base_record(0);
    r[field] = value;
    recs.push_back(r);
  };
  variant("particles", 500);
  variant("seed", 2);
  variant("max_plans", 40);
  variant("world_hash", "fnv1a64:bbbb000000000000");
  variant("set", {{"tree_depth", 4}});
  variant("epsilon", 0.1);
  variant("heuristic", "uniform");
  variant("budget", {{"seconds", 0.1}});
  variant("planner", "pomcp");
  const std::string md = format_report(recs, ReportFormat::Markdown);
  const std::vector<std::string> rows = body_rows(md);
  ASSERT_EQ(rows.size(), 10u) << md;
  auto has = [&](const std::string& s) {
    return std::any_of(rows.begin(), rows.end(),
                       [&](const std::string& r) { return r.find(s) != std::string::npos; });
  };
  EXPECT_TRUE(has("| maze2d @aaaa0000 | rop | entropy | 100 sims | 1000 | 1 | 2 |")) << md;
  EXPECT_TRUE(has("| 100 sims | 500 | 1 | 1 |")) << md;
  EXPECT_TRUE(has("| 100 sims | 1000 | 2 | 1 |")) << md;
  EXPECT_TRUE(has("| 100 sims, ≤ 40 plans |")) << md;
  EXPECT_TRUE(has("| maze2d @bbbb0000 |")) << md;  // one name, two world files: their hashes
  EXPECT_TRUE(has("| maze2d tree_depth=4 |")) << md;
  EXPECT_TRUE(has("| rop | entropy ε=0.1 |")) << md;
  EXPECT_TRUE(has("| rop | uniform |")) << md;
  EXPECT_TRUE(has("| 0.1 s |")) << md;
  EXPECT_TRUE(has("| pomcp |")) << md;
  // The same file under another path is the same world: one row, no hash in its name.
  json moved = base_record(2);
  moved["world"] = "/elsewhere/maze2d.xml";
  const std::string one = format_report({base_record(0), moved}, ReportFormat::Markdown);
  ASSERT_EQ(body_rows(one).size(), 1u) << one;
  EXPECT_NE(one.find("| maze2d | rop |"), std::string::npos) << one;
}

// Rows come in the order of their worlds' names, not of their hashes.
TEST(Report, RowsAreInTheOrderOfTheWorldsNames) {
  json zeta = base_record(0), alpha = base_record(0);
  zeta["world"] = "worlds/zeta.xml";
  zeta["world_hash"] = "fnv1a64:0000000000000000";
  alpha["world"] = "worlds/alpha.xml";
  alpha["world_hash"] = "fnv1a64:ffffffffffffffff";
  const std::vector<std::string> rows =
      body_rows(format_report({zeta, alpha}, ReportFormat::Markdown));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].rfind("| alpha |", 0), 0u) << rows[0];
  EXPECT_EQ(rows[1].rfind("| zeta |", 0), 0u) << rows[1];
}

// A record from before the run's identity named the default heuristic shows the one it used.
TEST(Report, DefaultHeuristicShowsTheOneResolved) {
  json r = base_record(0);
  r["heuristic"] = "default";
  r["heuristic_used"] = "drone";
  const std::string md = format_report({r}, ReportFormat::Markdown);
  EXPECT_NE(md.find("| rop | drone |"), std::string::npos) << md;
}

// Records edited by hand with fields missing or of other types still report, with "-".
TEST(Report, MissingSummaryFieldsShowADash) {
  json r = {{"episode", 0}, {"success", true}, {"discounted_reward", "lots"}, {"world_hash", 5}};
  const std::string md = format_report({r}, ReportFormat::Markdown);
  EXPECT_NO_THROW(format_report({r}, ReportFormat::Csv));
  EXPECT_NE(md.find("| 1 unrecorded | - | - | - |"), std::string::npos) << md;
}

}  // namespace
}  // namespace ropras3::sim::experiment
