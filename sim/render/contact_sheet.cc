#include "sim/render/contact_sheet.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace ropras3::sim::render {
namespace {

bool same_frame(const TraceFrame& a, const TraceFrame& b) {
  return a.time == b.time && a.qpos == b.qpos && a.mocap_pos == b.mocap_pos &&
         a.overlay == b.overlay;
}

// Renders into a list instead of a video.
class Collect final : public FrameSink {
 public:
  void write(const Image& frame) override { images.push_back(frame); }
  void finish() override {}
  int frames() const override { return int(images.size()); }
  std::string describe() const override { return "stills"; }
  std::vector<Image> images;
};

}  // namespace

int shown_frames(const EpisodeTrace& trace) {
  int n = int(trace.frames.size());
  while (n > 1 && same_frame(trace.frames[std::size_t(n - 1)], trace.frames[std::size_t(n - 2)]))
    --n;
  return n;
}

std::vector<int> evenly_spread(const EpisodeTrace& trace, int count) {
  const int n = shown_frames(trace);
  std::vector<int> out;
  if (n == 0 || count <= 0) return out;
  for (int k = 0; k < count; ++k)
    out.push_back(count == 1 ? n - 1 : int(std::lround(double(k) * (n - 1) / (count - 1))));
  return out;
}

std::vector<Image> render_trace_frames(const mjModel* model, const EpisodeTrace& trace,
                                       const RecordOptions& options,
                                       const std::vector<int>& which) {
  for (int w : which)
    if (w < 0 || w >= int(trace.frames.size()))
      throw std::invalid_argument("the trace has no frame " + std::to_string(w) + " (it has " +
                                  std::to_string(trace.frames.size()) + ")");
  // Up to the last frame asked for, drawing only those asked for: the follow camera eases
  // toward the robot frame by frame, so every frame before must still move it.
  EpisodeTrace head = trace;
  const int last = which.empty() ? -1 : *std::max_element(which.begin(), which.end());
  head.frames.resize(std::size_t(last + 1));
  std::vector<bool> only(head.frames.size(), false);
  for (int w : which) only[std::size_t(w)] = true;
  Collect sink;
  replay(model, head, options, sink, {}, &only);
  // The sink holds them in frame order, each once: put them in `which`'s order.
  std::vector<int> order;
  for (std::size_t i = 0; i < only.size(); ++i)
    if (only[i]) order.push_back(int(i));
  std::vector<Image> out;
  for (int w : which)
    out.push_back(
        sink.images[std::size_t(std::find(order.begin(), order.end(), w) - order.begin())]);
  return out;
}

Image tile(const std::vector<Image>& images, int columns, int gap) {
  if (images.empty()) throw std::invalid_argument("no images to tile");
  const int w = images[0].width, h = images[0].height;
  const int cols = std::clamp(columns, 1, int(images.size()));
  const int rows = (int(images.size()) + cols - 1) / cols;
  Image out;
  out.width = cols * w + (cols + 1) * gap;
  out.height = rows * h + (rows + 1) * gap;
  out.rgb.assign(std::size_t(out.width) * out.height * 3, 40);
  for (std::size_t i = 0; i < images.size(); ++i) {
    const Image& img = images[i];
    if (img.width != w || img.height != h) throw std::invalid_argument("tiles differ in size");
    const int x0 = gap + int(i) % cols * (w + gap), y0 = gap + int(i) / cols * (h + gap);
    for (int y = 0; y < h; ++y)
      std::memcpy(&out.rgb[3 * (std::size_t(y0 + y) * out.width + x0)], img.at(0, y),
                  std::size_t(w) * 3);
  }
  return out;
}

}  // namespace ropras3::sim::render
