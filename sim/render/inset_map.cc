#include "sim/render/inset_map.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "sim/render/camera.h"

namespace ropras3::sim::render {
namespace {

// Drops the scene's geoms that belong to `body`, keeping the others in order.
void hide_body(mjvScene& scene, const mjModel* model, int body) {
  int kept = 0;
  for (int i = 0; i < scene.ngeom; ++i) {
    const mjvGeom& g = scene.geoms[i];
    const bool of_body = g.objtype == mjOBJ_GEOM && g.objid >= 0 && g.objid < model->ngeom &&
                         model->geom_bodyid[g.objid] == body;
    if (!of_body) scene.geoms[kept++] = g;
  }
  scene.ngeom = kept;
}

// Paints one pixel of the map's area of `frame`, clipped to the map.
struct MapPainter {
  Image& frame;
  Eigen::Vector2i origin;
  int width, height;

  void put(int x, int y, const std::uint8_t rgb[3]) const {
    if (x < 0 || y < 0 || x >= width || y >= height) return;
    std::uint8_t* p = &frame.rgb[3 * (std::size_t(origin.y() + y) * frame.width + origin.x() + x)];
    p[0] = rgb[0];
    p[1] = rgb[1];
    p[2] = rgb[2];
  }
  void square(const Eigen::Vector2d& at, int side, const std::uint8_t rgb[3]) const {
    const int x0 = int(std::floor(at.x() - 0.5 * (side - 1)));
    const int y0 = int(std::floor(at.y() - 0.5 * (side - 1)));
    for (int y = y0; y < y0 + side; ++y)
      for (int x = x0; x < x0 + side; ++x) put(x, y, rgb);
  }
  void disc(const Eigen::Vector2d& at, double radius, const std::uint8_t rgb[3]) const {
    const int r = int(std::ceil(radius));
    const int cx = int(std::floor(at.x())), cy = int(std::floor(at.y()));
    for (int y = cy - r; y <= cy + r; ++y)
      for (int x = cx - r; x <= cx + r; ++x) {
        const double dx = x + 0.5 - at.x(), dy = y + 0.5 - at.y();
        if (dx * dx + dy * dy <= radius * radius) put(x, y, rgb);
      }
  }
  void line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const std::uint8_t rgb[3]) const {
    // Half-pixel steps: every pixel the segment crosses gets painted, none twice too often.
    const double length = (b - a).norm();
    if (!std::isfinite(length)) return;
    const int steps = std::min(4096, std::max(1, int(std::ceil(2.0 * length))));
    for (int i = 0; i <= steps; ++i) {
      const Eigen::Vector2d p = a + (b - a) * (double(i) / steps);
      put(int(std::floor(p.x())), int(std::floor(p.y())), rgb);
    }
  }
};

std::uint8_t to_byte(float v) {
  return std::uint8_t(std::lround(255.0f * std::clamp(v, 0.0f, 1.0f)));
}

}  // namespace

InsetMap make_inset_map(OffscreenRenderer& renderer, const mjModel* model, mjData* data, int hidden,
                        int max_width, int max_height) {
  mjvCamera camera = make_camera(model, data, CameraPreset::TopDown,
                                 double(renderer.width()) / std::max(renderer.height(), 1));
  renderer.update_scene(model, data, camera);
  if (hidden >= 0) hide_body(renderer.scene(), model, hidden);
  Image full;
  renderer.draw(full);

  // The map is the world's extent as the top-down view frames it, at the robot's height (where
  // the map is exact; taller things, nearer the camera, look a little larger).
  const Extent e = world_extent(model, data);
  const double z = hidden >= 0 ? data->xpos[3 * hidden + 2] : e.lo.z();
  const auto at = [&](double px, double py, double pz) {
    return renderer.pixel(Eigen::Vector3d(px, py, pz), false).value_or(Eigen::Vector2d::Zero());
  };
  const Eigen::Vector2d c0 = at(e.lo.x(), e.hi.y(), z);  // top left
  const Eigen::Vector2d c1 = at(e.hi.x(), e.lo.y(), z);  // bottom right
  const int x0 = std::clamp(int(std::floor(std::min(c0.x(), c1.x()))), 0, full.width - 1);
  const int y0 = std::clamp(int(std::floor(std::min(c0.y(), c1.y()))), 0, full.height - 1);
  const int x1 = std::clamp(int(std::ceil(std::max(c0.x(), c1.x()))), x0 + 1, full.width);
  const int y1 = std::clamp(int(std::ceil(std::max(c0.y(), c1.y()))), y0 + 1, full.height);
  const double scale =
      std::min({1.0, double(max_width) / (x1 - x0), double(max_height) / (y1 - y0)});

  InsetMap inset;
  Image& map = inset.map;
  map.width = std::max(1, int(std::lround((x1 - x0) * scale)));
  map.height = std::max(1, int(std::lround((y1 - y0) * scale)));
  map.rgb.assign(std::size_t(map.width) * map.height * 3, 0);
  // Each map pixel is the mean of the full image's pixels it covers.
  for (int j = 0; j < map.height; ++j) {
    const int sy0 = y0 + int(std::floor(j / scale));
    const int sy1 = std::clamp(y0 + int(std::ceil((j + 1) / scale)), sy0 + 1, y1);
    for (int i = 0; i < map.width; ++i) {
      const int sx0 = x0 + int(std::floor(i / scale));
      const int sx1 = std::clamp(x0 + int(std::ceil((i + 1) / scale)), sx0 + 1, x1);
      unsigned sum[3] = {0, 0, 0};
      for (int y = sy0; y < sy1; ++y)
        for (int x = sx0; x < sx1; ++x)
          for (int c = 0; c < 3; ++c) sum[c] += full.at(x, y)[c];
      const unsigned n = unsigned((sy1 - sy0) * (sx1 - sx0));
      std::uint8_t* p = &map.rgb[3 * (std::size_t(j) * map.width + i)];
      for (int c = 0; c < 3; ++c) p[c] = std::uint8_t((sum[c] + n / 2) / n);
    }
  }

  // The camera looks straight down, so a plane of constant height maps to the picture by an
  // affine map: fixed by three points at the robot's height.
  const double wx = std::max(e.hi.x() - e.lo.x(), 1e-9), wy = std::max(e.hi.y() - e.lo.y(), 1e-9);
  const Eigen::Vector2d p00 = at(e.lo.x(), e.lo.y(), z);
  const Eigen::Vector2d along_x = (at(e.hi.x(), e.lo.y(), z) - p00) / wx;
  const Eigen::Vector2d along_y = (at(e.lo.x(), e.hi.y(), z) - p00) / wy;
  const Eigen::Vector2d offset = p00 - along_x * e.lo.x() - along_y * e.lo.y();
  inset.to_pixel.col(0) = along_x * scale;
  inset.to_pixel.col(1) = along_y * scale;
  inset.to_pixel.col(2) = (offset - Eigen::Vector2d(x0, y0)) * scale;
  return inset;
}

Eigen::Vector2i inset_origin(const Image& frame, const InsetMap& inset) {
  return {frame.width - inset.margin - inset.map.width,
          frame.height - inset.margin - inset.map.height};
}

void draw_inset(Image& frame, const InsetMap& inset, const OverlayData* overlay,
                const std::optional<Eigen::Vector3d>& robot) {
  const Image& map = inset.map;
  const Eigen::Vector2i origin = inset_origin(frame, inset);
  if (map.rgb.empty() || origin.x() < 1 || origin.y() < 1) return;  // no room in this frame
  const MapPainter paint{frame, origin, map.width, map.height};

  static constexpr std::uint8_t kBorder[3] = {235, 235, 235};
  const MapPainter around{frame, origin - Eigen::Vector2i(1, 1), map.width + 2, map.height + 2};
  for (int x = 0; x < map.width + 2; ++x) {
    around.put(x, 0, kBorder);
    around.put(x, map.height + 1, kBorder);
  }
  for (int y = 0; y < map.height + 2; ++y) {
    around.put(0, y, kBorder);
    around.put(map.width + 1, y, kBorder);
  }
  const std::size_t row = std::size_t(map.width) * 3;
  for (int y = 0; y < map.height; ++y)
    std::copy_n(map.at(0, y), row,
                &frame.rgb[3 * (std::size_t(origin.y() + y) * frame.width + origin.x())]);

  if (overlay) {
    const bool weighted = overlay->weights.size() == overlay->particles.size();
    double max_w = 0;
    if (weighted)
      for (double w : overlay->weights) max_w = std::max(max_w, w);
    for (std::size_t i = 0; i < overlay->particles.size(); ++i) {
      float rgba[4];
      weight_color(weighted && max_w > 0 ? overlay->weights[i] / max_w : 1.0, rgba);
      const std::uint8_t rgb[3] = {to_byte(rgba[0]), to_byte(rgba[1]), to_byte(rgba[2])};
      paint.square(inset.pixel(overlay->particles[i]), 2, rgb);
    }
    static constexpr std::uint8_t kPlan[3] = {0, 217, 242};  // the main view's plan colour
    for (const auto& plan : overlay->plans)
      for (std::size_t i = 1; i < plan.size(); ++i)
        paint.line(inset.pixel(plan[i - 1]), inset.pixel(plan[i]), kPlan);
  }
  if (robot) {
    static constexpr std::uint8_t kRing[3] = {20, 20, 25};
    static constexpr std::uint8_t kRobot[3] = {255, 128, 13};  // the robot halo's orange
    const Eigen::Vector2d at = inset.pixel(*robot);
    paint.disc(at, 3.5, kRing);
    paint.disc(at, 2.2, kRobot);
  }
}

}  // namespace ropras3::sim::render
