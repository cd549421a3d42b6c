// bench_render: off-screen rendering cost per committed world at 640x480 (OSMesa llvmpipe on
// the CPU), with and without the episode overlays (1000 belief particles, a 10-step plan, a
// reading, the status line), and the recorder's cost per simulated second of an episode at
// 30 fps (physics sub-steps included). Results table: bench/README.md (render section).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/random.h"
#include "sim/render/camera.h"
#include "sim/render/inset_map.h"
#include "sim/render/recorder.h"
#include "sim/scenarios/scenario.h"
#include "sim/world/world.h"
#include "sim/world/world_files.h"

namespace ropras3::bench {
namespace {

namespace fs = std::filesystem;
using namespace ropras3::sim::render;

// A committed world at its first keyframe, and the camera `auto` gives it.
struct Loaded {
  ropras3::sim::world::World world;
  const mjModel* m;
  std::unique_ptr<mjData, void (*)(mjData*)> d{nullptr, mj_deleteData};
  CameraPreset camera;
};

Loaded load(const std::string& path) {
  Loaded l{ropras3::sim::world::World::load(path),
           nullptr,
           {nullptr, mj_deleteData},
           CameraPreset::Auto};
  l.m = l.world.model();
  l.d.reset(mj_makeData(l.m));
  if (l.m->nkey > 0) mj_resetDataKeyframe(l.m, l.d.get(), 0);
  mj_forward(l.m, l.d.get());
  l.camera = ropras3::sim::scenarios::camera_for(l.world.scene(), CameraPreset::Auto);
  return l;
}

// A belief cloud around the robot (σ = 1.5 m), weights uniform in (0, 1], and a plan.
OverlayData overlay_near_robot(const mjModel* m, const mjData* d) {
  const int body =
      std::max(mj_name2id(m, mjOBJ_BODY, "robot"), mj_name2id(m, mjOBJ_BODY, "drone0"));
  const Eigen::Vector3d at(d->xpos[3 * body], d->xpos[3 * body + 1], d->xpos[3 * body + 2]);
  planner::Rng rng(7);
  OverlayData o;
  for (int i = 0; i < 1000; ++i) {
    o.particles.push_back(at + Eigen::Vector3d(1.5 * rng.normal(), 1.5 * rng.normal(), 0));
    o.weights.push_back(1.0 - rng.uniform());
  }
  o.plans.emplace_back();
  for (int k = 0; k <= 10; ++k)
    o.plans[0].push_back(at + Eigen::Vector3d(0.5 * k, 0.25 * (k / 3), 0));
  o.readings.push_back({at + Eigen::Vector3d(0.1, -0.1, 0), at});
  o.step = 123;
  o.reward = -12.3;
  o.planner = "rop";
  o.outcome = "running";
  return o;
}

// `translucent`: the particles as the renderer drew them before 2026-12-17 (alpha 0.55, so
// depth-sorted and blended), for a side-by-side figure in one run. `inset`: with the map of the
// whole world in the corner, as a follow camera's recording draws it (RecordOptions::
// inset_share 0.3), for the worlds whose camera follows a robot (follows()).
void frame(benchmark::State& state, const std::string& path, bool overlays,
           bool translucent = false, bool inset = false) {
  Loaded l = load(path);
  OffscreenRenderer r(l.m, 640, 480);
  std::optional<InsetMap> map;
  if (inset)
    map = make_inset_map(r, l.m, l.d.get(), tracked_body(l.m), int(0.3 * 640), int(0.3 * 480));
  mjvCamera cam = make_camera(l.m, l.d.get(), l.camera, 640.0 / 480.0);
  const OverlayData o = overlay_near_robot(l.m, l.d.get());
  OverlayStyle style;
  style.scale = overlay_scale(l.m, l.d.get());
  if (translucent) style.particle_alpha = 0.55f;
  Image img;
  // Warm up: llvmpipe compiles a shader variant the first time each GL state is drawn (tens
  // of milliseconds each); a recording pays that once per episode, not per frame.
  const InsetMap* corner = map ? &*map : nullptr;
  for (int i = 0; i < 3; ++i)
    render_frame(r, l.m, l.d.get(), cam, overlays ? &o : nullptr, style, img, corner);
  for (auto _ : state) {
    render_frame(r, l.m, l.d.get(), cam, overlays ? &o : nullptr, style, img, corner);
    benchmark::DoNotOptimize(img.rgb.data());
  }
  state.counters["fps"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

// Whether the world's automatic camera follows a robot (so its recordings carry the inset map).
bool follows(const std::string& path) {
  const Loaded l = load(path);
  return l.camera == CameraPreset::Follow && tracked_body(l.m) >= 0;
}

// Discards frames: measures rendering, not encoding.
class NullSink final : public FrameSink {
 public:
  void write(const Image&) override { ++n_; }
  void finish() override {}
  int frames() const override { return n_; }
  std::string describe() const override { return "null"; }

 private:
  int n_ = 0;
};

// One simulated second of physics with the recorder attached (30 frames), against the same
// second without it: the difference is what recording adds per simulated second.
void record_second(benchmark::State& state, const std::string& path, bool record) {
  Loaded l = load(path);
  RecordOptions opt;
  opt.camera = l.camera;
  const OverlayData o = overlay_near_robot(l.m, l.d.get());
  Recorder rec(l.m, l.d.get(), opt, std::make_unique<NullSink>(), l.d->time);
  const int substeps = int(std::lround(1.0 / l.m->opt.timestep));
  for (auto _ : state) {
    for (int i = 0; i < substeps; ++i) {
      mj_step(l.m, l.d.get());
      if (record) rec.on_substep(l.m, l.d.get(), o);
    }
  }
  rec.finish();  // frames are drawn on the recorder's thread: wait for the last
  state.counters["frames/s_sim"] = double(rec.frames()) / double(state.iterations());
}

}  // namespace
}  // namespace ropras3::bench

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  std::vector<std::string> worlds;
  for (const auto& e :
       fs::directory_iterator(fs::path(ropras3::sim::world::source_tree()) / "worlds"))
    if (e.path().extension() == ".xml") worlds.push_back(e.path().string());
  std::sort(worlds.begin(), worlds.end());
  for (const std::string& w : worlds) {
    const std::string name = fs::path(w).stem().string();
    benchmark::RegisterBenchmark(("frame/" + name + "/overlays").c_str(),
                                 [w](benchmark::State& s) { ropras3::bench::frame(s, w, true); })
        ->Unit(benchmark::kMillisecond)
        ->MinTime(2.0)
        ->UseRealTime();
    benchmark::RegisterBenchmark(
        ("frame/" + name + "/overlays_translucent").c_str(),
        [w](benchmark::State& s) { ropras3::bench::frame(s, w, true, true); })
        ->Unit(benchmark::kMillisecond)
        ->MinTime(2.0)
        ->UseRealTime();
    if (ropras3::bench::follows(w))
      benchmark::RegisterBenchmark(
          ("frame/" + name + "/overlays_inset").c_str(),
          [w](benchmark::State& s) { ropras3::bench::frame(s, w, true, false, true); })
          ->Unit(benchmark::kMillisecond)
          ->MinTime(2.0)
          ->UseRealTime();
    benchmark::RegisterBenchmark(("frame/" + name + "/bare").c_str(),
                                 [w](benchmark::State& s) { ropras3::bench::frame(s, w, false); })
        ->Unit(benchmark::kMillisecond)
        ->MinTime(2.0)
        ->UseRealTime();
    benchmark::RegisterBenchmark(
        ("sim_second/" + name + "/recorded").c_str(),
        [w](benchmark::State& s) { ropras3::bench::record_second(s, w, true); })
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1)
        ->UseRealTime();
    benchmark::RegisterBenchmark(
        ("sim_second/" + name + "/physics_only").c_str(),
        [w](benchmark::State& s) { ropras3::bench::record_second(s, w, false); })
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1)
        ->UseRealTime();
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
