// `ropras3 world frame FILE -o PNG`: render one off-screen frame of a world as it loads.
#include <mujoco/mujoco.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "sim/render/offscreen.h"
#include "sim/world/mujoco_errors.h"
#include "tools/cli/commands.h"

namespace ropras3::cli {
namespace {

struct FrameArgs {
  std::string world;
  std::string out = "renders/frame.png";
  int width = 640;
  int height = 480;
};

int run_frame(const FrameArgs& a) {
  sim::world::install_mujoco_handlers();
  std::array<char, 1024> err{};
  mjModel* m = mj_loadXML(a.world.c_str(), nullptr, err.data(), int(err.size()));
  if (!m) throw std::runtime_error(a.world + ": " + err.data());
  mjData* d = mj_makeData(m);
  try {
    mj_forward(m, d);
    sim::render::OffscreenRenderer renderer(m, a.width, a.height);
    mjvCamera cam;
    mjv_defaultFreeCamera(m, &cam);
    cam.elevation = -60;
    const sim::render::Image img = renderer.render(m, d, cam);
    const auto parent = std::filesystem::path(a.out).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent);
    sim::render::write_png(img, a.out);
    std::printf("wrote %s (%dx%d) from %s\n", a.out.c_str(), img.width, img.height,
                a.world.c_str());
  } catch (...) {
    mj_deleteData(d);
    mj_deleteModel(m);
    throw;
  }
  mj_deleteData(d);
  mj_deleteModel(m);
  return 0;
}

}  // namespace

void add_world_frame(CLI::App& world) {
  auto args = std::make_shared<FrameArgs>();
  CLI::App* cmd = world.add_subcommand("frame", "render one off-screen frame of a world to PNG");
  cmd->add_option("file", args->world, "MJCF world file")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--out", args->out, "PNG to write")->capture_default_str();
  cmd->add_option("--width", args->width, "image width")
      ->capture_default_str()
      ->check(CLI::Range(16, 8192));
  cmd->add_option("--height", args->height, "image height")
      ->capture_default_str()
      ->check(CLI::Range(16, 8192));
  cmd->callback([args] { run_frame(*args); });
}

}  // namespace ropras3::cli
