// Stills of a recorded episode: one frame of its trace as a PNG, or a contact sheet (a grid of
// frames spread evenly over the episode, its first frame to its outcome), rendered with the
// same renderer, camera and overlays as the video.
#pragma once

#include <vector>

#include "sim/render/recorder.h"

namespace ropras3::sim::render {

// The trace's frames worth showing: all but the copies hold() appended after the outcome.
int shown_frames(const EpisodeTrace& trace);

// `count` frame indices spread evenly from the first frame to the last shown one (the outcome).
std::vector<int> evenly_spread(const EpisodeTrace& trace, int count);

// Renders frames `which` of `trace` with `options`' size, camera and overlays.
std::vector<Image> render_trace_frames(const mjModel* model, const EpisodeTrace& trace,
                                       const RecordOptions& options, const std::vector<int>& which);

// Tiles same-sized images into a grid of `columns` (rows as needed), `gap` pixels of dark
// grey between and around them.
Image tile(const std::vector<Image>& images, int columns, int gap = 4);

}  // namespace ropras3::sim::render
