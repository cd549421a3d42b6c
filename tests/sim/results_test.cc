#include "sim/experiment/results.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace ropras3::sim::experiment {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

json identity() {
  return {{"world", "worlds/maze2d.xml"},
          {"planner", "rop"},
          {"heuristic", "entropy"},
          {"budget", {{"sims", 100}}},
          {"seed", 1}};
}

fs::path temp_file(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("ropras3_results_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  fs::remove(dir / name);
  return dir / name;
}

TEST(ResultsFile, ResumesAndDropsTruncatedLine) {
  const fs::path p = temp_file("resume.jsonl");
  {
    ResultsFile f(p.string(), identity());
    EXPECT_TRUE(f.done().empty());
    f.append({{"episode", 0}, {"success", true}, {"total_reward", 700.0}});
    f.append({{"episode", 2}, {"success", false}, {"total_reward", -80.0}});
  }
  {  // a run killed mid-write leaves half a line
    std::ofstream out(p, std::ios::app);
    out << R"({"episode": 3, "succ)";
  }
  ResultsFile again(p.string(), identity());
  EXPECT_EQ(again.done(), (std::set<int>{0, 2}));
  again.append({{"episode", 3}, {"success", true}, {"total_reward", 600.0}});
  const auto recs = read_results(p.string());
  ASSERT_EQ(recs.size(), 3u);
  EXPECT_EQ(recs[2]["episode"], 3);
  EXPECT_EQ(recs[2]["planner"], "rop") << "records carry the run identity";
}

TEST(ResultsFile, RefusesADifferentRun) {
  const fs::path p = temp_file("mismatch.jsonl");
  { ResultsFile(p.string(), identity()).append({{"episode", 0}}); }
  json other = identity();
  other["planner"] = "pomcp";
  try {
    ResultsFile f(p.string(), other);
    FAIL() << "expected a refusal";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("planner"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--out"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_results(p.string()).size(), 1u) << "existing results stay intact";
}

std::string contents(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// A file that is not a results file, given as --out, is refused and left as it was: it used to
// be cut to its last newline before its first line was checked ("a\nb" became "a\n"; a
// one-line note without a newline was erased and the run went on).
TEST(ResultsFile, AFileThatIsNotOursIsRefusedUntouched) {
  for (const std::string& text : {std::string("a\nb"), std::string("my notes"),
                                  std::string(R"({"episode": 0, "planner": "rop"})") + "\nnotes"}) {
    SCOPED_TRACE(text);
    const fs::path p = temp_file("notes.txt");
    { std::ofstream(p, std::ios::binary) << text; }
    EXPECT_THROW(ResultsFile(p.string(), identity()), std::runtime_error);
    EXPECT_EQ(contents(p), text);
  }
}

// Devices and FIFOs are never read or written as results: /dev/zero has no end and no newline,
// /dev/full takes nothing.
TEST(ResultsFile, DevicesAreRefusedByName) {
  for (const char* dev : {"/dev/zero", "/dev/full", "/dev/null"}) {
    SCOPED_TRACE(dev);
    try {
      ResultsFile f(dev, identity());
      FAIL() << "expected a refusal";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(dev), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
    }
    EXPECT_THROW(read_results(dev), std::runtime_error);
  }
}

TEST(ResultsFile, UnwritablePathIsAClearError) {
  try {
    ResultsFile f("/proc/ropras3-cannot-write/x.jsonl", identity());
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/proc/ropras3-cannot-write/x.jsonl"), std::string::npos);
  }
}

TEST(Report, AggregatesThePapersColumns) {
  std::vector<json> recs;
  const double rewards[] = {700, 700, -100, 500};
  for (int i = 0; i < 4; ++i) {
    json r = identity();
    r["episode"] = i;
    r["success"] = rewards[i] > 0;
    r["total_reward"] = rewards[i];
    r["steps"] = 100 + 10 * i;
    r["plans"] = 10;
    r["sbmp_calls"] = 50;
    r["sbmp_failures"] = i == 0 ? 10 : 0;
    // Two plans with stats and one step without a plan: 100 and 120 simulations, mean 110.
    r["trajectory"] = json::array({{{"plan", {{"simulations", 100}}}},
                                   {{"action", "N"}},
                                   {{"plan", {{"simulations", 120}}}}});
    recs.push_back(r);
  }
  const std::string md = format_report(recs, ReportFormat::Markdown);
  // mean 450; deviations 250, 250, -550, 50: sample sd = sqrt(430000 / 3) = 378.6, se = 189.3;
  // 3 of 4: Wilson 95 % interval [30.06, 95.44] %.
  EXPECT_NE(md.find("| maze2d | rop | entropy | 100 sims | 110 | 4 | 10 | 75 [30, 95] | 450.0 "
                    "(189.3) | 115 | 5.0 |"),
            std::string::npos)
      << md;
  const std::string csv = format_report(recs, ReportFormat::Csv);
  EXPECT_NE(
      csv.find("maze2d,rop,entropy,100 sims,110.0,4,10.00,75.00,30.06,95.44,450.000,189.297,115.00,"
               "5.00"),
      std::string::npos)
      << csv;
}

}  // namespace
}  // namespace ropras3::sim::experiment
