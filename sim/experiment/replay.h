// Replaying a recorded episode without re-planning: finding its trace (a trace file, or the
// one a results file's record names) and rendering the trace's frames again into a video or
// PNG frames, in the world the episode ran in.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "sim/render/recorder.h"

namespace ropras3::sim::experiment {

// The trace to replay for `input`: `input` itself when it is a trace file, else the trace that
// episode `episode` of the results file `input` names (episode < 0: its only episode). Throws
// naming the file when there is no such episode or it was run without recording.
std::string trace_to_replay(const std::string& input, int episode);

struct Replayed {
  std::string sink;  // what was written (the sink's description)
  int frames = 0;
  double fps = 0;  // the trace's
};

// Renders the trace at `trace_path` with `options` (size, camera, overlays, output) in `world`
// (empty: the world file the trace names), at the trace's frame rate.
// `progress(done, total)` is called after every frame.
Replayed replay_trace(const std::string& trace_path, const std::string& world,
                      render::RecordOptions options,
                      const std::function<void(int, int)>& progress = {});

// A PNG of the recorded episode at `png`: its outcome frame, or with sheet > 1 a contact sheet
// of `sheet` frames spread from its start to its outcome (3 columns). Returns the frame
// indices shown.
std::vector<int> still_of_trace(const std::string& trace_path, const std::string& world,
                                render::RecordOptions options, const std::string& png,
                                int sheet = 1);

}  // namespace ropras3::sim::experiment
