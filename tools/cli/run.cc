// `ropras3 run`: episodes of one world with one planner, in parallel, written as JSON lines
// as each ends; re-running with the same --out resumes. With no flags: a short Maze2D run
// with ROP-RaS3.
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>

#include "planner/heuristics/targets.h"
#include "planner/solvers/solver.h"
#include "sim/experiment/batch.h"
#include "sim/experiment/results.h"
#include "sim/experiment/step_overlay.h"
#include "sim/render/recorder.h"
#include "tools/cli/commands.h"
#include "tools/cli/render_options.h"

namespace ropras3::cli {
namespace fs = std::filesystem;

std::vector<std::string> world_names() {
  std::vector<std::string> names;
  const fs::path dir = fs::path(ROPRAS3_SOURCE_DIR) / "worlds";
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".xml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string resolve_world(const std::string& name) {
  if (fs::exists(name) && fs::is_regular_file(name)) return name;
  const fs::path committed = fs::path(ROPRAS3_SOURCE_DIR) / "worlds" / (name + ".xml");
  if (fs::exists(committed)) return committed.string();
  throw std::invalid_argument(fmt::format("unknown world '{}': give an MJCF file or one of: {}",
                                          name, fmt::join(world_names(), ", ")));
}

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
  bool quiet = false;
  std::string video;  // MP4 (or, with --frames, unused): episode k goes to NAME-epK.mp4 when > 1
  RecordFlags record;
};

// The video file of episode k: FILE itself for a single episode, else FILE-epK.EXT.
std::string video_path(const std::string& file, int k, int episodes) {
  if (episodes == 1) return file;
  const fs::path p(file);
  return (p.parent_path() / fmt::format("{}-ep{}{}", p.stem().string(), k, p.extension().string()))
      .string();
}

// Per-episode recording through the episode hooks. A video that fails (ffmpeg missing or
// failing) is reported and noted in the record; the episode's results are saved regardless.
sim::experiment::HooksFor video_hooks(const RunArgs& a, const sim::experiment::BatchSettings& s) {
  const bool frames = !a.record.options.frames_dir.empty();
  if (a.video.empty() && !frames) return {};
  RecordFlags flags = a.record;
  const sim::render::RecordOptions base = finish_record_flags(flags);
  const std::string out_dir = fs::path(s.out).parent_path().string();
  return [=](int k, nlohmann::json& extra) {
    struct Live {
      std::unique_ptr<sim::render::Recorder> recorder;
      std::unique_ptr<sim::experiment::StepOverlay> overlay;
    };
    auto live = std::make_shared<Live>();
    sim::render::RecordOptions o = base;
    o.world = s.world;
    if (frames) {
      o.frames_dir = s.episodes == 1
                         ? base.frames_dir
                         : (fs::path(base.frames_dir) / fmt::format("ep{}", k)).string();
      o.trace = (fs::path(o.frames_dir) / "trace.json").string();
    } else {
      o.video = video_path(a.video, k, s.episodes);
      o.trace = o.video + ".trace.json";
    }
    extra["trace"] =
        fs::relative(fs::absolute(o.trace), fs::absolute(out_dir.empty() ? "." : out_dir)).string();
    if (!o.video.empty()) extra["video"] = o.video;
    auto fail = [&extra, k](const std::exception& e) {
      std::fprintf(stderr, "\nropras3 run: episode %d: recording failed, results kept: %s\n", k,
                   e.what());
      extra["video_error"] = e.what();
      extra.erase("trace");
    };
    sim::experiment::EpisodeHooks h;
    h.on_start = [live, o, fail, planner = s.episode.planner](const mjModel* m, const mjData* d,
                                                              const planner::Scene& scene) {
      try {
        live->recorder = std::make_unique<sim::render::Recorder>(m, d, o);
        live->overlay = std::make_unique<sim::experiment::StepOverlay>(
            planner, scene.params.step_size, scene.robot.fixed_z,
            scene.params.scenario == "dronetag");
      } catch (const std::exception& e) {
        live->recorder.reset();
        fail(e);
      }
    };
    h.on_substep = [live](const mjModel* m, mjData* d, const nlohmann::json& step) {
      if (live->recorder) live->recorder->on_substep(m, d, live->overlay->during(step));
    };
    h.on_step = [live](const mjModel*, mjData*, const nlohmann::json& step) {
      if (live->recorder) live->overlay->after(step);
    };
    h.on_end = [live, fail](const mjModel* m, mjData* d, const std::string& outcome) {
      if (!live->recorder) return;
      try {
        live->recorder->capture(m, d, live->overlay->finished(outcome));
        live->recorder->finish();
      } catch (const std::exception& e) {
        fail(e);
      }
      live->recorder.reset();
    };
    return h;
  };
}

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
  if (a.episodes <= 0) throw std::invalid_argument("--episodes must be > 0");
  if (a.particles == 0) throw std::invalid_argument("--particles must be > 0");
  if (a.epsilon < 0 || a.epsilon > 1) throw std::invalid_argument("--epsilon must be in [0, 1]");

  sim::experiment::BatchSettings s;
  s.world = resolve_world(a.world);
  const std::string stem = fs::path(s.world).stem().string();
  const bool lightdark = stem.find("lightdark") != std::string::npos;
  s.episode.planner = a.planner;
  s.episode.heuristic = a.heuristic;
  s.episode.epsilon = a.epsilon;
  s.episode.particles = a.particles;
  if (a.sims > 0)
    s.episode.budget = planner::solvers::Budget::sims(a.sims);
  else
    s.episode.budget = planner::solvers::Budget::time(a.budget > 0 ? a.budget
                                                      : lightdark  ? 0.1
                                                                   : 1.0);
  // Unset (-1): the world file's max_plans (Drone Tag: 40 planning calls, as the paper).
  s.episode.max_plans = a.max_plans;
  s.episodes = a.episodes;
  s.seed = a.seed;
  s.jobs = a.jobs > 0 ? a.jobs : int(std::max(1u, std::thread::hardware_concurrency()));
  s.progress = !a.quiet;
  s.out = !a.out.empty() ? a.out
                         : fmt::format("results/{}-{}-{}.jsonl", stem, a.planner,
                                       a.heuristic.empty() ? "default" : a.heuristic);
  std::fprintf(
      stderr,
      "ropras3 run: %s, planner %s, heuristic %s, %s per plan, %d episodes, %d jobs -> %s\n",
      s.world.c_str(), a.planner.c_str(), a.heuristic.empty() ? "default" : a.heuristic.c_str(),
      a.sims > 0 ? fmt::format("{} simulations", a.sims).c_str()
                 : fmt::format("{:g} s", s.episode.budget.seconds).c_str(),
      s.episodes, s.jobs, s.out.c_str());
  const sim::experiment::BatchSummary summary = sim::experiment::run_batch(s, video_hooks(a, s));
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
  cmd->add_option("--budget", a->budget,
                  "planning time per call, seconds (default 0.1 Light-Dark, 1 elsewhere)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--sims", a->sims,
                  "simulations per planning call instead of a time budget (reproducible)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--episodes", a->episodes, "number of episodes")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--seed", a->seed, "base seed; episode k uses a seed derived from it")
      ->capture_default_str();
  cmd->add_option("--jobs", a->jobs, "episodes in parallel (default: all cores)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--out", a->out,
                  "results file, JSON lines (default results/WORLD-PLANNER-HEURISTIC.jsonl)");
  cmd->add_option("--particles", a->particles, "belief particles")->capture_default_str();
  cmd->add_option("--epsilon", a->epsilon, "epsilon-exploration of the sampling heuristic")
      ->capture_default_str();
  cmd->add_option("--max-plans", a->max_plans,
                  "stop an episode after this many planning calls (0: no cap; default: the world's "
                  "max_plans, 40 in Drone Tag, else none)");
  cmd->add_flag("--quiet", a->quiet, "no progress bar");
  cmd->add_option("--video", a->video,
                  "record an MP4 while running (episode k of several: FILE-epK.mp4); a trace "
                  "beside it lets `ropras3 render` replay it");
  add_record_flags(*cmd, a->record);
  cmd->callback([a] { run(*a); });
}

}  // namespace ropras3::cli
