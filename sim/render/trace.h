// An episode's picture without its planner: the world state at every captured frame and the
// overlays shown over it. Recorded live next to the video; replaying it renders the same
// frames again (other sizes or cameras too) without re-planning or re-simulating.
#pragma once

#include <mujoco/mujoco.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/render/overlay.h"

namespace ropras3::sim::render {

// One captured frame: simulated time, joint positions, mocap bodies (the Drone Tag target),
// and which of the trace's overlays was drawn.
struct TraceFrame {
  double time = 0;
  std::vector<double> qpos;
  std::vector<double> mocap_pos;
  int overlay = -1;  // index into EpisodeTrace::overlays, -1: none
};

struct EpisodeTrace {
  std::string world;  // the MJCF file the episode ran in
  double fps = 30;
  TraceFrame initial;  // the state the camera was framed on
  // The model's site positions when recorded (3 per site): Light-Dark moves its stripe and
  // goal sites per episode, so a replay must put them back. Empty in older traces.
  std::vector<double> site_pos;
  // Their sizes (3 per site) and colours (4 per site): Light-Dark sizes its stripe and goal per
  // episode and hides the file's spawn sphere. Empty in older traces.
  std::vector<double> site_size;
  std::vector<float> site_rgba;
  // Distinct overlays in order of first use: overlays change once per step, frames many
  // times per step, so frames share them.
  std::vector<OverlayData> overlays;
  std::vector<TraceFrame> frames;

  // Appends a frame of `data`'s state showing `overlay` (stored once if unchanged).
  void add_frame(const mjModel* model, const mjData* data, const OverlayData* overlay);
};

TraceFrame capture_state(const mjModel* model, const mjData* data);
// Puts a frame's state into `data` and recomputes what rendering reads (positions,
// orientations, centres of mass, cameras, lights). Throws std::invalid_argument when the
// frame does not fit the model (a trace of another world).
void restore_state(const mjModel* model, mjData* data, const TraceFrame& frame);

bool same_overlay(const OverlayData& a, const OverlayData& b);

// Writes the trace's recorded site positions into `model` (a private copy the caller owns);
// throws std::invalid_argument when the site count differs (a trace of another world).
void apply_sites(mjModel* model, const EpisodeTrace& trace);

nlohmann::json to_json(const EpisodeTrace& trace);
// Throws std::runtime_error naming the field that is missing or malformed.
EpisodeTrace trace_from_json(const nlohmann::json& j);
void save_trace(const EpisodeTrace& trace, const std::string& path);
EpisodeTrace load_trace(const std::string& path);
// Whether `path` holds a trace: its first JSON value has the top-level "format"
// "ropras3-trace-1", wherever an editor put that key and however it spaced or ended the lines
// (a results file's first record has no "format"). Reads no further than that value.
bool is_trace_file(const std::string& path);

}  // namespace ropras3::sim::render
