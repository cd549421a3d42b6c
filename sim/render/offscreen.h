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

// Quality knobs that matter for software rendering speed.
struct RenderQuality {
  bool shadows = false;
  bool reflections = false;
  bool skybox = false;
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
};

// Write an image as PNG; throws std::runtime_error naming the file on failure.
void write_png(const Image& image, const std::string& path);

}  // namespace ropras3::sim::render
