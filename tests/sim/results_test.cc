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

}  // namespace
}  // namespace ropras3::sim::experiment
