// libFuzzer target: arbitrary bytes as a trace file (sim/render/trace.h). Recognising it
// (is_trace_file), loading it and fitting it to a small world (its sites, then each frame's
// state) must each either work or throw a std::exception with a message; never crash, hang,
// leak or hit undefined behaviour (ASan and UBSan are on). Issue 18.
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "sim/render/trace.h"
#include "sim/world/mujoco_errors.h"

namespace fs = std::filesystem;
using namespace ropras3::sim;

namespace {

// A world with a 2-joint robot, a mocap body and two sites (the seeds' traces fit it): what a
// trace's sites and frames must fit.
constexpr char kWorld[] = R"(<mujoco>
  <worldbody>
    <site name="goal0" pos="7 7 0.5" size="0.5"/>
    <site name="spawn0" pos="1 1 0.5" size="0.3"/>
    <body name="robot">
      <joint name="robot_x" type="slide" axis="1 0 0"/>
      <joint name="robot_y" type="slide" axis="0 1 0"/>
      <geom type="box" size="0.2 0.2 0.2"/>
    </body>
    <body name="target" mocap="true"><geom type="sphere" size="0.2" contype="0"/></body>
  </worldbody>
</mujoco>)";

mjModel* model() {
  static mjModel* m = [] {
    world::install_mujoco_handlers();
    auto vfs = std::make_unique<mjVFS>();
    mj_defaultVFS(vfs.get());
    mj_makeEmptyFileVFS(vfs.get(), "fuzz_world.xml", int(sizeof kWorld - 1));
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "fuzz_world.xml")], kWorld,
                sizeof kWorld - 1);
    std::array<char, 512> err{};
    mjModel* loaded = mj_loadXML("fuzz_world.xml", vfs.get(), err.data(), int(err.size()));
    mj_deleteVFS(vfs.get());
    if (!loaded) std::abort();
    return loaded;
  }();
  return m;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path =
      ((fs::is_directory("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path()) /
       ("ropras3_fuzz_trace_" + std::to_string(::getpid()) + ".json"))
          .string();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  (void)render::is_trace_file(path);
  try {
    const render::EpisodeTrace trace = render::load_trace(path);
    std::unique_ptr<mjModel, void (*)(mjModel*)> m(mj_copyModel(nullptr, model()), mj_deleteModel);
    std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m.get()), mj_deleteData);
    render::apply_sites(m.get(), trace);
    render::restore_state(m.get(), d.get(), trace.initial);
    for (const render::TraceFrame& f : trace.frames) {
      render::restore_state(m.get(), d.get(), f);
      if (f.overlay >= 0) (void)trace.overlays.at(std::size_t(f.overlay));
    }
  } catch (const std::exception&) {
  }
  return 0;
}
