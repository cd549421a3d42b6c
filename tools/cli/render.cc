// `ropras3 render INPUT [--episode K] -o FILE`: replay a recorded episode to a video (or PNG
// frames) without re-planning. INPUT is a results file whose record for episode K names its
// trace (field "trace", relative to the results file), or a trace file itself.
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "sim/experiment/replay.h"
#include "sim/render/still.h"
#include "sim/scenarios/scenario.h"
#include "sim/world/world.h"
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

// A world file: one still of it at its first keyframe (the robot at its spawn), as the chosen
// camera preset frames it. What renders/examples/ holds.
void render_still(const std::string& file, const std::string& out,
                  const sim::render::RecordOptions& o) {
  const sim::world::World world = sim::world::World::load(file);
  sim::render::StillOptions still;
  still.width = o.width;
  still.height = o.height;
  still.quality = o.quality;
  still.camera = sim::scenarios::camera_for(world.scene(), o.camera);
  const sim::render::Image img = sim::render::render_still(world, still);
  const auto parent = fs::path(out).parent_path();
  if (!parent.empty()) fs::create_directories(parent);
  sim::render::write_png(img, out);
  std::printf("wrote %s (%dx%d, camera %s) from %s\n", out.c_str(), o.width, o.height,
              sim::render::to_string(still.camera), file.c_str());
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
  const std::string trace = sim::experiment::trace_to_replay(a.input, a.episode);
  const sim::experiment::Replayed r = sim::experiment::replay_trace(trace, a.world, o);
  std::printf("wrote %s: %d frames (%dx%d at %g fps) from %s\n", r.sink.c_str(), r.frames, o.width,
              o.height, r.fps, trace.c_str());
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
