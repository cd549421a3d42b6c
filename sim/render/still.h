// One still image of a world as it loads (no episode): the renders/examples/ pictures and
// `ropras3 world frame`.
#pragma once

#include <optional>

#include "sim/render/camera.h"
#include "sim/render/offscreen.h"
#include "sim/world/world.h"

namespace ropras3::sim::render {

struct StillOptions {
  int width = 640;
  int height = 480;
  RenderQuality quality;
  CameraPreset camera = CameraPreset::Wide;  // Auto: resolve it first (scenarios::camera_for)
  bool first_keyframe = true;       // the state of the world's first keyframe (robots at spawn)
  std::optional<double> elevation;  // degrees; overrides the preset's
};

Image render_still(const world::World& world, const StillOptions& options);

}  // namespace ropras3::sim::render
