// Recording the episodes of a batch while they run: a video (or PNG frames) per episode with
// the belief, the plan and the readings drawn over it, and a trace beside it that
// `ropras3 render` replays. A recording that fails (ffmpeg missing or failing) is reported and
// noted in the record ("video_error"); the episode's results are kept regardless.
#pragma once

#include <string>
#include <vector>

#include "sim/experiment/batch.h"
#include "sim/render/recorder.h"

namespace ropras3::sim::experiment {

// Which episodes of a batch are recorded: those in `list` when it is not empty, else every
// `every`-th (0, every, 2·every, …; episodes count from 0).
struct RecordedEpisodes {
  int every = 1;
  std::vector<int> list;
  bool chosen(int episode) const;
};

// Hooks recording the chosen episodes of `batch` with `options` (size, camera, quality, overlays;
// frames_dir for PNG frames, episode k of several in frames_dir/epK), to `video` when no
// frames_dir is set (episode k of several: VIDEO-epK.mp4). Empty when neither is asked for.
// Each record names its trace ("trace", relative to the results file) and video ("video").
HooksFor recording_hooks(const render::RecordOptions& options, const std::string& video,
                         const BatchSettings& batch, const RecordedEpisodes& which = {});

}  // namespace ropras3::sim::experiment
