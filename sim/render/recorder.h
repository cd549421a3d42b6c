// Records an episode as it runs: the environment calls on_substep() after every physics
// sub-step, and a frame (world + overlays + status line) goes to the sink whenever the
// frame clock says one is due.
#pragma once

#include <mujoco/mujoco.h>

#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "sim/render/camera.h"
#include "sim/render/frame_clock.h"
#include "sim/render/inset_map.h"
#include "sim/render/offscreen.h"
#include "sim/render/overlay.h"
#include "sim/render/trace.h"
#include "sim/render/video.h"

namespace ropras3::sim::render {

// Everything a user chooses about a recording (the CLI's --video/--frames/--camera/… flags).
struct RecordOptions {
  int width = 640;
  int height = 480;
  CameraPreset camera = CameraPreset::Auto;
  std::optional<Extent> focus;  // what the top-down view frames (unset: the whole world)
  RenderQuality quality;
  double fps = 30;
  bool overlays = true;
  std::string video;       // MP4 to write, or empty
  std::string frames_dir;  // folder for PNG frames, or empty (takes precedence over video)
  std::string trace;       // where finish() saves the episode's trace (for replay), or empty
  std::string world;       // the world file, written into the trace
  VideoOptions video_options;
  OverlayStyle style;  // style.scale <= 0: chosen from the world's size
  // How long the episode's last frame (its outcome) stays on screen: hold() repeats it.
  double hold_seconds = 2.0;
  // With overlays and a camera that follows the robot: a map of the whole world from above in
  // the bottom right corner (inset_map.h), at most this share of the frame's width and height,
  // with the robot, its plan and its belief on it. 0: none.
  double inset_share = 0.3;
};

// The sink `options` asks for: PNGs when frames_dir is set, else the MP4; throws
// std::invalid_argument when neither is set.
std::unique_ptr<FrameSink> make_sink(const RecordOptions& options);

// Overlay sizes that read well in this world: step_size / 0.5 (1 in Light-Dark), at least
// the map's width / 16.
double overlay_scale(const mjModel* model, const mjData* data);

// The robot marker's radius at scale 1 (OverlayStyle::robot_halo) that suits `camera`, when the
// robot body ("robot", else "drone0") is smaller than a sixtieth of the map's width and the
// camera does not follow it: 0.2 from straight above (a maze from the top), 0.4 from an oblique
// view (Drone Tag's wide one); else 0.
double robot_halo(const mjModel* model, const mjData* data, const mjvCamera& camera);

// Renders one frame: the world as `camera` sees it, the overlay, the status line (in a
// band above the world, so it covers none of it), and the inset map when given, with the
// tracked body (tracked_body()) where `data` has it.
void render_frame(OffscreenRenderer& renderer, const mjModel* model, mjData* data,
                  mjvCamera& camera, const OverlayData* overlay, const OverlayStyle& style,
                  Image& out, const InsetMap* inset = nullptr);

// Frames are drawn and sent to the sink on a thread of the recorder's own, from copies of the
// captured states (as a replay draws them), so the episode runs on while a frame renders and
// ffmpeg encodes in its own process. The episode waits only when `kQueueDepth` frames are
// waiting to be drawn: deep enough for a whole macro action's frames (a Maze2D macro action at
// the paper's 1 s is about 120), so they are drawn while the next plan is made rather than
// holding the planner up (the first five plans of a Maze2D episode with --video took 12.1 s of
// wall time with 8, 9.2 s with 512, against 5.2 s without video), at most a few tens of MB of
// queued overlays. The model must not change until finish() (or destruction) returns.
class Recorder {
 public:
  static constexpr std::size_t kQueueDepth = 512;
  // `data` frames the camera (the world's extent, the robot's start). start_time is the
  // simulated time of the first sub-step (frames follow from it at options.fps).
  Recorder(const mjModel* model, const mjData* data, const RecordOptions& options,
           std::unique_ptr<FrameSink> sink, double start_time = 0.0);
  Recorder(const mjModel* model, const mjData* data, const RecordOptions& options);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // After each physics sub-step: captures a frame when one is due at data->time.
  bool on_substep(const mjModel* model, mjData* data, const OverlayData& overlay);
  // Captures a frame now, whatever the clock says (the final state of an episode).
  void capture(const mjModel* model, mjData* data, const OverlayData& overlay);
  // Repeats the last captured frame for options.hold_seconds (in the video and the trace), so
  // the outcome it shows can be read.
  void hold();
  // Waits for every captured frame to be drawn, saves the trace (when options.trace is set),
  // then flushes the sink; throws what drawing or the sink threw (an ffmpeg failure with its
  // stderr), after the trace is safely written.
  void finish();

  // Frames written to the sink so far (all captured ones once finish() has returned).
  int frames() const;
  std::string describe() const { return sink_->describe(); }
  const EpisodeTrace& trace() const { return trace_; }

 private:
  // One frame to draw: a state and its overlay (copies: the trace grows meanwhile), or
  // `repeat` to write the previous frame again.
  struct Job {
    TraceFrame state;
    std::optional<OverlayData> overlay;
    bool repeat = false;
  };
  void enqueue(Job job);
  void draw_frames();      // the drawing thread's loop
  void stop_drawing();     // drain the queue and join the thread
  void rethrow_failure();  // a failure of the drawing thread, in the caller's thread

  RecordOptions options_;
  const mjModel* model_;
  OffscreenRenderer renderer_;
  mjvCamera camera_;
  std::optional<InsetMap> inset_;  // set when options ask for it and the camera follows
  FollowView follow_;              // turns camera_ when the robot is hidden (drawing thread only)
  FrameClock clock_;
  std::unique_ptr<FrameSink> sink_;
  EpisodeTrace trace_;  // kept always: a few hundred bytes per frame

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> queue_;
  bool closing_ = false;
  std::exception_ptr failure_;
  int written_ = 0;
  std::thread drawer_;
};

// Renders every frame of a trace into `sink` with `options`' size, camera and overlays:
// the same frames a live recording with the same options produced. Returns the frame count.
// `progress(done, total)` is called after every frame. With `only` (one flag per frame) just
// the flagged frames are drawn and written; the others still move the follow camera, which
// MuJoCo eases toward the robot frame by frame.
int replay(const mjModel* model, const EpisodeTrace& trace, const RecordOptions& options,
           FrameSink& sink, const std::function<void(int, int)>& progress = {},
           const std::vector<bool>* only = nullptr);

}  // namespace ropras3::sim::render
