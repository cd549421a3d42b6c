// sim::world::WorldError: what loading a world file throws when the file cannot be used.
#pragma once

#include <stdexcept>

namespace ropras3::sim::world {

// A world file that cannot be used: malformed MJCF, a missing robot, an unknown scenario, an
// unsupported region shape, a parameter out of range. what() is "FILE: ELEMENT: problem".
struct WorldError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace ropras3::sim::world
