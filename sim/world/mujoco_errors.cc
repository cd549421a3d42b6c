#include "sim/world/mujoco_errors.h"

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <mutex>

namespace ropras3::sim::world {
namespace {

// MuJoCo is C compiled with unwind tables on Debian amd64, so an exception raised here
// propagates through its frames to our caller, as MuJoCo's own test fixture relies on.
void raise_error(const char* msg) {
  throw MujocoError(std::string("MuJoCo error: ") + msg);
}
void raise_warning(const char* msg) {
  throw MujocoError(std::string("MuJoCo warning: ") + msg);
}

}  // namespace

std::string naming_size_setting(const std::string& msg) {
  for (const char* setting : {"nconmax", "njmax", "nstack"})
    if (msg.find(setting) != std::string::npos)
      return msg + fmt::format(" (set <size {}=\"…\"/> in the world file)", setting);
  return msg;
}

void install_mujoco_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = raise_error;
    mju_user_warning = raise_warning;
  });
}

}  // namespace ropras3::sim::world
