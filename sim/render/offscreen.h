// Off-screen rendering of a MuJoCo scene on the CPU: an OSMesa context, MuJoCo's renderer
// (mjr) drawing into its off-screen framebuffer, pixels read back top row first.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ropras3::sim::render {

// An RGB image, 3 bytes per pixel, rows top to bottom.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;
  const std::uint8_t* at(int x, int y) const { return &rgb[3 * (std::size_t(y) * width + x)]; }
};

// An opaque, axis-aligned cube drawn over the scene in one batch (belief particles): as
// mjvGeoms a thousand of them cost llvmpipe a draw call, a matrix and a material each, more
// than the whole world; as one vertex array they cost about a millisecond.
struct BoxMarker {
  float pos[3];
  float half;     // half the cube's side, metres
  float rgba[4];  // alpha is ignored: markers are opaque
};

// The faces of marker `b` a viewer at `eye` sees, one bit per face in the order +z, -z, +x, -x,
// +y, -y (bit 0 is +z): those whose outer side the eye is on, at most three. Only these are
// drawn; the others lie behind them.
unsigned visible_faces(const BoxMarker& b, const float eye[3]);

// Quality knobs that matter for software rendering speed.
struct RenderQuality {
  bool shadows = false;
  bool reflections = false;
  bool skybox = false;  // the model's skybox texture; without it, a flat gradient (below)
  float sky_top[3] = {0.52f, 0.64f, 0.80f};
  float sky_bottom[3] = {0.80f, 0.85f, 0.90f};
  int multisamples = 0;        // 0 = off
  bool fine_geometry = false;  // the model's box subdivision (else one quad per face: faster)
};

// One OSMesa context and one MuJoCo render context for one model. Not thread-safe: an
// OSMesa context is current on one thread; make one OffscreenRenderer per thread.
class OffscreenRenderer {
 public:
  OffscreenRenderer(const mjModel* model, int width, int height, RenderQuality quality = {});
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }

  // The scene the next render draws; callers may append overlay geoms (mjvGeom) to it
  // after update_scene() and before draw().
  mjvScene& scene() { return scene_; }
  mjvOption& options() { return option_; }
  // Cubes the next draw() adds over the scene, depth-tested against it; update_scene()
  // empties the list.
  std::vector<BoxMarker>& markers() { return markers_; }

  // Rebuild the scene from the model and data as seen by `camera`.
  void update_scene(const mjModel* model, mjData* data, mjvCamera& camera);
  // Render the current scene (with an optional text line at the top left) and read it back.
  // With `status_bar` the text goes in a dark band across the top of the image and the scene
  // is drawn below it, so the text hides nothing of the world.
  void draw(Image& out, const std::string& overlay_text = "", bool status_bar = false);
  // The band's height in pixels (one line of MuJoCo's normal font and a margin).
  int status_bar_height() const;
  // Where a world point lands in the image last drawn (nullopt: behind the camera), counting
  // the status band when it was drawn with one.
  std::optional<Eigen::Vector2d> pixel(const Eigen::Vector3d& point, bool status_bar) const;

  // Releases the GL context from the calling thread, so another thread's draw() can take it
  // (each draw() makes it current on its own thread).
  void release();

  // update_scene + draw.
  Image render(const mjModel* model, mjData* data, mjvCamera& camera);

 private:
  struct GlContext;
  std::unique_ptr<GlContext> gl_;
  mjModel* render_model_ = nullptr;  // a private copy when the off-screen buffer must grow
  int width_, height_;
  RenderQuality quality_;
  mjvScene scene_;
  mjvOption option_;
  mjrContext context_;
  std::vector<std::uint8_t> flipped_;
  std::vector<BoxMarker> markers_;
  std::vector<float> marker_xyz_, marker_rgb_;  // vertex arrays, kept to reuse their memory

  void draw_markers(const mjrRect& viewport);
  void draw_sky(const mjrRect& viewport);
};

// Write an image as PNG; throws std::runtime_error naming the file on failure.
void write_png(const Image& image, const std::string& path);

}  // namespace ropras3::sim::render
