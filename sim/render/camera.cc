#include "sim/render/camera.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace ropras3::sim::render {
namespace {

Eigen::Matrix3d rot_of(const mjtNum* mat) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = mat[3 * i + j];
  return r;
}

// Half-extents along the world axes of a shape with local half-extents `local`.
Eigen::Vector3d world_half(const Eigen::Matrix3d& rot, const Eigen::Vector3d& local) {
  return rot.cwiseAbs() * local;
}

struct Grow {
  Extent e{Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()),
           Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity())};
  bool any = false;
  void add(const Eigen::Vector3d& c, const Eigen::Vector3d& half) {
    e.lo = e.lo.cwiseMin(c - half);
    e.hi = e.hi.cwiseMax(c + half);
    any = true;
  }
};

// The follow camera's candidate views, (azimuth, elevation) in degrees: steep first (to see down
// between Random3D's blocks), eight directions round the robot at each elevation.
// Made once: FollowView::update walks them on frames where the robot is hidden.
const std::vector<std::pair<double, double>>& follow_views() {
  static const std::vector<std::pair<double, double>> views = [] {
    std::vector<std::pair<double, double>> v;
    for (double elevation : {-65.0, -80.0, -50.0})
      for (int k = 0; k < 8; ++k) v.emplace_back(60.0 + 45.0 * k, elevation);
    return v;
  }();
  return views;
}

// Whether a ray from the body's centre to a camera at (azimuth, elevation, distance) meets no
// geom but the body's own.
bool view_clear(const mjModel* m, const mjData* d, int body, double azimuth, double elevation,
                double distance) {
  const mjtNum at[3] = {d->xpos[3 * body], d->xpos[3 * body + 1], d->xpos[3 * body + 2]};
  const double a = azimuth * M_PI / 180, e = elevation * M_PI / 180;
  // The camera sits opposite its viewing direction from the body.
  const mjtNum to_camera[3] = {-std::cos(e) * std::cos(a), -std::cos(e) * std::sin(a),
                               -std::sin(e)};
  int geom = -1;
  const mjtNum hit = mj_ray(m, d, at, to_camera, nullptr, 1, body, &geom);
  return hit < 0 || hit > distance;
}

// The first candidate view from which nothing stands between the camera and the body; nullopt
// when every candidate is blocked.
std::optional<std::pair<double, double>> unoccluded_view(const mjModel* m, const mjData* d,
                                                         int body, double distance) {
  for (const auto& [azimuth, elevation] : follow_views())
    if (view_clear(m, d, body, azimuth, elevation, distance))
      return std::make_pair(azimuth, elevation);
  return std::nullopt;
}

double fovy_rad(const mjModel* m) {
  return m->vis.global.fovy * M_PI / 180.0;
}

// Where the corners of a box land in the picture of a free camera at `azimuth`, `elevation`
// (degrees, the camera's axes as mjv_updateCamera sets them) looking at `lookat` from
// `distance`: the bounds of their horizontal and vertical image-plane coordinates over depth (so
// a corner is in the frame when |x| <= tan_half * aspect and |y| <= tan_half); nullopt when a
// corner is behind the camera.
struct CornerSpread {
  double x_lo, x_hi, y_lo, y_hi;
};
std::optional<CornerSpread> corner_spread(const Eigen::Vector3d& lookat, double azimuth,
                                          double elevation, double distance, const Extent& box) {
  const double az = azimuth * M_PI / 180.0, el = elevation * M_PI / 180.0;
  const Eigen::Vector3d forward(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                                std::sin(el));
  const Eigen::Vector3d up(-std::sin(el) * std::cos(az), -std::sin(el) * std::sin(az),
                           std::cos(el));
  const Eigen::Vector3d right = forward.cross(up);
  const Eigen::Vector3d eye = lookat - distance * forward;
  CornerSpread s{1e300, -1e300, 1e300, -1e300};
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d corner((k & 1 ? box.hi : box.lo).x(), (k & 2 ? box.hi : box.lo).y(),
                                 (k & 4 ? box.hi : box.lo).z());
    const Eigen::Vector3d v = corner - eye;
    const double depth = v.dot(forward);
    if (depth <= 1e-6) return std::nullopt;
    const double x = v.dot(right) / depth, y = v.dot(up) / depth;
    s = {std::min(s.x_lo, x), std::max(s.x_hi, x), std::min(s.y_lo, y), std::max(s.y_hi, y)};
  }
  return s;
}

// Bisection for the smallest x in [lo, hi] with pred(x) true, pred false below it and true above.
template <class Pred>
double smallest_true(double lo, double hi, Pred pred) {
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (pred(mid) ? hi : lo) = mid;
  }
  return hi;
}

}  // namespace

int tracked_body(const mjModel* m) {
  for (const char* name : {"robot", "drone0"}) {
    const int id = mj_name2id(m, mjOBJ_BODY, name);
    if (id >= 0) return id;
  }
  return -1;
}

CameraPreset parse_camera_preset(const std::string& name) {
  if (name == "auto") return CameraPreset::Auto;
  if (name == "top") return CameraPreset::TopDown;
  if (name == "follow") return CameraPreset::Follow;
  if (name == "wide") return CameraPreset::Wide;
  if (name == "free") return CameraPreset::Free;
  throw std::invalid_argument("unknown camera preset '" + name +
                              "' (expected auto, top, follow, wide or free)");
}

const char* to_string(CameraPreset preset) {
  switch (preset) {
    case CameraPreset::Auto:
      return "auto";
    case CameraPreset::TopDown:
      return "top";
    case CameraPreset::Follow:
      return "follow";
    case CameraPreset::Wide:
      return "wide";
    case CameraPreset::Free:
      return "free";
  }
  return "auto";
}

// Half extents along the world axes of a geom or site of MuJoCo type `type` and size `s`,
// oriented by r. `fallback` > 0 stands for types without a box-like size (meshes, height
// fields: their bounding radius); sites always have one.
static Eigen::Vector3d shape_half(int type, const mjtNum* s, const Eigen::Matrix3d& r,
                                  double fallback) {
  switch (type) {
    case mjGEOM_PLANE:
      return world_half(r, {s[0], s[1], 0});
    case mjGEOM_SPHERE:
      return Eigen::Vector3d::Constant(s[0]);
    case mjGEOM_CAPSULE:
      return world_half(r, {0, 0, s[1]}).array() + s[0];
    case mjGEOM_CYLINDER:
      return world_half(r, {s[0], s[0], s[1]});
    case mjGEOM_BOX:
    case mjGEOM_ELLIPSOID:
      return world_half(r, {s[0], s[1], s[2]});
    default:
      return fallback > 0 ? Eigen::Vector3d::Constant(fallback) : world_half(r, {s[0], s[1], s[2]});
  }
}

Extent world_extent(const mjModel* m, const mjData* d) {
  Grow g;
  for (int i = 0; i < m->ngeom; ++i) {
    // Only what never moves frames the view; robots and targets move inside it.
    if (m->body_weldid[m->geom_bodyid[i]] != 0) continue;
    const mjtNum* s = m->geom_size + 3 * i;
    // An infinite plane (size 0) frames nothing.
    if (m->geom_type[i] == mjGEOM_PLANE && !(s[0] > 0 && s[1] > 0)) continue;
    const Eigen::Map<const Eigen::Vector3d> c(d->geom_xpos + 3 * i);
    g.add(c, shape_half(m->geom_type[i], s, rot_of(d->geom_xmat + 9 * i), m->geom_rbound[i]));
  }
  for (int i = 0; i < m->nsite; ++i) {
    const Eigen::Map<const Eigen::Vector3d> c(d->site_xpos + 3 * i);
    g.add(c, shape_half(m->site_type[i], m->site_size + 3 * i, rot_of(d->site_xmat + 9 * i), 0));
  }
  if (!g.any) {
    const Eigen::Map<const Eigen::Vector3d> c(m->stat.center);
    g.add(c, Eigen::Vector3d::Constant(std::max<double>(m->stat.extent, 1.0)));
  }
  return g.e;
}

mjvCamera make_camera(const mjModel* m, const mjData* d, CameraPreset preset, double aspect,
                      const std::optional<Extent>& focus) {
  if (preset == CameraPreset::Auto) preset = CameraPreset::Wide;  // see camera.h
  mjvCamera cam;
  mjv_defaultFreeCamera(m, &cam);
  if (preset == CameraPreset::Free) return cam;
  const Extent e = world_extent(m, d);
  const Eigen::Vector3d half = 0.5 * (e.hi - e.lo);
  const double tan_half = std::tan(0.5 * fovy_rad(m));
  const int body = tracked_body(m);
  if (preset == CameraPreset::Follow && body < 0) preset = CameraPreset::Wide;

  switch (preset) {
    case CameraPreset::TopDown: {
      // Straight down with +x to the right and +y up the image; far enough that the
      // whole map (or the focus box) fits with a small margin, measured from the top of the
      // tallest thing.
      cam.type = mjCAMERA_FREE;
      const Extent& f = focus ? *focus : e;
      const Eigen::Vector3d fhalf = 0.5 * (f.hi - f.lo);
      cam.lookat[0] = f.center().x();
      cam.lookat[1] = f.center().y();
      cam.lookat[2] = e.hi.z();
      cam.azimuth = 90;
      cam.elevation = -90;
      const double fit = std::max(fhalf.y(), fhalf.x() / std::max(aspect, 1e-3));
      cam.distance = 1.04 * fit / tan_half;
      break;
    }
    case CameraPreset::Follow: {
      cam.type = mjCAMERA_TRACKING;
      cam.trackbodyid = body;
      for (int k = 0; k < 3; ++k) cam.lookat[k] = d->xpos[3 * body + k];
      // Steep enough to see down between Random3D's blocks, far enough to show the
      // neighbourhood the next macro action crosses; of a few such views, the first from
      // which nothing stands between the camera and the robot.
      cam.distance = std::clamp(0.5 * std::max(half.x(), half.y()), 4.0, 30.0);
      cam.azimuth = 60;
      cam.elevation = -65;
      if (const auto view = unoccluded_view(m, d, body, cam.distance)) {
        cam.azimuth = view->first;
        cam.elevation = view->second;
      }
      break;
    }
    case CameraPreset::Wide: {
      // From the south at 75 degrees down (steep, so the far half is drawn nearly as large as
      // the near: at 60 the far edge was three quarters as wide), as near as the whole world
      // allows: the world's centre moved along the ground so that as much of the picture is
      // left above the world as below it (its near edge still looks a little larger than its
      // far one), then the nearest distance at which every corner of its extent is in the
      // frame; twice, as each step moves the other.
      cam.type = mjCAMERA_FREE;
      cam.azimuth = 90;
      cam.elevation = -75;
      constexpr double kFill = 0.96;
      const double az = cam.azimuth * M_PI / 180.0;
      const Eigen::Vector3d along(std::cos(az), std::sin(az), 0.0);
      const Eigen::Vector3d centre(e.center().x(), e.center().y(), e.lo.z());
      const double size = std::max((e.hi - e.lo).norm(), 1e-3);
      const auto spread = [&](double shift, double distance) {
        return corner_spread(centre + shift * along, cam.azimuth, cam.elevation, distance, e);
      };
      double shift = 0, distance = 2 * size / tan_half;
      for (int pass = 0; pass < 3; ++pass) {
        // Moving the point looked at further away moves the world down the picture.
        shift = smallest_true(-size, size, [&](double s) {
          const auto c = spread(s, distance);
          return !c || c->y_hi + c->y_lo <= 0;
        });
        distance = smallest_true(0, 100 * size / tan_half, [&](double dist) {
          const auto c = spread(shift, dist);
          return c && std::max(-c->x_lo, c->x_hi) <= kFill * tan_half * aspect &&
                 std::max(-c->y_lo, c->y_hi) <= kFill * tan_half;
        });
      }
      for (int k = 0; k < 3; ++k) cam.lookat[k] = (centre + shift * along)[k];
      cam.distance = distance;
      break;
    }
    default:
      break;
  }
  return cam;
}

bool FollowView::update(const mjModel* m, const mjData* d, mjvCamera& cam) {
  if (cam.type != mjCAMERA_TRACKING || cam.trackbodyid < 0 || cam.trackbodyid >= m->nbody)
    return false;
  const int body = cam.trackbodyid;
  if (view_clear(m, d, body, cam.azimuth, cam.elevation, cam.distance)) {
    blocked_frames_ = 0;
    return false;
  }
  if (++blocked_frames_ < kBlockedFrames) return false;
  // Of the clear candidates, the one nearest the current view, so the picture turns as little
  // as it can.
  auto turn = [&](double azimuth, double elevation) {
    const double da = std::remainder(azimuth - cam.azimuth, 360.0);
    return std::hypot(da, elevation - cam.elevation);
  };
  std::optional<std::pair<double, double>> best;
  for (const auto& [azimuth, elevation] : follow_views()) {
    if (!view_clear(m, d, body, azimuth, elevation, cam.distance)) continue;
    if (!best || turn(azimuth, elevation) < turn(best->first, best->second))
      best = std::make_pair(azimuth, elevation);
  }
  if (!best) return false;  // blocked from everywhere: keep the view rather than spin
  cam.azimuth = best->first;
  cam.elevation = best->second;
  blocked_frames_ = 0;
  return true;
}

std::optional<Eigen::Vector2d> project(const mjvScene& scene, int width, int height,
                                       const Eigen::Vector3d& point) {
  // mjr_render draws the average of the two eyes with a frustum whose horizontal half-size
  // follows the viewport's aspect; this mirrors it.
  const mjvGLCamera c = mjv_averageCamera(&scene.camera[0], &scene.camera[1]);
  const Eigen::Vector3d pos(c.pos[0], c.pos[1], c.pos[2]);
  const Eigen::Vector3d fwd =
      Eigen::Vector3d(c.forward[0], c.forward[1], c.forward[2]).normalized();
  const Eigen::Vector3d up = Eigen::Vector3d(c.up[0], c.up[1], c.up[2]).normalized();
  const Eigen::Vector3d right = fwd.cross(up);
  const Eigen::Vector3d v = point - pos;
  const double depth = v.dot(fwd);
  if (depth <= 1e-9) return std::nullopt;
  const double near_x = c.frustum_near * v.dot(right) / depth;
  const double near_y = c.frustum_near * v.dot(up) / depth;
  const double half_h = 0.5 * (c.frustum_top - c.frustum_bottom);
  const double half_w = half_h * double(width) / double(height);
  const double ndc_x = (near_x - c.frustum_center) / half_w;
  const double ndc_y = (near_y - 0.5 * (c.frustum_top + c.frustum_bottom)) / half_h;
  return Eigen::Vector2d(0.5 * (ndc_x + 1.0) * width, 0.5 * (1.0 - ndc_y) * height);
}

}  // namespace ropras3::sim::render
