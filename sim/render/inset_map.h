// A small map of the whole world from above, drawn into a corner of each frame of a follow
// camera's video, with the robot, its plan and its belief particles on it: the follow view
// shows the robot at a readable size but not where in the maze it is.
//
// The map is rendered once, when the recording is framed (the world's static geometry does not
// change during an episode), and the marks are painted on a copy of it per frame, on the CPU:
// a few hundred pixels, far cheaper than drawing the world a second time.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <optional>

#include "sim/render/offscreen.h"
#include "sim/render/overlay.h"

namespace ropras3::sim::render {

// The map and where world points land on it.
struct InsetMap {
  Image map;  // the world from straight above, without the robot
  // World (x, y) to map pixels (column, row from the top): pixel = to_pixel * (x, y, 1). Exact
  // for points at the height the map was made for (the robot's), as the camera looks straight
  // down; other heights land within a few pixels.
  Eigen::Matrix<double, 2, 3> to_pixel = Eigen::Matrix<double, 2, 3>::Zero();
  int margin = 6;  // pixels between the map and the frame's bottom right corner

  Eigen::Vector2d pixel(const Eigen::Vector3d& world) const {
    return to_pixel * Eigen::Vector3d(world.x(), world.y(), 1.0);
  }
};

// Renders the map with `renderer` (its full size, then shrunk by averaging to at most
// `max_width` × `max_height` pixels, keeping the world's proportions) from the world's top-down
// preset, with the body `hidden` (the robot, -1 for none) left out so it does not stand still on
// the map while the robot moves. Leaves the renderer's scene holding the map's view.
InsetMap make_inset_map(OffscreenRenderer& renderer, const mjModel* model, mjData* data, int hidden,
                        int max_width, int max_height);

// Copies the map into the bottom right corner of `frame` with a one-pixel light border, then
// paints on it the overlay's particles (coloured by weight, as in the main view), its plans, and
// the robot at `robot` (a dark-ringed orange disc). Marks outside the map are clipped to it.
void draw_inset(Image& frame, const InsetMap& inset, const OverlayData* overlay,
                const std::optional<Eigen::Vector3d>& robot);

// Where the map's top left pixel lands in a frame of this size.
Eigen::Vector2i inset_origin(const Image& frame, const InsetMap& inset);

}  // namespace ropras3::sim::render
