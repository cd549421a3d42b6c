#include "sim/render/recorder.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ropras3::sim::render {
namespace {

using DataPtr = std::unique_ptr<mjData, void (*)(mjData*)>;

// The camera and overlay scale are framed on a private copy of the starting state with its
// kinematics computed, so live recording and replay frame the world identically whether or
// not the caller has run mj_forward yet.
struct Framing {
  mjvCamera camera;
  OverlayStyle style;
  std::optional<InsetMap> inset;
};
Framing frame_world(const mjModel* model, const TraceFrame& state, const RecordOptions& o,
                    OffscreenRenderer& renderer) {
  DataPtr data(mj_makeData(model), mj_deleteData);
  restore_state(model, data.get(), state);
  // With overlays the status band takes the top of the frame: frame the world below it.
  const int scene_height = o.height - (o.overlays ? renderer.status_bar_height() : 0);
  Framing f{make_camera(model, data.get(), o.camera, double(o.width) / scene_height, o.focus),
            o.style, std::nullopt};
  if (!(f.style.scale > 0)) f.style.scale = overlay_scale(model, data.get());
  if (!(f.style.robot_halo > 0)) f.style.robot_halo = robot_halo(model, data.get(), f.camera);
  const Extent e = world_extent(model, data.get());
  f.style.max_glyph =
      std::min(f.style.max_glyph, std::max(e.hi.x() - e.lo.x(), e.hi.y() - e.lo.y()) / 8.0);
  // The follow view shows the robot's surroundings, not where in the world they are.
  if (o.overlays && o.inset_share > 0 && f.camera.type == mjCAMERA_TRACKING)
    f.inset = make_inset_map(renderer, model, data.get(), tracked_body(model),
                             int(o.inset_share * o.width), int(o.inset_share * o.height));
  return f;
}

// Drone Tag's target is as small in the frame as its drones: where they get halos it gets one
// too, in its own colour. It is a body of the world (mocap "target"), not part of the overlay, so
// it comes from the state drawn.
void add_target_halo(mjvScene& scene, const mjModel* model, const mjData* data,
                     const OverlayStyle& style) {
  const int body = mj_name2id(model, mjOBJ_BODY, "target");
  if (body < 0) return;
  float rgba[4] = {0.1f, 0.9f, 0.2f, 1.0f};
  for (int g = 0; g < model->ngeom; ++g)
    if (model->geom_bodyid[g] == body) {
      std::copy_n(model->geom_rgba + 4 * g, 3, rgba);
      break;
    }
  add_halo(
      scene,
      Eigen::Vector3d(data->xpos[3 * body], data->xpos[3 * body + 1], data->xpos[3 * body + 2]),
      style, rgba);
}

}  // namespace

std::unique_ptr<FrameSink> make_sink(const RecordOptions& o) {
  if (!o.frames_dir.empty()) return std::make_unique<PngSequenceWriter>(o.frames_dir);
  if (!o.video.empty()) {
    VideoOptions v = o.video_options;
    v.fps = o.fps;
    return std::make_unique<VideoWriter>(o.video, o.width, o.height, v);
  }
  throw std::invalid_argument(
      "recording needs a video file (--video FILE) or a frames folder (--frames DIR)");
}

double overlay_scale(const mjModel* model, const mjData* data) {
  // Markers are sized to the move lattice (Light-Dark's 0.5 m step is 1) but never shrink
  // below a few pixels on a large map.
  double step = 0.5;
  const int id = mj_name2id(model, mjOBJ_NUMERIC, "step_size");
  if (id >= 0 && model->numeric_size[id] > 0) step = model->numeric_data[model->numeric_adr[id]];
  const Extent e = world_extent(model, data);
  const double across = std::max(e.hi.x() - e.lo.x(), e.hi.y() - e.lo.y());
  return std::clamp(std::max(step / 0.5, across / 16.0), 0.25, 20.0);
}

double robot_halo(const mjModel* model, const mjData* data, const mjvCamera& camera) {
  if (camera.type == mjCAMERA_TRACKING) return 0;
  const int body = tracked_body(model);
  if (body < 0) return 0;
  double size = 0;
  for (int g = 0; g < model->ngeom; ++g)
    if (model->geom_bodyid[g] == body) size = std::max(size, double(model->geom_rbound[g]));
  const Extent e = world_extent(model, data);
  const double across = std::max(e.hi.x() - e.lo.x(), e.hi.y() - e.lo.y());
  if (size >= across / 60.0) return 0;
  // Straight down a robot is a dot at its true scale; an oblique far view (Drone Tag's) shrinks
  // the far half of the map, so its markers are larger.
  return camera.elevation <= -89 ? 0.2 : 0.4;
}

void render_frame(OffscreenRenderer& renderer, const mjModel* model, mjData* data,
                  mjvCamera& camera, const OverlayData* overlay, const OverlayStyle& style,
                  Image& out, const InsetMap* inset) {
  renderer.update_scene(model, data, camera);
  if (overlay) add_overlay(renderer.scene(), *overlay, style, &renderer.markers());
  if (overlay && style.robot_halo > 0) add_target_halo(renderer.scene(), model, data, style);
  renderer.draw(out, overlay ? status_line(*overlay) : std::string(), overlay != nullptr);
  if (inset) {
    std::optional<Eigen::Vector3d> robot;
    if (const int body = tracked_body(model); body >= 0)
      robot =
          Eigen::Vector3d(data->xpos[3 * body], data->xpos[3 * body + 1], data->xpos[3 * body + 2]);
    draw_inset(out, *inset, overlay, robot);
  }
}

Recorder::Recorder(const mjModel* model, const mjData* data, const RecordOptions& options,
                   std::unique_ptr<FrameSink> sink, double start_time)
    : options_(options),
      model_(model),
      renderer_(model, options.width, options.height, options.quality),
      clock_(options.fps, start_time),
      sink_(std::move(sink)) {
  if (!sink_) throw std::invalid_argument("Recorder needs a frame sink");
  trace_.world = options.world;
  trace_.fps = options.fps;
  trace_.initial = capture_state(model, data);
  trace_.site_pos.assign(model->site_pos, model->site_pos + 3 * model->nsite);
  trace_.site_size.assign(model->site_size, model->site_size + 3 * model->nsite);
  trace_.site_rgba.assign(model->site_rgba, model->site_rgba + 4 * model->nsite);
  Framing f = frame_world(model, trace_.initial, options_, renderer_);
  camera_ = f.camera;
  options_.style = f.style;
  inset_ = std::move(f.inset);
  // The GL context moves to the drawing thread: an OSMesa context is current on one thread.
  renderer_.release();
  drawer_ = std::thread([this] { draw_frames(); });
}

Recorder::Recorder(const mjModel* model, const mjData* data, const RecordOptions& options)
    : Recorder(model, data, options, make_sink(options), data->time) {}

Recorder::~Recorder() {
  stop_drawing();
}

bool Recorder::on_substep(const mjModel* model, mjData* data, const OverlayData& overlay) {
  if (!clock_.due(data->time)) return false;
  capture(model, data, overlay);
  return true;
}

void Recorder::capture(const mjModel* model, mjData* data, const OverlayData& overlay) {
  trace_.add_frame(model, data, options_.overlays ? &overlay : nullptr);
  // Draw the overlay as stored, so a replay of the trace matches this frame exactly.
  const TraceFrame& f = trace_.frames.back();
  Job job{f, std::nullopt, false};
  if (f.overlay >= 0) job.overlay = trace_.overlays[f.overlay];
  enqueue(std::move(job));
}

void Recorder::hold() {
  if (trace_.frames.empty()) return;
  const long n = std::lround(options_.hold_seconds * options_.fps);
  for (long i = 0; i < n; ++i) {
    trace_.frames.push_back(trace_.frames.back());
    enqueue(Job{{}, std::nullopt, true});
  }
}

void Recorder::enqueue(Job job) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock,
                [this] { return queue_.size() < kQueueDepth || failure_ || !drawer_.joinable(); });
  if (failure_) {
    lock.unlock();
    rethrow_failure();
  }
  queue_.push_back(std::move(job));
  changed_.notify_all();
}

void Recorder::draw_frames() {
  DataPtr data(mj_makeData(model_), mj_deleteData);
  Image frame;
  for (;;) {
    Job job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [this] { return !queue_.empty() || closing_; });
      if (queue_.empty()) break;
      job = std::move(queue_.front());
      queue_.pop_front();
      changed_.notify_all();
    }
    try {
      if (!job.repeat) {
        restore_state(model_, data.get(), job.state);
        follow_.update(model_, data.get(), camera_);
        render_frame(renderer_, model_, data.get(), camera_, job.overlay ? &*job.overlay : nullptr,
                     options_.style, frame, inset_ ? &*inset_ : nullptr);
      }
      if (frame.rgb.empty()) continue;  // a repeat before any frame: nothing to repeat
      sink_->write(frame);
      std::lock_guard<std::mutex> lock(mutex_);
      ++written_;
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      failure_ = std::current_exception();
      queue_.clear();
      changed_.notify_all();
      break;
    }
  }
  renderer_.release();
}

void Recorder::stop_drawing() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
    changed_.notify_all();
  }
  if (drawer_.joinable()) drawer_.join();
}

void Recorder::rethrow_failure() {
  std::exception_ptr e;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    e = failure_;
  }
  if (e) std::rethrow_exception(e);
}

int Recorder::frames() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return written_;
}

void Recorder::finish() {
  stop_drawing();
  if (!options_.trace.empty()) save_trace(trace_, options_.trace);
  rethrow_failure();
  sink_->finish();
}

int replay(const mjModel* model, const EpisodeTrace& trace, const RecordOptions& options,
           FrameSink& sink, const std::function<void(int, int)>& progress,
           const std::vector<bool>* only) {
  DataPtr data(mj_makeData(model), mj_deleteData);
  OffscreenRenderer renderer(model, options.width, options.height, options.quality);
  Framing framing = frame_world(model, trace.initial, options, renderer);
  const OverlayStyle& style = framing.style;
  FollowView follow;  // as the live recording's, frame by frame
  Image frame;
  for (std::size_t i = 0; i < trace.frames.size(); ++i) {
    const TraceFrame& f = trace.frames[i];
    restore_state(model, data.get(), f);
    follow.update(model, data.get(), framing.camera);
    if (only && !(i < only->size() && (*only)[i])) {
      renderer.update_scene(model, data.get(), framing.camera);  // the camera moves on
      continue;
    }
    const OverlayData* o =
        options.overlays && f.overlay >= 0 ? &trace.overlays[f.overlay] : nullptr;
    render_frame(renderer, model, data.get(), framing.camera, o, style, frame,
                 framing.inset ? &*framing.inset : nullptr);
    sink.write(frame);
    if (progress) progress(sink.frames(), int(trace.frames.size()));
  }
  return int(trace.frames.size());
}

}  // namespace ropras3::sim::render
