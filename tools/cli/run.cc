// `ropras3 run`: episodes of one world with one planner, in parallel, written as JSON lines
// as each ends; re-running with the same --out resumes. With no flags: a short Maze2D run
// with ROP-RaS3.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "planner/heuristics/targets.h"
#include "planner/solvers/solver.h"
#include "sim/experiment/batch.h"
#include "sim/experiment/recording.h"
#include "sim/experiment/report.h"
#include "sim/experiment/results.h"
#include "sim/world/world_files.h"
#include "tools/cli/commands.h"
#include "tools/cli/render_options.h"
#include "tools/cli/validators.h"

namespace ropras3::cli {
namespace fs = std::filesystem;

namespace {

struct RunArgs {
  std::string world = "maze2d";
  std::string planner = "rop";
  std::string heuristic;
  double budget = 0;  // 0: the scenario's default (0.1 s Light-Dark, else 1 s)
  long sims = 0;
  int episodes = 1;
  std::uint64_t seed = 1;
  int jobs = 0;
  std::string out;
  std::size_t particles = 1000;
  double epsilon = 0;
  int max_plans = -1;
  std::vector<std::string> set;  // NAME=VALUE world entries
  bool quiet = false;
  std::string video;  // MP4 (or, with --frames, unused): episode k goes to NAME-epK.mp4 when > 1
  RecordFlags record;
  int particles_drawn = -1;  // < 0: 32, or with recording the whole belief up to 2000
  int every_episode = 1;
  std::vector<int> record_episodes;
};

void check_name(const std::string& what, const std::string& value,
                const std::vector<std::string>& valid) {
  if (std::find(valid.begin(), valid.end(), value) == valid.end())
    throw std::invalid_argument(
        fmt::format("unknown {} '{}': valid are {}", what, value, fmt::join(valid, ", ")));
}

int run(RunArgs a) {
  check_name("planner", a.planner, planner::solvers::solver_names());
  if (!a.heuristic.empty())
    check_name("heuristic", a.heuristic, planner::heuristics::TargetSampler::kinds());
  if (a.sims < 0) throw std::invalid_argument("--sims must be > 0");
  // One budget per planning call: given both, --sims used to win silently.
  if (a.sims > 0 && a.budget > 0)
    throw std::invalid_argument(fmt::format(
        "--budget {:g} and --sims {} together: give a time budget (--budget SECONDS) or a "
        "simulation budget (--sims N), not both",
        a.budget, a.sims));
  if (a.episodes <= 0) throw std::invalid_argument("--episodes must be > 0");
  if (a.particles == 0) throw std::invalid_argument("--particles must be > 0");
  // Written so that NaN fails too (every comparison with NaN is false).
  if (!(a.epsilon >= 0 && a.epsilon <= 1))
    throw std::invalid_argument("--epsilon must be in [0, 1]");
  if (a.budget != 0 && !(std::isfinite(a.budget) && a.budget > 0))
    throw std::invalid_argument("--budget must be a finite number of seconds > 0");

  sim::experiment::BatchSettings s;
  s.world = sim::world::resolve_world_file(a.world);
  for (const std::string& kv : a.set) {
    const auto eq = kv.find('=');
    double v = 0;
    std::size_t used = 0;
    bool ok = eq != std::string::npos && eq > 0;
    if (ok) {
      try {
        v = std::stod(kv.substr(eq + 1), &used);
      } catch (const std::exception&) {
        ok = false;
      }
      ok = ok && used == kv.size() - eq - 1;
    }
    if (!ok)
      throw std::invalid_argument(
          fmt::format("--set {}: expected NAME=NUMBER, e.g. --set progressive_widening=0", kv));
    s.overrides[kv.substr(0, eq)] = v;
  }
  const std::string stem = fs::path(s.world).stem().string();
  s.episode.planner = a.planner;
  s.episode.heuristic = a.heuristic;
  s.episode.epsilon = a.epsilon;
  s.episode.particles = a.particles;
  const bool recording = !a.video.empty() || !a.record.options.frames_dir.empty();
  s.episode.recorded_particles =
      a.particles_drawn >= 0 ? a.particles_drawn
                             : (recording ? int(std::min<std::size_t>(a.particles, 2000)) : 32);
  for (int k : a.record_episodes)
    if (k < 0 || k >= a.episodes)
      throw std::invalid_argument(
          fmt::format("--record-episode {}: episodes count from 0 to {}", k, a.episodes - 1));
  if (a.sims > 0)
    s.episode.budget = planner::solvers::Budget::sims(a.sims);
  else if (a.budget > 0)
    s.episode.budget = planner::solvers::Budget::time(a.budget);
  // Else unset: the world's planning time (its <custom> plan_seconds, else its scenario's).
  // Unset (-1): the world file's max_plans (Drone Tag: 40 planning calls, as the paper).
  s.episode.max_plans = a.max_plans;
  s.episodes = a.episodes;
  s.seed = a.seed;
  s.jobs = a.jobs > 0 ? a.jobs : int(std::max(1u, std::thread::hardware_concurrency()));
  s.progress = !a.quiet;
  s.out = !a.out.empty() ? a.out
                         : fmt::format("results/{}-{}-{}.jsonl", stem, a.planner,
                                       a.heuristic.empty() ? "default" : a.heuristic);
  const sim::experiment::Batch batch(s);
  const sim::experiment::BatchSettings& r = batch.settings();
  std::fprintf(
      stderr,
      "ropras3 run: %s, planner %s, heuristic %s, %s per plan, %d episodes, %d jobs -> %s\n",
      r.world.c_str(), a.planner.c_str(), r.episode.heuristic.c_str(),
      a.sims > 0 ? fmt::format("{} simulations", a.sims).c_str()
                 : fmt::format("{:g} s", r.episode.budget.seconds).c_str(),
      r.episodes, r.jobs, r.out.c_str());
  RecordFlags flags = a.record;
  const sim::experiment::BatchSummary summary = batch.run(sim::experiment::recording_hooks(
      finish_record_flags(flags), a.video, r, {a.every_episode, a.record_episodes}));
  std::fprintf(stderr, "ran %d episodes (%d already done) -> %s\n", summary.ran, summary.skipped,
               s.out.c_str());
  std::fputs(
      sim::experiment::format_report(summary.records, sim::experiment::ReportFormat::Markdown)
          .c_str(),
      stdout);
  return 0;
}

}  // namespace

void add_run(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* cmd =
      app.add_subcommand("run", "run episodes of a world with a planner and write results");
  cmd->add_option("--world", a->world, "world name (worlds/NAME.xml) or MJCF file")
      ->capture_default_str();
  cmd->add_option("--planner", a->planner, "rop | bvamp | pomcp | rpomcp | refbasic")
      ->capture_default_str();
  cmd->add_option("--heuristic", a->heuristic,
                  "uniform | distance | entropy | drone (default: entropy; drone for Drone Tag)");
  cmd->add_option(
         "--budget", a->budget,
         "planning time per call: CPU seconds of the planning thread (default: the world's "
         "plan_seconds, else its scenario's: 0.1 Light-Dark, 1 elsewhere); not with --sims")
      ->check(number_above(0));
  cmd->add_option("--sims", a->sims,
                  "simulations per planning call instead of a time budget (reproducible); not "
                  "with --budget")
      ->check(whole_number(1));
  cmd->add_option("--episodes", a->episodes, "number of episodes")
      ->capture_default_str()
      ->check(whole_number(1, std::numeric_limits<int>::max()));
  // CLI11 would wrap "-1" and saturate 2^64 into 2^64 - 1: parse the whole text exactly.
  cmd->add_option("--seed", a->seed, "base seed; episode k uses a seed derived from it")
      ->capture_default_str()
      ->check(any_uint64());
  cmd->add_option("--jobs", a->jobs, "episodes in parallel (default: all cores)")
      ->check(whole_number(1, 4096));
  cmd->add_option("--out", a->out,
                  "results file, JSON lines (default results/WORLD-PLANNER-HEURISTIC.jsonl)");
  // A size_t option would wrap "-1" and take 2^32 + 1 (then fail in the allocator): parse whole
  // numbers in a range a run can hold.
  cmd->add_option("--particles", a->particles, "belief particles")
      ->capture_default_str()
      ->check(whole_number(1, 10000000));
  cmd->add_option("--epsilon", a->epsilon, "epsilon-exploration of the sampling heuristic")
      ->capture_default_str()
      ->check(number_in(0, 1));
  cmd->add_option("--max-plans", a->max_plans,
                  "stop an episode after this many planning calls (0: no cap; default: the world's "
                  "max_plans, 40 in Drone Tag, else none)")
      ->check(whole_number(0, std::numeric_limits<int>::max()));
  cmd->add_option("--set", a->set,
                  "NAME=VALUE: set an optional <custom> entry of the world for this run (planner "
                  "and scenario knobs, worlds/README.md), as if the file had it; repeatable. "
                  "Recorded with the results");
  cmd->add_flag("--quiet", a->quiet, "no progress bar");
  cmd->add_option("--video", a->video,
                  "record an MP4 while running (episode k of several: FILE-epK.mp4); a trace "
                  "beside it lets `ropras3 render` replay it");
  cmd->add_option("--every-episode", a->every_episode,
                  "with --video/--frames: record episodes 0, N, 2N, … only")
      ->capture_default_str()
      ->check(whole_number(1, std::numeric_limits<int>::max()));
  cmd->add_option("--record-episode", a->record_episodes,
                  "with --video/--frames: record this episode (counting from 0); repeatable; "
                  "overrides --every-episode")
      ->check(whole_number(0, std::numeric_limits<int>::max()));
  cmd->add_option("--particles-drawn", a->particles_drawn,
                  "belief particles kept per step in the record and drawn in videos: the whole "
                  "belief with its weights when it has no more, else a sample by weight "
                  "(default: 32; with --video/--frames the whole belief, up to 2000)")
      ->check(whole_number(0, 100000));
  // A live recording's frames are encoded while the next plan is made, on the same cores: the
  // cheapest preset keeps 40 plans of a Maze2D episode at +45 % of their wall time instead of
  // +52 % (bench/README.md), for MP4s about three times as large. `render` keeps veryfast.
  a->record.options.video_options.preset = "ultrafast";
  add_record_flags(*cmd, a->record);
  cmd->callback([a] { run(*a); });
}

}  // namespace ropras3::cli
