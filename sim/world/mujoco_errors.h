// MuJoCo reports errors and warnings through two global hooks; its default error hook
// exits the process. We route both to C++ exceptions so a bad world or an unstable
// simulation becomes a message the CLI can print (and a test can assert on).
#pragma once

#include <stdexcept>
#include <string>

namespace ropras3::sim::world {

// Raised for anything MuJoCo reports (mju_error, mju_warning) once handlers are installed.
struct MujocoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// MuJoCo's message, with the world-file setting to raise when it is a buffer that ran full
// ("Increase nconmax above 1": the <size nconmax="…"/> attribute of the world file).
std::string naming_size_setting(const std::string& mujoco_message);

// Install the raising handlers (idempotent, thread-safe). Every entry point that creates
// MuJoCo objects calls this first.
void install_mujoco_handlers();

}  // namespace ropras3::sim::world
