// `ropras3 render INPUT [--episode K] -o FILE`: replay a recorded episode to a video (or PNG
// frames) without re-planning. INPUT is a results file whose record for episode K names its
// trace (field "trace", relative to the results file), or a trace file itself.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/experiment/replay.h"
#include "sim/render/still.h"
#include "sim/scenarios/scenario.h"
#include "sim/world/world.h"
#include "tools/cli/commands.h"
#include "tools/cli/render_options.h"
#include "tools/cli/validators.h"

namespace ropras3::cli {
namespace {

namespace fs = std::filesystem;

struct RenderArgs {
  std::string input;
  int episode = -1;
  std::string out;
  std::string world;  // overrides the trace's world file
  RecordFlags flags;
  int contact_sheet = 0;  // > 0: a PNG of this many frames
  bool quiet = false;
};

// What -o names: a video container ffmpeg writes H.264 into, or a PNG still.
bool is_png(const std::string& out) {
  return fs::path(out).extension() == ".png";
}
void check_video_name(const std::string& out) {
  const std::string ext = fs::path(out).extension().string();
  if (ext != ".mp4" && ext != ".mkv" && ext != ".mov")
    throw std::invalid_argument("-o " + out +
                                ": render writes a video (.mp4, .mkv or .mov) or a PNG still "
                                "(.png: the outcome frame, or with --contact-sheet N frames)");
}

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
    throw std::invalid_argument("render needs -o FILE.mp4, -o FILE.png or --frames DIR");
  const std::string trace = sim::experiment::trace_to_replay(a.input, a.episode);
  if (a.contact_sheet > 0 && !is_png(a.out))
    throw std::invalid_argument("--contact-sheet writes a PNG: give -o FILE.png");
  if (o.frames_dir.empty() && is_png(a.out)) {
    const std::vector<int> shown =
        sim::experiment::still_of_trace(trace, a.world, o, a.out, std::max(1, a.contact_sheet));
    std::printf("wrote %s: %s (%dx%d each) from %s\n", a.out.c_str(),
                shown.size() == 1 ? fmt::format("frame {} (the outcome)", shown[0]).c_str()
                                  : fmt::format("frames {}", fmt::join(shown, ", ")).c_str(),
                o.width, o.height, trace.c_str());
    return;
  }
  if (o.frames_dir.empty()) check_video_name(a.out);
  o.video = a.out;
  // Progress on stderr: a replay of a long episode takes a while.
  std::function<void(int, int)> progress;
  if (!a.quiet)
    progress = [](int done, int total) {
      if (done % 15 == 0 || done == total)
        std::fprintf(stderr, "\rrender: frame %d/%d", done, total);
      if (done == total) std::fputc('\n', stderr);
    };
  const sim::experiment::Replayed r = sim::experiment::replay_trace(trace, a.world, o, progress);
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
  cmd->add_option("--episode", args->episode,
                  "which episode of the results file, counting from 0 as `run` does (needed when "
                  "the file holds more than one)")
      ->check(whole_number(0, std::numeric_limits<int>::max()));
  cmd->add_option("-o,--out", args->out,
                  "video to write (.mp4), or a PNG still (.png: the episode's outcome frame)");
  cmd->add_option("--contact-sheet", args->contact_sheet,
                  "with -o FILE.png: a sheet of N frames spread from the start to the outcome")
      ->check(whole_number(2, 24));
  cmd->add_flag("--quiet", args->quiet, "no progress line");
  cmd->add_option("--world", args->world, "world file (default: the one the episode ran in)");
  add_record_flags(*cmd, args->flags, /*with_fps=*/false);
  cmd->callback([args] { run_render(*args); });
}

}  // namespace ropras3::cli
