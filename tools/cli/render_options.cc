#include "tools/cli/render_options.h"

#include <stdexcept>

#include "tools/cli/validators.h"

namespace ropras3::cli {

void add_record_flags(CLI::App& cmd, RecordFlags& f, bool with_fps) {
  sim::render::RecordOptions& o = f.options;
  cmd.add_option("--width", o.width, "frame width in pixels")
      ->capture_default_str()
      ->check(whole_number(16, 8192));
  cmd.add_option("--height", o.height, "frame height in pixels")
      ->capture_default_str()
      ->check(whole_number(16, 8192));
  if (with_fps)
    cmd.add_option("--fps", o.fps, "frames per second of simulated time")
        ->capture_default_str()
        ->check(number_in(1, 240));
  cmd.add_option("--camera", f.camera,
                 "auto (by world: top for Light-Dark, follow for Maze2D and Random3D, wide "
                 "for Drone Tag), top, follow, wide or free")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "top", "follow", "wide", "free"}));
  cmd.add_option("--quality", f.quality,
                 "fast (no shadows, reflections or multisampling) or high (all on, 4x MSAA)")
      ->capture_default_str()
      ->check(CLI::IsMember({"fast", "high"}));
  cmd.add_flag("--shadows", o.quality.shadows, "draw shadows");
  cmd.add_flag("--reflections", o.quality.reflections, "draw reflections");
  cmd.add_option("--msaa", o.quality.multisamples, "multisamples (0 = off)")
      ->check(whole_number(0, 16));
  cmd.add_flag(
      "--no-overlays", [&o](std::int64_t) { o.overlays = false; },
      "draw only the world: no belief, plan, readings or status line");
  cmd.add_flag(
      "--no-inset", [&o](std::int64_t) { o.inset_share = 0; },
      "no map of the whole world in the corner of a follow camera's frames");
  cmd.add_option("--video-preset", o.video_options.preset,
                 "x264 preset of the MP4: faster ones cost less CPU and make larger files")
      ->capture_default_str()
      ->check(CLI::IsMember({"ultrafast", "superfast", "veryfast", "faster", "fast", "medium",
                             "slow", "slower", "veryslow"}));
  cmd.add_option("--frames", o.frames_dir, "write numbered PNG frames into DIR instead of a video");
}

sim::render::RecordOptions finish_record_flags(RecordFlags& f) {
  f.options.camera = sim::render::parse_camera_preset(f.camera);
  if (f.quality == "high") {
    f.options.quality.shadows = true;
    f.options.quality.reflections = true;
    f.options.quality.skybox = true;
    f.options.quality.fine_geometry = true;
    if (f.options.quality.multisamples == 0) f.options.quality.multisamples = 4;
  } else if (f.quality != "fast") {
    throw std::invalid_argument("--quality must be fast or high, got '" + f.quality + "'");
  }
  return f.options;
}

}  // namespace ropras3::cli
