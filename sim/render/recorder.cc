#include "sim/render/recorder.h"

#include <algorithm>
#include <stdexcept>

namespace ropras3::sim {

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
  const Extent e = world_extent(model, data);
  const Eigen::Vector3d size = e.hi - e.lo;
  return std::clamp(std::max(size.x(), size.y()) / 8.0, 0.25, 20.0);
}

void render_frame(OffscreenRenderer& renderer, const mjModel* model, mjData* data,
                  mjvCamera& camera, const OverlayData* overlay, const OverlayStyle& style,
                  Image& out) {
  renderer.update_scene(model, data, camera);
  if (overlay) add_overlay(renderer.scene(), *overlay, style);
  renderer.draw(out, overlay ? status_line(*overlay) : std::string());
}

Recorder::Recorder(const mjModel* model, const mjData* data, const RecordOptions& options,
                   std::unique_ptr<FrameSink> sink, double start_time)
    : options_(options),
      renderer_(model, options.width, options.height, options.quality),
      camera_(make_camera(model, data, options.camera, double(options.width) / options.height)),
      clock_(options.fps, start_time),
      sink_(std::move(sink)) {
  if (!sink_) throw std::invalid_argument("Recorder needs a frame sink");
  if (options_.style.scale <= 0) options_.style.scale = overlay_scale(model, data);
}

Recorder::Recorder(const mjModel* model, const mjData* data, const RecordOptions& options)
    : Recorder(model, data, options, make_sink(options), data->time) {}

bool Recorder::on_substep(const mjModel* model, mjData* data, const OverlayData& overlay) {
  if (!clock_.due(data->time)) return false;
  capture(model, data, overlay);
  return true;
}

void Recorder::capture(const mjModel* model, mjData* data, const OverlayData& overlay) {
  render_frame(renderer_, model, data, camera_, options_.overlays ? &overlay : nullptr,
               options_.style, frame_);
  sink_->write(frame_);
}

void Recorder::finish() {
  sink_->finish();
}

}  // namespace ropras3::sim
