// Hostile inputs to the `ropras3` command, each refused with a message naming the file or flag
// and the field, and nothing on disk changed (issue 18). The table runs the real binary in a
// fresh folder holding the case's files, and compares the folder before and after.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/world/world_files.h"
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

// Exit status and stderr of `ropras3 ARGS` run in `dir` (killed after 120 s: a case that
// hangs fails instead of stalling the suite).
std::pair<int, std::string> run_cli(const fs::path& dir, const std::string& args) {
  const std::string cmd =
      "cd '" + dir.string() + "' && timeout 120 '" + ROPRAS3_CLI + "' " + args + " 2>&1 >/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return {-1, "popen failed"};
  std::string err;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) err.append(buf, n);
  return {pclose(p), err};
}

// Exit status, stdout and stderr of `ropras3 ARGS` run in `dir`.
struct Ran {
  int status;
  std::string out, err;
};
Ran run_cli_output(const fs::path& dir, const std::string& args) {
  const fs::path err_file = dir / ".stderr";
  const auto [status, out] = [&] {
    const std::string cmd = "cd '" + dir.string() + "' && timeout 120 '" + ROPRAS3_CLI + "' " +
                            args + " 2>'" + err_file.string() + "'";
    FILE* p = popen(cmd.c_str(), "r");
    std::string text;
    char buf[4096];
    for (std::size_t n; p && (n = std::fread(buf, 1, sizeof buf, p)) > 0;) text.append(buf, n);
    return std::pair{p ? pclose(p) : -1, text};
  }();
  std::ifstream in(err_file);
  Ran r{status, out, std::string(std::istreambuf_iterator<char>(in), {})};
  fs::remove(err_file);
  return r;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("ropras3_hostile_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string world(const std::string& body, const std::string& custom = "") {
  // Three steps an episode, so a case that runs one is quick.
  return sim::testing::mini_world(body, R"(<numeric name="max_steps" data="3"/>)" + custom);
}

const std::string kWalled = world(R"(<geom type="box" pos="8.25 6.5 0.5" size="1.75 0.2 0.5"/>
    <geom type="box" pos="6.5 8.25 0.5" size="0.2 1.75 0.5"/>)");

// A world without its robot whose keyframe still sets the robot's two joints: MuJoCo refuses
// the keyframe's size before the contract can say the robot is missing.
const std::string kNoRobotWithKeyframe = R"(<mujoco>
  <custom>
    <text name="scenario" data="navigation"/>
    <numeric name="bounds" data="0 0 0 10 10 1"/>
  </custom>
  <worldbody>
    <geom name="floor" type="plane" pos="5 5 0" size="5 5 0.1"/>
    <site name="spawn0" type="sphere" pos="1 1 0.5" size="0.3"/>
    <site name="goal0" type="sphere" pos="8 8 0.5" size="0.5"/>
  </worldbody>
  <keyframe><key name="home" qpos="1 1"/></keyframe>
</mujoco>
)";

// The committed Drone Tag world, its includes made absolute so it loads from the case's
// folder, with `spawns` (sites) added.
std::string drone_world(const std::string& spawns) {
  std::ifstream in(ropras3::sim::world::source_tree() + "/worlds/dronetag.xml");
  std::string xml(std::istreambuf_iterator<char>(in), {});
  const std::string models = ropras3::sim::world::source_tree() + "/models";
  for (std::size_t at; (at = xml.find("../models")) != std::string::npos;)
    xml.replace(at, 9, models);
  const std::size_t floor = xml.find(R"(<geom name="floor")");
  return xml.insert(floor, spawns);
}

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
      {"world_step_size_huge",
       {{"w.xml", world("", R"(<numeric name="step_size" data="1e308"/>)")}},
       "run --world w.xml --sims 2 --out o.jsonl",
       {"w.xml", "'step_size'", "larger than the world"}},
      {"world_step_size_tiny",
       {{"w.xml", world("", R"(<numeric name="step_size" data="1e-6"/>)")}},
       "world inspect w.xml",
       {"w.xml", "'step_size'", "too small for the world"}},
      {"world_drones_overlap",
       {{"w.xml", drone_world(R"(<site name="spawn0" pos="5 5 2" size="0.2"/>
             <site name="spawn1" pos="5.3 5 2" size="0.2"/>
             <site name="spawn2" pos="9 5 2" size="0.2"/>
             <site name="spawn3" pos="5 9 2" size="0.2"/>)")}},
       "run --world w.xml --sims 2 --out o.jsonl",
       {"w.xml", "sites 'spawn0' and 'spawn1'", "overlap"}},
      {"world_contact_buffer_full",
       // nconmax 1, and an obstacle where the robot's body sits before it is placed: more
       // contacts than the buffer holds when MuJoCo computes the world's first state.
       {{"w.xml", world(R"(<geom type="box" pos="0 0 0.5" size="0.2 0.2 0.2"/>)",
                        R"(</custom><size nconmax="1"/><custom>)")}},
       "run --world w.xml --sims 2 --out o.jsonl",
       {"w.xml", "nconmax"}},
      {"world_robot_missing_keyframe_left",
       {{"w.xml", kNoRobotWithKeyframe}},
       "run --world w.xml --sims 2 --out o.jsonl",
       {"w.xml", "body 'robot'", "missing"}},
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
      {"report_a_trace",
       {{"t.json",
         "{\r\n  \"fps\": 30,\r\n  \"format\": \"ropras3-trace-1\",\r\n  \"frames\": []\r\n}\r\n"}},
       "report t.json",
       {"t.json", "trace", "ropras3 render"}},
      {"report_pretty_printed_results",
       {{"r.jsonl", "{\n  \"episode\": 0,\n  \"success\": true\n}\n"}},
       "report r.jsonl",
       {"r.jsonl", "one JSON document", "not a results file"}},
      {"resume_on_a_trace",
       {{"w.xml", world("")},
        {"t.json", R"({"format":"ropras3-trace-1","frames":[]})"
                   "\n"}},
       "run --world w.xml --sims 2 --out t.json",
       {"t.json", "trace", "another --out"}},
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

// `report` and a resuming `run` read a half-written last line alike: report skips it, saying
// FILE:LINE, and counts the whole records; run drops it and reruns that episode.
TEST(HostileInput, ReportAndRunAgreeOnAHalfWrittenLastLine) {
  const fs::path dir = fresh_dir("half_line");
  std::ofstream(dir / "w.xml") << world("");
  const std::string run = "run --world w.xml --sims 2 --episodes 2 --out o.jsonl --quiet";
  ASSERT_EQ(run_cli_output(dir, run).status, 0);
  const std::string whole = read_file(dir / "o.jsonl");
  const std::size_t first_end = whole.find('\n') + 1;
  ASSERT_GT(whole.size(), first_end + 20);
  std::ofstream(dir / "first.jsonl") << whole.substr(0, first_end);
  std::ofstream(dir / "o.jsonl", std::ios::binary | std::ios::trunc)
      << whole.substr(0, first_end + (whole.size() - first_end) / 2);  // killed mid-write

  const Ran report = run_cli_output(dir, "report o.jsonl");
  EXPECT_EQ(report.status, 0) << report.err;
  EXPECT_NE(report.err.find("o.jsonl:2"), std::string::npos) << report.err;
  EXPECT_NE(report.err.find("half-written"), std::string::npos) << report.err;
  EXPECT_EQ(report.out, run_cli_output(dir, "report first.jsonl").out)
      << "the report counts the whole record alone";

  const Ran resumed = run_cli_output(dir, run);
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  const std::string after = read_file(dir / "o.jsonl");
  EXPECT_EQ(after.substr(0, first_end), whole.substr(0, first_end)) << "the whole record kept";
  EXPECT_EQ(std::count(after.begin(), after.end(), '\n'), 2) << after;
  const Ran again = run_cli_output(dir, "report o.jsonl");
  EXPECT_EQ(again.status, 0);
  EXPECT_EQ(again.err, "") << "nothing skipped once the run has resumed";
  fs::remove_all(dir);
}

// A trace re-saved by an editor (pretty-printed, CRLF line ends, its "format" key moved to the
// end) is still a trace: `render` replays it rather than reading it as a results file.
TEST(HostileInput, ATraceReSavedByAnEditorIsStillReplayed) {
  const fs::path dir = fresh_dir("resaved_trace");
  std::ofstream(dir / "w.xml") << world("");
  const Ran ran = run_cli_output(
      dir, "run --world w.xml --sims 2 --out o.jsonl --video v.mp4 --width 64 --height 48 --quiet");
  ASSERT_EQ(ran.status, 0) << ran.err;
  const nlohmann::json record = nlohmann::json::parse(read_file(dir / "o.jsonl"));
  ASSERT_TRUE(record.contains("trace")) << record.dump();
  nlohmann::json trace = nlohmann::json::parse(read_file(dir / record["trace"].get<std::string>()));
  ASSERT_EQ(trace.at("format"), "ropras3-trace-1");
  trace.erase("format");
  std::string text = trace.dump(2);
  text.insert(text.rfind('}'), ",\n  \"format\": \"ropras3-trace-1\"\n");
  std::string crlf;
  for (char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  std::ofstream(dir / "edited.json", std::ios::binary) << crlf << "\r\n";

  const Ran render =
      run_cli_output(dir, "render edited.json -o still.png --width 64 --height 48 --quiet");
  EXPECT_EQ(render.status, 0) << render.err;
  EXPECT_TRUE(fs::exists(dir / "still.png")) << render.err;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ropras3
