// Replaying an episode's trace gives the same frames as recording it live, and the trace
// survives its JSON file.
#include <gtest/gtest.h>

#include <filesystem>

#include "render_test_util.h"
#include "sim/render/recorder.h"
#include "sim/render/trace.h"

namespace ropras3::sim::render {
namespace {

using testing::DataPtr;
using testing::load_inline;
using testing::MemorySink;

constexpr char kWorld[] = R"(
<mujoco>
  <option timestep="0.002"/>
  <custom><text name="scenario" data="navigation"/></custom>
  <worldbody>
    <light pos="0 0 10" dir="0 0 -1" directional="true"/>
    <geom type="plane" pos="4 4 0" size="4 4 0.1" rgba="0.5 0.5 0.5 1"/>
    <geom type="box" pos="5 5 0.5" size="0.5 0.5 0.5" rgba="0.2 0.2 0.8 1"/>
    <site name="goal0" type="sphere" pos="7 7 0.5" size="0.5" rgba="0 1 0 0.7"/>
    <body name="robot" pos="0 0 0.25">
      <joint name="robot_x" type="slide" axis="1 0 0" damping="5"/>
      <joint name="robot_y" type="slide" axis="0 1 0" damping="5"/>
      <joint name="robot_z" type="slide" axis="0 0 1" damping="5"/>
      <geom type="box" size="0.2 0.2 0.2" rgba="1 0.5 0 1"/>
    </body>
    <body name="target" mocap="true" pos="6 2 0.5">
      <geom type="sphere" size="0.2" rgba="1 0 1 1" contype="0" conaffinity="0"/>
    </body>
  </worldbody>
  <actuator>
    <position name="robot_x" joint="robot_x" kp="80"/>
    <position name="robot_y" joint="robot_y" kp="80"/>
    <position name="robot_z" joint="robot_z" kp="80"/>
  </actuator>
</mujoco>)";

// A short episode: three primitive steps, a belief and a plan that change each step, the
// mocap target moving, and the follow camera (Random3D's preset) tracking the robot.
void run_episode(const mjModel* m, mjData* d, Recorder& rec) {
  for (int step = 0; step < 3; ++step) {
    OverlayData o;
    for (int i = 0; i < 40; ++i) {
      o.particles.emplace_back(1 + 0.1 * i + step, 1 + 0.05 * i, 0.25);
      o.weights.push_back(1.0 / (1 + i) + step);
    }
    o.plans = {{{double(step), double(step), 0.25}, {step + 1.0, double(step), 0.25}}};
    o.readings.push_back({{step + 0.9, step + 0.1, 0.25}, Eigen::Vector3d(step, step, 0.25)});
    o.target_belief = Eigen::Vector3d(6, 2 + 0.3 * step, 0.5);
    o.target_spread = Eigen::Vector3d(0.4, 0.3, 0.2);
    o.step = step;
    o.reward = -0.1 * step;
    o.planner = "rop";
    o.outcome = "running";
    d->ctrl[0] = step + 1;
    d->ctrl[1] = 0.5 * step;
    d->mocap_pos[1] = 2 + 0.2 * step;
    for (int k = 0; k < 100; ++k) {  // 0.2 s of physics per primitive step
      mj_step(m, d);
      rec.on_substep(m, d, o);
    }
  }
}

TEST(Replay, GivesTheSameFramesAsLiveRecording) {
  auto m = load_inline(kWorld);
  DataPtr d(mj_makeData(m.get()));
  RecordOptions o;
  o.width = 160;
  o.height = 120;
  o.fps = 25;
  o.world = "inline.xml";
  const auto path = std::filesystem::temp_directory_path() /
                    ("ropras3-trace-" + std::to_string(::getpid()) + ".json");
  o.trace = path.string();
  auto live_sink = std::make_unique<MemorySink>();
  MemorySink* live = live_sink.get();
  Recorder rec(m.get(), d.get(), o, std::move(live_sink));
  run_episode(m.get(), d.get(), rec);
  rec.finish();
  EXPECT_TRUE(live->finished);
  ASSERT_EQ(live->frames(), 16);  // t = 0, 0.04, …, 0.6 at 25 fps
  // Overlays change per step, frames many times per step: one stored overlay per step.
  EXPECT_EQ(rec.trace().overlays.size(), 3u);

  const EpisodeTrace trace = load_trace(path.string());
  std::filesystem::remove(path);
  EXPECT_EQ(trace.world, "inline.xml");
  ASSERT_EQ(trace.frames.size(), 16u);
  MemorySink again;
  EXPECT_EQ(replay(m.get(), trace, o, again), 16);
  ASSERT_EQ(again.frames(), 16);
  for (int i = 0; i < 16; ++i) {
    ASSERT_EQ(again.images[i].rgb.size(), live->images[i].rgb.size());
    EXPECT_TRUE(again.images[i].rgb == live->images[i].rgb) << "frame " << i << " differs";
  }
  // The robot moved, so the frames are not all alike (the test would be vacuous otherwise).
  EXPECT_FALSE(live->images.front().rgb == live->images.back().rgb);
}

// The episode's last frame (its outcome) stays on screen for hold_seconds, in the video and in
// the trace alike.
TEST(Replay, HoldsTheOutcomeOnScreen) {
  auto m = load_inline(kWorld);
  DataPtr d(mj_makeData(m.get()));
  RecordOptions o;
  o.width = 96;
  o.height = 72;
  o.fps = 25;
  o.hold_seconds = 2.0;
  auto live_sink = std::make_unique<MemorySink>();
  MemorySink* live = live_sink.get();
  Recorder rec(m.get(), d.get(), o, std::move(live_sink));
  run_episode(m.get(), d.get(), rec);
  OverlayData end;
  end.step = 3;
  end.outcome = "goal";
  rec.capture(m.get(), d.get(), end);
  rec.hold();
  rec.finish();
  ASSERT_EQ(live->frames(), 16 + 1 + 50);
  for (int i = 17; i < 67; ++i)
    EXPECT_TRUE(live->images[i].rgb == live->images[16].rgb) << "frame " << i;
  EXPECT_FALSE(live->images[15].rgb == live->images[16].rgb) << "the outcome frame is new";
  MemorySink again;
  EXPECT_EQ(replay(m.get(), rec.trace(), o, again), 67);
  EXPECT_TRUE(again.images.back().rgb == live->images.back().rgb);
}

TEST(Replay, RefusesATraceOfAnotherWorld) {
  auto m = load_inline(kWorld);
  EpisodeTrace t;
  t.initial.qpos = {0, 0};  // the world has 3 joints
  t.frames.push_back(t.initial);
  MemorySink sink;
  RecordOptions o;
  o.width = 32;
  o.height = 32;
  EXPECT_THROW(replay(m.get(), t, o, sink), std::invalid_argument);
}

TEST(Trace, RejectsFilesThatAreNotTraces) {
  EXPECT_THROW(trace_from_json(nlohmann::json{{"format", "other"}}), std::runtime_error);
  nlohmann::json j = {{"format", "ropras3-trace-1"}, {"world", "w.xml"}, {"fps", 30}};
  try {
    trace_from_json(j);
    FAIL() << "expected a throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("initial"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ropras3::sim::render
