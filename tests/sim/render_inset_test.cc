// The inset map: the whole world from above in the corner of a follow camera's frames, with the
// robot, its plan and its belief painted where they are.
#include <gtest/gtest.h>

#include <cstdlib>
#include <utility>

#include "render_test_util.h"
#include "sim/render/inset_map.h"
#include "sim/render/recorder.h"

namespace ropras3::sim::render {
namespace {

using testing::chroma;
using testing::chroma_at;
using testing::DataPtr;
using testing::load_inline;
using testing::MemorySink;

// A 10 × 6 m floor, a green goal pad in the north east, a blue block in the south west, the
// robot (red) in the north west.
constexpr char kWorld[] = R"(
<mujoco>
  <custom><text name="scenario" data="navigation"/></custom>
  <worldbody>
    <light pos="0 0 10" dir="0 0 -1" directional="true"/>
    <geom type="plane" pos="5 3 0" size="5 3 0.1" rgba="0.5 0.5 0.5 1"/>
    <geom type="box" pos="1.5 1.5 0.4" size="0.6 0.6 0.4" rgba="0 0 1 1"/>
    <site name="goal0" type="box" pos="8.5 4.5 0.05" size="0.6 0.6 0.05" rgba="0 1 0 1"/>
    <body name="robot" pos="2 4.5 0.3">
      <joint name="robot_x" type="slide" axis="1 0 0" damping="5"/>
      <joint name="robot_y" type="slide" axis="0 1 0" damping="5"/>
      <geom type="box" size="0.4 0.4 0.3" rgba="1 0 0 1"/>
    </body>
  </worldbody>
  <actuator>
    <position name="robot_x" joint="robot_x" kp="80"/>
    <position name="robot_y" joint="robot_y" kp="80"/>
  </actuator>
</mujoco>)";

TEST(InsetMap, ShowsTheWorldFromAboveWithoutTheRobot) {
  auto m = load_inline(kWorld);
  DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  OffscreenRenderer renderer(m.get(), 320, 240);
  const int robot = mj_name2id(m.get(), mjOBJ_BODY, "robot");
  const InsetMap inset = make_inset_map(renderer, m.get(), d.get(), robot, 120, 90);

  // As large as allowed, in the world's proportions (10 × 6 m).
  EXPECT_LE(inset.map.width, 120);
  EXPECT_LE(inset.map.height, 90);
  EXPECT_GE(inset.map.width, 115);
  EXPECT_NEAR(double(inset.map.width) / inset.map.height, 10.0 / 6.0, 0.1);
  // North is up, east to the right.
  const Eigen::Vector2d sw = inset.pixel({0, 0, 0.3}), ne = inset.pixel({10, 6, 0.3});
  EXPECT_NEAR(sw.x(), 0, 3);
  EXPECT_NEAR(sw.y(), inset.map.height, 3);
  EXPECT_NEAR(ne.x(), inset.map.width, 3);
  EXPECT_NEAR(ne.y(), 0, 3);

  const auto chroma_of_world = [&](double x, double y, double z) {
    const Eigen::Vector2d p = inset.pixel({x, y, z});
    return chroma_at(inset.map, int(p.x()), int(p.y()));
  };
  EXPECT_GT(chroma_of_world(8.5, 4.5, 0.05)[1], 0.5) << "goal pad (green)";
  EXPECT_GT(chroma_of_world(1.5, 1.5, 0.8)[2], 0.5) << "block (blue)";
  // The robot (red) is left out: it moves, the map does not. Floor shows where it stands.
  EXPECT_LT((chroma_of_world(2, 4.5, 0.3) - chroma(1, 1, 1)).norm(), 0.05) << "robot hidden";
  if (const char* dump = std::getenv("ROPRAS3_DUMP_INSET")) write_png(inset.map, dump);
}

// A map of known pixels and placement, so where each mark must land is exact.
InsetMap plain_map() {
  InsetMap inset;
  inset.map = testing::blank_image(100, 60, 128);
  inset.to_pixel << 10, 0, 0,  // column = 10 x
      0, -10, 60;              // row = 60 - 10 y: north up
  inset.margin = 6;
  return inset;
}

TEST(DrawInset, PutsTheMapInTheCornerAndMarksWhereThingsAre) {
  const InsetMap inset = plain_map();
  Image frame = testing::blank_image(320, 240);
  OverlayData o;
  o.particles = {{2, 2, 0}, {-5, 2, 0}};  // the second is off the map's west edge
  o.weights = {1.0, 1.0};
  o.plans = {{{5, 3, 0}, {9, 3, 0}}};
  draw_inset(frame, inset, &o, Eigen::Vector3d(7, 1, 0));

  const Eigen::Vector2i at = inset_origin(frame, inset);
  ASSERT_EQ(at, Eigen::Vector2i(320 - 6 - 100, 240 - 6 - 60));
  const auto pixel = [&](int x, int y) {
    const auto* p = frame.at(at.x() + x, at.y() + y);
    return Eigen::Vector3i(p[0], p[1], p[2]);
  };
  EXPECT_EQ(pixel(-1, -1), Eigen::Vector3i(235, 235, 235)) << "border";
  EXPECT_EQ(pixel(100, 60), Eigen::Vector3i(235, 235, 235)) << "border";
  EXPECT_EQ(pixel(95, 5), Eigen::Vector3i(128, 128, 128)) << "the map's own pixels";
  float rgba[4];
  weight_color(1.0, rgba);
  const Eigen::Vector3i heavy(std::lround(255 * rgba[0]), std::lround(255 * rgba[1]),
                              std::lround(255 * rgba[2]));
  EXPECT_EQ(pixel(20, 40), heavy) << "particle at (2, 2)";
  EXPECT_EQ(pixel(60, 30), Eigen::Vector3i(0, 217, 242)) << "plan from (5, 3) to (9, 3)";
  EXPECT_EQ(pixel(85, 30), Eigen::Vector3i(0, 217, 242)) << "plan from (5, 3) to (9, 3)";
  EXPECT_EQ(pixel(70, 50), Eigen::Vector3i(255, 128, 13)) << "robot at (7, 1)";
  EXPECT_EQ(pixel(72, 50), Eigen::Vector3i(20, 20, 25)) << "the robot's dark ring";
  // Nothing outside the map and its border is touched: not by the particle off the map, nor
  // anywhere else.
  std::size_t changed_outside = 0;
  for (int y = 0; y < frame.height; ++y)
    for (int x = 0; x < frame.width; ++x) {
      const bool inside =
          x >= at.x() - 1 && x <= at.x() + 100 && y >= at.y() - 1 && y <= at.y() + 60;
      const auto* p = frame.at(x, y);
      if (!inside && (p[0] | p[1] | p[2])) ++changed_outside;
    }
  EXPECT_EQ(changed_outside, 0u);
}

TEST(DrawInset, LeavesAFrameTooSmallForTheMapAlone) {
  const InsetMap inset = plain_map();
  Image frame = testing::blank_image(80, 60, 7);
  const Image before = frame;
  draw_inset(frame, inset, nullptr, Eigen::Vector3d(1, 1, 0));
  EXPECT_TRUE(frame.rgb == before.rgb);
}

// Records 0.4 s of the robot driving east with a belief around it; returns the frames.
std::vector<Image> record(const mjModel* m, RecordOptions o) {
  DataPtr d(mj_makeData(m));
  o.width = 240;
  o.height = 180;
  o.fps = 10;
  auto sink = std::make_unique<MemorySink>();
  MemorySink* frames = sink.get();
  Recorder rec(m, d.get(), o, std::move(sink));
  OverlayData overlay;
  for (int i = 0; i < 20; ++i) overlay.particles.emplace_back(2 + 0.1 * i, 4.3, 0.3);
  overlay.plans = {{{2, 4.5, 0.3}, {6, 4.5, 0.3}}};
  overlay.step = 0;
  overlay.outcome = "running";
  d->ctrl[0] = 4;  // position actuator: east of the start
  for (int k = 0; k < 200; ++k) {
    mj_step(m, d.get());
    rec.on_substep(m, d.get(), overlay);
  }
  rec.finish();
  return frames->images;
}

// The same recording under `camera`, with the inset map and with it switched off.
std::pair<std::vector<Image>, std::vector<Image>> record_with_and_without(const mjModel* m,
                                                                          CameraPreset camera) {
  RecordOptions with;
  with.camera = camera;
  RecordOptions without = with;
  without.inset_share = 0;
  return {record(m, with), record(m, without)};
}

TEST(Recorder, DrawsTheInsetMapOnlyUnderAFollowCamera) {
  auto m = load_inline(kWorld);
  const auto [with, without] = record_with_and_without(m.get(), CameraPreset::Follow);
  ASSERT_EQ(with.size(), without.size());
  ASSERT_GE(with.size(), 3u);
  // The corner holds the map (its light border at least); the rest of the frame is as without.
  const int w = 240, h = 180;
  for (std::size_t f = 0; f < with.size(); ++f) {
    std::size_t corner_diff = 0, elsewhere_diff = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const bool corner = x >= w - 6 - 73 && y >= h - 6 - 55;  // 0.3 × 240 by 0.3 × 180 at most
        const bool same = std::equal(with[f].at(x, y), with[f].at(x, y) + 3, without[f].at(x, y));
        if (!same) ++(corner ? corner_diff : elsewhere_diff);
      }
    EXPECT_GT(corner_diff, 1000u) << "frame " << f;
    EXPECT_EQ(elsewhere_diff, 0u) << "frame " << f;
  }
  // The robot's mark moves east across the map as the robot does.
  EXPECT_FALSE(with.front().rgb == with.back().rgb);

  // A view from above already is a map: no inset there.
  const auto [top_with, top_without] = record_with_and_without(m.get(), CameraPreset::TopDown);
  ASSERT_EQ(top_with.size(), top_without.size());
  for (std::size_t f = 0; f < top_with.size(); ++f)
    EXPECT_TRUE(top_with[f].rgb == top_without[f].rgb) << "frame " << f;
}

}  // namespace
}  // namespace ropras3::sim::render
