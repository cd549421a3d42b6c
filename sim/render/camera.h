// Camera presets for rendering a world, and projecting world points to pixels.
//
// A preset is chosen by a flag, or for `auto` by the world's scenario (sim/scenarios/:
// top-down over Light-Dark, an angled view following the robot in Maze2D and Random3D, which
// turns when a block hides the robot, a wide view over the Drone Tag arena, framed as tightly
// as the whole arena allows and centred).
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <optional>
#include <string>

namespace ropras3::sim::render {

enum class CameraPreset { Auto, TopDown, Follow, Wide, Free };

// Parses "auto", "top", "follow", "wide", "free"; throws std::invalid_argument naming the value.
CameraPreset parse_camera_preset(const std::string& name);
const char* to_string(CameraPreset preset);

// Axis-aligned box around everything static worth seeing: finite floor planes, world-body
// geoms and all sites. Used to frame the top-down and wide views.
struct Extent {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero();
  Eigen::Vector3d hi = Eigen::Vector3d::Zero();
  Eigen::Vector3d center() const { return 0.5 * (lo + hi); }
};
Extent world_extent(const mjModel* model, const mjData* data);

// The body the follow camera tracks and robot markers measure: "robot", else "drone0"; -1 when
// the world has neither.
int tracked_body(const mjModel* model);

// An mjvCamera set up for one preset. `aspect` is width / height of the image, so the
// top-down view can fit the whole map. Follow tracks the body `robot` (or `drone0`); a
// world without one falls back to Wide. Auto is resolved by the caller, who knows the world's
// scenario (scenarios::camera_for); left unresolved it is Wide.
// `focus`, when given, is what the top-down view frames instead of the whole world (Light-Dark:
// the box episodes are drawn in, not the 24 m floor around it).
mjvCamera make_camera(const mjModel* model, const mjData* data, CameraPreset preset, double aspect,
                      const std::optional<Extent>& focus = std::nullopt);

// Keeps a follow camera's robot in sight as it moves. The view chosen at the start can be cut
// off later by a block between camera and robot (Random3D's dense fields); update(), called
// once per frame before drawing, turns the camera to the clear candidate view nearest its
// current one after the robot has been hidden for kBlockedFrames frames in a row, and
// otherwise leaves it alone, so a thin obstacle passing by does not make the picture jump.
// Cameras other than a tracking one are left as they are. Replay and live recording call it on
// the same frames, so both draw the same pictures.
class FollowView {
 public:
  static constexpr int kBlockedFrames = 6;  // 0.2 s at 30 fps
  // Returns true when it turned the camera.
  bool update(const mjModel* model, const mjData* data, mjvCamera& camera);

 private:
  int blocked_frames_ = 0;
};

// Where a world point lands in the last frame drawn from `scene` (after update_scene), in
// pixels with (0, 0) at the top left; nullopt when it is behind the camera.
std::optional<Eigen::Vector2d> project(const mjvScene& scene, int width, int height,
                                       const Eigen::Vector3d& point);

}  // namespace ropras3::sim::render
