// What the agent believed and did, drawn over a rendered world: plain data the episode code
// fills each step, and the function that appends it to an mjvScene as decor geoms.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "sim/render/offscreen.h"

namespace ropras3::sim::render {

// One position reading: the measured position, and (when known) where the sensor was, so
// a line shows who saw what (a landmark reading at the robot, a drone sensing the target).
struct Reading {
  Eigen::Vector3d value = Eigen::Vector3d::Zero();
  std::optional<Eigen::Vector3d> sensor;
};

// Everything drawn on top of one frame. Empty fields draw nothing. 2-D worlds give points at
// the robot's height (the renderer does not guess a z).
struct OverlayData {
  // Belief particles and their weights (same length, or weights empty for uniform).
  std::vector<Eigen::Vector3d> particles;
  std::vector<double> weights;
  // The macro action being executed: per robot, the positions it passes through from the
  // robot's true position on (Drone Tag: one polyline per drone).
  std::vector<std::vector<Eigen::Vector3d>> plans;
  // Readings received this step (landmark, light stripe, drone sensing).
  std::vector<Reading> readings;
  // Drone Tag: the believed target position and the belief's spread per axis (std. dev.,
  // metres): an ellipsoid of these half-axes, unless it would hide the arena (then the
  // target's particles alone show the belief).
  std::optional<Eigen::Vector3d> target_belief;
  Eigen::Vector3d target_spread = Eigen::Vector3d::Zero();
  // The status line: primitive step, total reward so far, planner name, outcome
  // ("running", "goal", "danger", "timeout", "captured", …).
  int step = -1;  // < 0: no status line
  double reward = 0;
  std::string planner;
  std::string outcome;
  std::string note;  // free text appended to the status line
};

// Look of the overlays. Sizes are in metres; `scale` (set from the world's extent by the
// recorder) multiplies them so a 50 m maze and an 8 m Light-Dark box both read well.
struct OverlayStyle {
  double scale = 1.0;
  double particle_radius = 0.05;
  double plan_width = 0.05;
  // Half the robot's half-width at scale 1 (Light-Dark's 0.25 m box), so a reading at the
  // robot leaves the robot visible around it.
  double reading_radius = 0.04;
  // Opaque by default: translucent geoms are depth-sorted and blended, which llvmpipe pays
  // for per pixel, and a thousand overlapping translucent boxes read as a smear anyway.
  float particle_alpha = 1.0f;
  int max_particles = 2000;  // beyond this the heaviest are drawn (uniform: an even subsample)
  // > 0: a marker of this radius (times `scale`) at each robot's true position (the first point
  // of its plan), with a line down to the floor (z = 0) that shows its height, for robots too
  // small to see in the frame (Drone Tag's drones in the wide view). 0: none. The recorder
  // chooses it (robot_halo()).
  double robot_halo = 0;
  // The target-belief ellipsoid is drawn only while every half-axis is at most this (metres,
  // not scaled); the recorder sets it to an eighth of the map's width.
  double max_glyph = 1e9;
};

// Appends the overlay's geoms to `scene` (after mjv_updateScene, before mjr_render); stops
// quietly when the scene's geom buffer is full. Returns the number of geoms added. With
// `batch`, opaque particles go there instead, as cubes the renderer draws in one call
// (OffscreenRenderer::markers), and count in the return value too.
int add_overlay(mjvScene& scene, const OverlayData& overlay, const OverlayStyle& style = {},
                std::vector<BoxMarker>* batch = nullptr);

// A halo of radius style.robot_halo × style.scale at `at`, in `rgba`, with a line down to the
// floor (z = 0) that shows its height: what add_overlay gives each robot, for anything else as
// small in the frame (Drone Tag's target). Returns the geoms added (fewer when the scene fills).
int add_halo(mjvScene& scene, const Eigen::Vector3d& at, const OverlayStyle& style,
             const float rgba[4]);

// The status line as drawn: "step 12   reward -1.2   rop   running".
std::string status_line(const OverlayData& overlay);

// The particle colour for a weight relative to the heaviest (0 → cool blue, 1 → hot red).
void weight_color(double relative, float rgba[4]);

}  // namespace ropras3::sim::render
