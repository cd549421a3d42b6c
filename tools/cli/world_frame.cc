// `ropras3 world frame FILE -o PNG`: render one off-screen frame of a world as it loads.
#include <cstdio>
#include <filesystem>
#include <string>

#include "sim/render/still.h"
#include "sim/world/world.h"
#include "tools/cli/commands.h"
#include "tools/cli/validators.h"

namespace ropras3::cli {
namespace {

struct FrameArgs {
  std::string world;
  std::string out = "renders/frame.png";
  int width = 640;
  int height = 480;
};

int run_frame(const FrameArgs& a) {
  const sim::world::World world = sim::world::World::load(a.world);
  sim::render::StillOptions still;
  still.width = a.width;
  still.height = a.height;
  still.camera = sim::render::CameraPreset::Free;
  still.first_keyframe = false;  // as the world loads
  still.elevation = -60;
  const sim::render::Image img = sim::render::render_still(world, still);
  const auto parent = std::filesystem::path(a.out).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  sim::render::write_png(img, a.out);
  std::printf("wrote %s (%dx%d) from %s\n", a.out.c_str(), img.width, img.height, a.world.c_str());
  return 0;
}

}  // namespace

void add_world_frame(CLI::App& world) {
  auto args = std::make_shared<FrameArgs>();
  CLI::App* cmd = world.add_subcommand("frame", "render one off-screen frame of a world to PNG");
  cmd->add_option("file", args->world, "world name (worlds/NAME.xml) or MJCF file")
      ->required()
      ->transform(world_file());
  cmd->add_option("-o,--out", args->out, "PNG to write")->capture_default_str();
  cmd->add_option("--width", args->width, "image width")
      ->capture_default_str()
      ->check(whole_number(16, 8192));
  cmd->add_option("--height", args->height, "image height")
      ->capture_default_str()
      ->check(whole_number(16, 8192));
  cmd->callback([args] { run_frame(*args); });
}

}  // namespace ropras3::cli
