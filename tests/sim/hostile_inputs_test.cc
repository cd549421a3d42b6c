// Hostile inputs to the `ropras3` command, each refused with a message naming the file or flag
// and the field, and nothing on disk changed (issue 18). The table runs the real binary in a
// fresh folder holding the case's files, and compares the folder before and after.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "world_test_util.h"

namespace ropras3 {
namespace {
namespace fs = std::filesystem;

struct Hostile {
  const char* name;
  std::map<std::string, std::string> files;  // set up in the case's folder
  std::string args;                          // after `ropras3`, run in that folder
  std::vector<std::string> expect;           // substrings of the error output
};

std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    std::ifstream in(e.path(), std::ios::binary);
    out[fs::relative(e.path(), dir).string()] =
        e.is_regular_file() ? std::string(std::istreambuf_iterator<char>(in), {}) : "<dir>";
  }
  return out;
}

// Exit status and stderr of `ropras3 ARGS` run in `dir`.
std::pair<int, std::string> run_cli(const fs::path& dir, const std::string& args) {
  const std::string cmd =
      "cd '" + dir.string() + "' && '" + ROPRAS3_CLI + "' " + args + " 2>&1 >/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return {-1, "popen failed"};
  std::string err;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) err.append(buf, n);
  return {pclose(p), err};
}

std::string world(const std::string& body, const std::string& custom = "") {
  // Three steps an episode, so a case that runs one is quick.
  return sim::testing::mini_world(body, R"(<numeric name="max_steps" data="3"/>)" + custom);
}

const std::string kWalled = world(R"(<geom type="box" pos="8.25 6.5 0.5" size="1.75 0.2 0.5"/>
    <geom type="box" pos="6.5 8.25 0.5" size="0.2 1.75 0.5"/>)");

const std::vector<Hostile>& cases() {
  static const std::vector<Hostile> all = {
      // Flags.
      {"particles_negative", {}, "run --particles -1 --out o.jsonl", {"--particles", "-1"}},
      {"particles_huge", {}, "run --particles 4294967297 --out o.jsonl", {"--particles"}},
      {"seed_negative", {}, "run --seed -1 --out o.jsonl", {"--seed"}},
      {"seed_2_64", {}, "run --seed 18446744073709551616 --out o.jsonl", {"--seed"}},
      {"budget_nan", {}, "run --budget nan --out o.jsonl", {"--budget"}},
      {"epsilon_nan", {}, "run --epsilon nan --out o.jsonl", {"--epsilon"}},
      {"max_plans_negative", {}, "run --max-plans -1 --out o.jsonl", {"--max-plans"}},
      {"unknown_planner", {}, "run --planner foo --out o.jsonl", {"planner 'foo'"}},
      {"set_text", {}, "run --set tree_depth=deep --out o.jsonl", {"--set", "tree_depth"}},
      // Worlds.
      {"world_malformed",
       {{"w.xml", "<mujoco><worldbody>"}},
       "run --world w.xml --out o.jsonl",
       {"w.xml", "MJCF"}},
      {"world_walled_in_goal",
       {{"w.xml", kWalled}},
       "run --world w.xml --out o.jsonl",
       {"w.xml", "site 'spawn0'", "no goal is reachable"}},
      {"inspect_walled_in_goal",
       {{"w.xml", kWalled}},
       "world inspect w.xml",
       {"w.xml", "site 'spawn0'"}},
      {"world_spawn_in_wall",
       {{"w.xml", world(R"(<geom type="box" pos="1 1 0.5" size="0.6 0.6 0.5"/>)")}},
       "run --world w.xml --out o.jsonl",
       {"w.xml", "site 'spawn0'", "inside an obstacle"}},
      {"world_tree_depth_0",
       {{"w.xml", world("", R"(<numeric name="tree_depth" data="0"/>)")}},
       "run --world w.xml --sims 2 --out o.jsonl",
       {"w.xml", "tree_depth"}},
      {"inspect_tree_depth_0",
       {{"w.xml", world("", R"(<numeric name="tree_depth" data="0"/>)")}},
       "world inspect w.xml",
       {"w.xml", "tree_depth"}},
      {"set_task_parameter",
       {{"w.xml", world("")}},
       "run --world w.xml --set goal_reward=5 --out o.jsonl",
       {"w.xml", "--set goal_reward"}},
      // Results files.
      {"out_is_notes",
       {{"w.xml", world("")}, {"notes.txt", "a\nb"}},
       "run --world w.xml --sims 2 --out notes.txt",
       {"notes.txt"}},
      {"out_is_a_folder",
       {{"w.xml", world("")}, {"d/x", ""}},
       "run --world w.xml --sims 2 --out d",
       {"'d'", "not a regular file"}},
      {"report_notes", {{"notes.txt", "a\nb"}}, "report notes.txt", {"notes.txt:1"}},
      {"report_wrong_type",
       {{"r.jsonl", R"({"episode": 0, "total_reward": "lots"})"
                    "\n"}},
       "report r.jsonl",
       {"r.jsonl:1", "total_reward"}},
      {"report_number_overflow",
       {{"r.jsonl", R"({"episode": 0, "total_reward": 1e400})"
                    "\n"}},
       "report r.jsonl",
       {"r.jsonl:1"}},
      {"report_no_episode",
       {{"r.jsonl", R"({"success": true})"
                    "\n"}},
       "report r.jsonl",
       {"r.jsonl:1", "episode"}},
      {"resume_without_episode",
       {{"w.xml", world("")},
        {"o.jsonl", R"({"success": true})"
                    "\n"}},
       "run --world w.xml --sims 2 --out o.jsonl",
       {"o.jsonl:1", "episode"}},
  };
  return all;
}

class HostileInput : public ::testing::TestWithParam<Hostile> {};

TEST_P(HostileInput, IsRefusedByNameAndChangesNothing) {
  const Hostile& c = GetParam();
  const fs::path dir =
      fs::temp_directory_path() / ("ropras3_hostile_" + std::to_string(::getpid())) / c.name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& [name, text] : c.files) {
    fs::create_directories((dir / name).parent_path());
    std::ofstream(dir / name, std::ios::binary) << text;
  }
  const auto before = snapshot(dir);
  const auto [status, err] = run_cli(dir, c.args);
  EXPECT_NE(status, 0) << "accepted: ropras3 " << c.args << "\n" << err;
  for (const std::string& s : c.expect)
    EXPECT_NE(err.find(s), std::string::npos) << s << " in:\n" << err;
  EXPECT_EQ(err.find("terminate called"), std::string::npos) << err;
  EXPECT_EQ(snapshot(dir), before) << "ropras3 " << c.args << " changed its folder";
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Cli, HostileInput, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Hostile>& p) {
                           return std::string(p.param.name);
                         });

// The same folder check catches a second run on a results file in use: refused by the lock.
TEST(HostileInput, ResumeWithOtherParticlesIsRefusedAndLeavesTheFile) {
  const fs::path dir =
      fs::temp_directory_path() / ("ropras3_hostile_" + std::to_string(::getpid())) / "resume";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "w.xml") << world("");
  const auto [ok, first] =
      run_cli(dir, "run --world w.xml --sims 2 --particles 30 --out o.jsonl --quiet");
  ASSERT_EQ(ok, 0) << first;
  const auto before = snapshot(dir);
  const auto [status, err] =
      run_cli(dir, "run --world w.xml --sims 2 --particles 40 --episodes 2 --out o.jsonl --quiet");
  EXPECT_NE(status, 0);
  EXPECT_NE(err.find("o.jsonl"), std::string::npos) << err;
  EXPECT_NE(err.find("--particles"), std::string::npos) << err;
  EXPECT_EQ(snapshot(dir), before);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ropras3
