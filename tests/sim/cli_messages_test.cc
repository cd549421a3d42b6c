// What the `ropras3` command says when a flag is wrong, and what its help says (issue 17,
// "--help texts"; issue 18 item 10): one line naming the flag, readable bounds, "not a number"
// for a word, and flags that exist. Runs the real binary.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>

namespace ropras3 {
namespace {
namespace fs = std::filesystem;

struct Ran {
  int status = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

fs::path case_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("ropras3_cli_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// `ropras3 ARGS` run in `dir`.
Ran run(const fs::path& dir, const std::string& args) {
  const std::string cmd =
      "cd '" + dir.string() + "' && '" + ROPRAS3_CLI + "' " + args + " > stdout.txt 2> stderr.txt";
  Ran r;
  r.status = std::system(cmd.c_str());
  r.out = slurp(dir / "stdout.txt");
  r.err = slurp(dir / "stderr.txt");
  fs::remove(dir / "stdout.txt");
  fs::remove(dir / "stderr.txt");
  return r;
}

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

TEST(CliMessages, BudgetAndSimsTogetherAreRefused) {
  const fs::path dir = case_dir("budget_and_sims");
  const Ran r = run(dir, "run --world lightdark --budget 0.1 --sims 5 --out o.jsonl");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("--budget 0.1 and --sims 5 together"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not both"), std::string::npos) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir / "o.jsonl"));
}

TEST(CliMessages, AnUnknownFlagIsOneLineNamingItAndTheHelp) {
  const fs::path dir = case_dir("unknown_flag");
  const Ran r = run(dir, "run --buget 1");
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(r.err,
            "ropras3 run: unknown flag --buget (did you mean --budget?); `ropras3 run --help` "
            "lists the flags\n");
  EXPECT_EQ(r.out, "");  // not the whole help
  const Ran c = run(dir, "runn");
  EXPECT_NE(c.err.find("ropras3: unknown command 'runn' (valid: world, run, bench, report, "
                       "render)"),
            std::string::npos)
      << c.err;
  EXPECT_EQ(lines(c.err), 1) << c.err;
}

// CLI11's ranges printed DBL_MAX as 309 digits and called a word "not in range".
TEST(CliMessages, BoundsAreReadableAndAWordIsNotANumber) {
  const fs::path dir = case_dir("bounds");
  std::ofstream(dir / "x.jsonl") << "";
  struct Case {
    const char* args;
    const char* says;
  };
  const Case cases[] = {
      {"run --budget abc", "ropras3 run: --budget: 'abc' is not a number\n"},
      {"run --budget -1", "ropras3 run: --budget: must be a finite number > 0, not -1\n"},
      {"run --budget 1e400", "ropras3 run: --budget: must be a finite number > 0, not 1e400\n"},
      {"run --sims 0", "ropras3 run: --sims: must be a whole number ≥ 1, not 0\n"},
      {"run --episodes 1.5", "ropras3 run: --episodes: '1.5' is not a whole number\n"},
      {"run --width 9000",
       "ropras3 run: --width: must be a whole number from 16 to 8192, not "
       "9000\n"},
      {"run --epsilon nan", "ropras3 run: --epsilon: 'nan' is not a number\n"},
      {"run --seed -1",
       "ropras3 run: --seed: must be a whole number from 0 to 18446744073709551615, not -1\n"},
      {"run --jobs x", "ropras3 run: --jobs: 'x' is not a number\n"},
      {"render x.jsonl --episode -2",
       "ropras3 render: --episode: must be a whole number ≥ 0, "
       "not -2\n"},
  };
  for (const Case& c : cases) {
    const Ran r = run(dir, c.args);
    EXPECT_NE(r.status, 0) << c.args;
    EXPECT_EQ(r.err, c.says) << c.args;
    EXPECT_EQ(r.err.find("range"), std::string::npos) << r.err;
  }
  // Help shows the bounds short too.
  const Ran h = run(dir, "run --help");
  EXPECT_EQ(h.status, 0);
  EXPECT_EQ(h.out.find("179769313"), std::string::npos) << h.out;
  EXPECT_NE(h.out.find("NUMBER > 0"), std::string::npos) << h.out;
}

TEST(CliMessages, RenderEpisodeSaysItCountsFromZero) {
  const Ran r = run(case_dir("render_help"), "render --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("counting from 0"), std::string::npos) << r.out;
}

// A live recording encodes beside the planner, so `run` defaults to x264's cheapest preset and
// `render` (offline) to veryfast; a preset x264 does not have is refused.
TEST(CliMessages, VideoPresetDefaultsDifferForRunAndRender) {
  const Ran run_help = run(case_dir("preset_run"), "run --help");
  EXPECT_TRUE(std::regex_search(run_help.out, std::regex(R"(--video-preset[^\n]*=ultrafast)")))
      << run_help.out;
  const Ran render_help = run(case_dir("preset_render"), "render --help");
  EXPECT_TRUE(std::regex_search(render_help.out, std::regex(R"(--video-preset[^\n]*=veryfast)")))
      << render_help.out;
  const Ran bad =
      run(case_dir("preset_bad"),
          "run --world lightdark --sims 5 --video v.mp4 --video-preset quick --out o.jsonl");
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.err.find("--video-preset"), std::string::npos) << bad.err;
}

// The message for an episode recorded without a trace names flags that `run` has.
TEST(CliMessages, TheTraceErrorNamesFlagsThatExist) {
  const fs::path dir = case_dir("trace_flag");
  std::ofstream(dir / "r.jsonl") << R"({"episode": 0, "success": true})"
                                 << "\n";
  const Ran r = run(dir, "render r.jsonl --episode 0 -o x.mp4");
  EXPECT_NE(r.status, 0);
  ASSERT_NE(r.err.find("no \"trace\" field"), std::string::npos) << r.err;
  const std::string run_help = run(dir, "run --help").out;
  const std::regex flag("--[a-z][a-z-]*");
  int named = 0;
  for (auto it = std::sregex_iterator(r.err.begin(), r.err.end(), flag);
       it != std::sregex_iterator(); ++it, ++named)
    EXPECT_NE(run_help.find(it->str()), std::string::npos) << it->str() << " in " << r.err;
  EXPECT_GT(named, 0) << r.err;
}

// `world inspect`, `world frame` and `world reference` take the world names `run` takes.
TEST(CliMessages, WorldInspectTakesTheNamesRunTakes) {
  const fs::path dir = case_dir("inspect_name");
  const Ran r = run(dir, "world inspect lightdark");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("worlds/lightdark.xml"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("scenario  lightdark"), std::string::npos) << r.out;
  const Ran bad = run(dir, "world inspect nosuchworld");
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.err.find("unknown world 'nosuchworld'"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("maze2d"), std::string::npos) << bad.err;  // the valid names
  EXPECT_EQ(lines(bad.err), 1) << bad.err;
}

// The same results file twice: its episodes count once, and stderr says which were dropped.
TEST(CliMessages, ReportSaysPlainlyWhichDuplicatesItDropped) {
  const fs::path dir = case_dir("report_duplicates");
  std::ofstream(dir / "r.jsonl")
      << R"({"episode": 0, "world": "w.xml", "planner": "rop", "seed": 1, "success": true})"
      << "\n"
      << R"({"episode": 1, "world": "w.xml", "planner": "rop", "seed": 1, "success": false})"
      << "\n";
  fs::copy_file(dir / "r.jsonl", dir / "copy.jsonl");
  const Ran r = run(dir, "report r.jsonl copy.jsonl");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("copy.jsonl: episodes 0, 1 of run"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("already in r.jsonl; dropped"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("| w | rop | - | - | - | 1 | 2 | 50 [9, 91] |"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace ropras3
