// A world file compiled without its <keyframe> block. MuJoCo checks a keyframe's sizes
// against the model before anything else, so a world that lost its robot (or a drone) fails
// with "keyframe 0: invalid qpos size"; compiling it again without keyframes lets the
// world-file contract say what is missing instead (issue 18).
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

namespace ropras3::sim::world {

// The model of `path` with the <keyframe> elements of the file itself removed (its includes
// are read as they are), or null when it has none or does not compile without them either.
std::unique_ptr<mjModel, void (*)(mjModel*)> load_without_keyframes(const std::string& path);

}  // namespace ropras3::sim::world
