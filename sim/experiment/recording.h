// Recording the episodes of a batch while they run: a video (or PNG frames) per episode with
// the belief, the plan and the readings drawn over it, and a trace beside it that
// `ropras3 render` replays. A recording that fails (ffmpeg missing or failing) is reported and
// noted in the record ("video_error"); the episode's results are kept regardless.
#pragma once

#include <string>

#include "sim/experiment/batch.h"
#include "sim/render/recorder.h"

namespace ropras3::sim::experiment {

// Hooks recording every episode of `batch` with `options` (size, camera, quality, overlays;
// frames_dir for PNG frames, episode k of several in frames_dir/epK), to `video` when no
// frames_dir is set (episode k of several: VIDEO-epK.mp4). Empty when neither is asked for.
// Each record names its trace ("trace", relative to the results file) and video ("video").
HooksFor recording_hooks(const render::RecordOptions& options, const std::string& video,
                         const BatchSettings& batch);

}  // namespace ropras3::sim::experiment
