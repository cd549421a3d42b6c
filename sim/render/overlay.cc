#include "sim/render/overlay.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <numeric>

namespace ropras3::sim::render {
namespace {

// Appends one decor geom, or returns nullptr when the scene is full.
mjvGeom* push(mjvScene& scene, int type, const mjtNum size[3], const mjtNum pos[3],
              const float rgba[4]) {
  if (scene.ngeom >= scene.maxgeom) return nullptr;
  mjvGeom* g = &scene.geoms[scene.ngeom++];
  mjv_initGeom(g, type, size, pos, nullptr, rgba);
  g->category = mjCAT_DECOR;
  g->objtype = mjOBJ_UNKNOWN;
  g->objid = -1;
  g->segid = -1;
  // Overlays are markers, not objects: no shine so their colours read the same everywhere.
  g->emission = 0.3f;
  g->specular = 0.0f;
  g->reflectance = 0.0f;
  return g;
}

bool connect(mjvScene& scene, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double width,
             const float rgba[4]) {
  if ((b - a).squaredNorm() < 1e-12) return true;
  mjvGeom* g = push(scene, mjGEOM_CAPSULE, nullptr, nullptr, rgba);
  if (!g) return false;
  mjv_makeConnector(g, mjGEOM_CAPSULE, width, a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
  return true;
}

bool marker(mjvScene& scene, int type, const Eigen::Vector3d& p, double radius,
            const float rgba[4]) {
  const mjtNum size[3] = {radius, radius, radius};
  const mjtNum pos[3] = {p.x(), p.y(), p.z()};
  return push(scene, type, size, pos, rgba) != nullptr;
}

// Which particles to draw: all, the heaviest, or an even subsample when weights are equal.
std::vector<std::size_t> chosen_particles(const OverlayData& o, int max_count) {
  std::vector<std::size_t> idx(o.particles.size());
  std::iota(idx.begin(), idx.end(), 0);
  const std::size_t cap = std::size_t(std::max(max_count, 0));
  if (idx.size() <= cap) return idx;
  const bool weighted = o.weights.size() == o.particles.size() &&
                        std::adjacent_find(o.weights.begin(), o.weights.end(),
                                           std::not_equal_to<>()) != o.weights.end();
  if (!weighted) {
    std::vector<std::size_t> even(cap);
    for (std::size_t k = 0; k < cap; ++k) even[k] = k * idx.size() / cap;
    return even;
  }
  std::nth_element(idx.begin(), idx.begin() + std::ptrdiff_t(cap), idx.end(),
                   [&](std::size_t a, std::size_t b) {
                     return o.weights[a] != o.weights[b] ? o.weights[a] > o.weights[b] : a < b;
                   });
  idx.resize(cap);
  std::sort(idx.begin(), idx.end());
  return idx;
}

}  // namespace

int add_halo(mjvScene& scene, const Eigen::Vector3d& at, const OverlayStyle& style,
             const float rgba[4]) {
  const double k = style.scale;
  if (!marker(scene, mjGEOM_SPHERE, at, style.robot_halo * k, rgba)) return 0;
  if (!connect(scene, at, {at.x(), at.y(), 0.0}, 0.4 * style.plan_width * k, rgba)) return 1;
  return at.z() * at.z() < 1e-12 ? 1 : 2;
}

void weight_color(double relative, float rgba[4]) {
  const float t = float(std::clamp(relative, 0.0, 1.0));
  // Blue → magenta → red: stays distinct from the floor, the green goal and the orange robot.
  rgba[0] = 0.15f + 0.85f * t;
  rgba[1] = 0.25f * (1.0f - t);
  rgba[2] = 1.0f - 0.8f * t;
}

std::string status_line(const OverlayData& o) {
  if (o.step < 0) return o.note;
  std::string s = fmt::format("step {}   reward {:.1f}", o.step, o.reward);
  if (!o.planner.empty()) s += "   " + o.planner;
  if (!o.outcome.empty()) s += "   " + o.outcome;
  if (!o.note.empty()) s += "   " + o.note;
  return s;
}

int add_overlay(mjvScene& scene, const OverlayData& o, const OverlayStyle& style,
                std::vector<BoxMarker>* batch) {
  const int before = scene.ngeom;
  const bool batched = batch != nullptr && style.particle_alpha >= 1.0f;
  int in_batch = 0;
  const double k = style.scale;

  // Particles are boxes: a sphere costs ~6x more to rasterise in software, and at a few
  // pixels across the shape does not show.
  double max_w = 0;
  const bool weighted = o.weights.size() == o.particles.size() && !o.weights.empty();
  if (weighted) max_w = *std::max_element(o.weights.begin(), o.weights.end());
  for (std::size_t i : chosen_particles(o, style.max_particles)) {
    float rgba[4];
    weight_color(weighted && max_w > 0 ? o.weights[i] / max_w : 1.0, rgba);
    rgba[3] = style.particle_alpha;
    if (batched) {
      const Eigen::Vector3d& p = o.particles[i];
      batch->push_back({{float(p.x()), float(p.y()), float(p.z())},
                        float(style.particle_radius * k),
                        {rgba[0], rgba[1], rgba[2], 1.0f}});
      ++in_batch;
    } else if (!marker(scene, mjGEOM_BOX, o.particles[i], style.particle_radius * k, rgba)) {
      return in_batch + scene.ngeom - before;
    }
  }

  const float plan_rgba[4] = {0.0f, 0.85f, 0.95f, 1.0f};
  for (const std::vector<Eigen::Vector3d>& plan : o.plans) {
    for (std::size_t i = 1; i < plan.size(); ++i)
      if (!connect(scene, plan[i - 1], plan[i], style.plan_width * k, plan_rgba))
        return in_batch + scene.ngeom - before;
    if (plan.size() > 1 &&
        !marker(scene, mjGEOM_SPHERE, plan.back(), 2.0 * style.plan_width * k, plan_rgba))
      return in_batch + scene.ngeom - before;
  }

  if (style.robot_halo > 0) {
    // Orange, the robots' own colour, opaque: a marker, not a glyph of uncertainty.
    const float halo_rgba[4] = {1.0f, 0.5f, 0.05f, 1.0f};
    for (const std::vector<Eigen::Vector3d>& plan : o.plans) {
      if (plan.empty()) continue;
      const int wanted = plan.front().z() * plan.front().z() < 1e-12 ? 1 : 2;  // no line at z = 0
      if (add_halo(scene, plan.front(), style, halo_rgba) < wanted)
        return in_batch + scene.ngeom - before;
    }
  }

  const float reading_rgba[4] = {1.0f, 0.95f, 0.1f, 1.0f};
  for (const Reading& r : o.readings) {
    if (!marker(scene, mjGEOM_BOX, r.value, style.reading_radius * k, reading_rgba))
      return in_batch + scene.ngeom - before;
    if (r.sensor && !connect(scene, *r.sensor, r.value, 0.4 * style.plan_width * k, reading_rgba))
      return in_batch + scene.ngeom - before;
  }

  if (o.target_belief) {
    const float spread_rgba[4] = {1.0f, 0.3f, 0.8f, 0.3f};
    const float centre_rgba[4] = {1.0f, 0.3f, 0.8f, 1.0f};
    // One standard deviation per axis; a belief spread over the whole arena is left to its
    // particles, which show it truly, rather than drawn as a glyph hiding the arena.
    if (o.target_spread.maxCoeff() <= style.max_glyph) {
      const double floor = 4.0 * style.reading_radius * k;
      const mjtNum size[3] = {std::max(o.target_spread.x(), floor),
                              std::max(o.target_spread.y(), floor),
                              std::max(o.target_spread.z(), floor)};
      const mjtNum pos[3] = {o.target_belief->x(), o.target_belief->y(), o.target_belief->z()};
      if (!push(scene, mjGEOM_ELLIPSOID, size, pos, spread_rgba))
        return in_batch + scene.ngeom - before;
    }
    marker(scene, mjGEOM_SPHERE, *o.target_belief, 2.0 * style.reading_radius * k, centre_rgba);
  }
  return in_batch + scene.ngeom - before;
}

}  // namespace ropras3::sim::render
