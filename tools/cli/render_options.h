// The recording flags shared by `ropras3 run --video` and `ropras3 render`: size, camera
// preset, frame rate, quality and overlays, parsed into sim::render::RecordOptions.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "sim/render/recorder.h"

namespace ropras3::cli {

// Flags that fill `flags` when parsed: --width, --height, --fps (unless !with_fps), --camera,
// --quality, --shadows, --reflections, --msaa, --no-overlays, --no-inset, --video-preset (its
// default is what flags.options holds when this is called), --frames DIR. (The output file flag
// differs per command: `run` adds --video FILE, `render` adds -o FILE.) Call
// finish_record_flags() in the command's callback to apply the combined choices.
struct RecordFlags {
  sim::render::RecordOptions options;
  std::string camera = "auto";
  std::string quality = "fast";
};
void add_record_flags(CLI::App& cmd, RecordFlags& flags, bool with_fps = true);
// Resolves --camera and --quality into flags.options; throws std::invalid_argument naming a
// bad value.
sim::render::RecordOptions finish_record_flags(RecordFlags& flags);

}  // namespace ropras3::cli
