// `ropras3 render INPUT [--episode K] -o FILE`: replay a recorded episode to a video (or PNG
// frames) without re-planning. INPUT is a results file whose record for episode K names its
// trace (field "trace", relative to the results file), or a trace file itself.
#include <mujoco/mujoco.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "sim/experiment/results.h"
#include "sim/render/camera.h"
#include "sim/render/offscreen.h"
#include "sim/render/recorder.h"
#include "sim/render/trace.h"
#include "sim/world/mujoco_errors.h"
#include "tools/cli/commands.h"
#include "tools/cli/render_options.h"

namespace ropras3::cli {
namespace {

namespace fs = std::filesystem;

struct RenderArgs {
  std::string input;
  int episode = -1;
  std::string out;
  std::string world;  // overrides the trace's world file
  RecordFlags flags;
};

bool is_trace_file(const std::string& path) {
  std::ifstream in(path);
  std::string head(256, '\0');
  in.read(head.data(), std::streamsize(head.size()));
  head.resize(std::size_t(in.gcount()));
  return head.find("\"format\":\"ropras3-trace-1\"") != std::string::npos;
}

// The trace file episode K of a results file points at.
std::string trace_of_episode(const std::string& results, int episode) {
  const auto records = sim::experiment::read_results(results);
  if (episode < 0) {
    if (records.size() != 1)
      throw std::invalid_argument(results + " holds " + std::to_string(records.size()) +
                                  " episodes: choose one with --episode K");
    episode = records.front().at("episode").get<int>();
  }
  for (const auto& r : records) {
    if (r.at("episode").get<int>() != episode) continue;
    if (!r.contains("trace") || !r["trace"].is_string())
      throw std::runtime_error(results + ": episode " + std::to_string(episode) +
                               " was run without recording (no \"trace\" field); run it again "
                               "with --video FILE or --trace");
    const fs::path t = r["trace"].get<std::string>();
    return t.is_absolute() ? t.string() : (fs::path(results).parent_path() / t).string();
  }
  throw std::invalid_argument(results + " has no episode " + std::to_string(episode));
}

// A world file: one still of it at its "home" keyframe (the robot at its spawn), as the
// chosen camera preset frames it. What renders/examples/ holds.
void render_still(const std::string& world, const std::string& out, sim::render::RecordOptions o) {
  sim::world::install_mujoco_handlers();
  std::array<char, 1024> err{};
  std::unique_ptr<mjModel, void (*)(mjModel*)> m(
      mj_loadXML(world.c_str(), nullptr, err.data(), int(err.size())), mj_deleteModel);
  if (!m) throw std::runtime_error(world + ": " + err.data());
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m.get()), mj_deleteData);
  if (m->nkey > 0) mj_resetDataKeyframe(m.get(), d.get(), 0);
  mj_forward(m.get(), d.get());
  sim::render::OffscreenRenderer r(m.get(), o.width, o.height, o.quality);
  mjvCamera cam = sim::render::make_camera(m.get(), d.get(), o.camera, double(o.width) / o.height);
  const sim::render::Image img = r.render(m.get(), d.get(), cam);
  const auto parent = fs::path(out).parent_path();
  if (!parent.empty()) fs::create_directories(parent);
  sim::render::write_png(img, out);
  std::printf(
      "wrote %s (%dx%d, camera %s) from %s\n", out.c_str(), o.width, o.height,
      sim::render::to_string(o.camera == sim::render::CameraPreset::Auto
                                 ? sim::render::auto_preset(sim::render::world_kind(m.get()))
                                 : o.camera),
      world.c_str());
}

void run_render(RenderArgs& a) {
  sim::render::RecordOptions o = finish_record_flags(a.flags);
  if (fs::path(a.input).extension() == ".xml") {
    if (fs::path(a.out).extension() != ".png")
      throw std::invalid_argument("a still of a world file needs -o FILE.png");
    return render_still(a.input, a.out, o);
  }
  if (o.frames_dir.empty() && a.out.empty())
    throw std::invalid_argument("render needs -o FILE.mp4 or --frames DIR");
  o.video = a.out;
  const std::string trace_path =
      is_trace_file(a.input) ? a.input : trace_of_episode(a.input, a.episode);
  const sim::render::EpisodeTrace trace = sim::render::load_trace(trace_path);
  const std::string world = a.world.empty() ? trace.world : a.world;
  if (world.empty()) throw std::invalid_argument(trace_path + " names no world: pass --world FILE");
  o.fps = trace.fps;  // the frames were taken at this rate: play them back at it

  sim::world::install_mujoco_handlers();
  std::array<char, 1024> err{};
  std::unique_ptr<mjModel, void (*)(mjModel*)> m(
      mj_loadXML(world.c_str(), nullptr, err.data(), int(err.size())), mj_deleteModel);
  if (!m) throw std::runtime_error(world + ": " + err.data());
  sim::render::apply_sites(m.get(),
                           trace);  // the episode's own layout (Light-Dark's stripe and goal)
  auto sink = sim::render::make_sink(o);
  const int n = sim::render::replay(m.get(), trace, o, *sink);
  sink->finish();
  std::printf("wrote %s: %d frames (%dx%d at %g fps) from %s\n", sink->describe().c_str(), n,
              o.width, o.height, o.fps, trace_path.c_str());
}

}  // namespace

void add_render(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "replay a recorded episode to MP4 or PNG frames, without re-planning (or, given a world "
      "file, render one still of it to PNG)");
  cmd->add_option("input", args->input,
                  "results file (JSON lines) from `ropras3 run --video`, a trace file, or a "
                  "world file (.xml) for a still")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--episode", args->episode, "which episode of the results file");
  cmd->add_option("-o,--out", args->out, "MP4 to write");
  cmd->add_option("--world", args->world, "world file (default: the one the episode ran in)");
  add_record_flags(*cmd, args->flags, /*with_fps=*/false);
  cmd->callback([args] { run_render(*args); });
}

}  // namespace ropras3::cli
