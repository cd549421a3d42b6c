// Overlays land in the frame where their world positions project, coloured as documented,
// and leave the rest of the frame alone.
#include <gtest/gtest.h>

#include "render_test_util.h"
#include "sim/render/camera.h"
#include "sim/render/overlay.h"
#include "sim/render/recorder.h"

namespace ropras3::sim::render {
namespace {

using testing::chroma_at;
using testing::DataPtr;
using testing::load_inline;
using testing::window_diff;

constexpr char kWorld[] = R"(
<mujoco>
  <custom><text name="scenario" data="lightdark"/></custom>
  <worldbody>
    <light pos="4 4 10" dir="0 0 -1" directional="true"/>
    <geom type="plane" pos="4 4 0" size="4 4 0.1" rgba="0.6 0.6 0.6 1"/>
    <body name="robot" pos="0 0 0.25">
      <joint name="robot_x" type="slide" axis="1 0 0"/>
      <joint name="robot_y" type="slide" axis="0 1 0"/>
      <geom type="box" size="0.2 0.2 0.2" rgba="1 0.55 0 1"/>
    </body>
  </worldbody>
</mujoco>)";

// An empty scene of the test world with room for `max_geoms` decor geoms, freed on scope exit.
struct DecorScene {
  testing::ModelPtr m = load_inline(kWorld);
  mjvScene scn;
  explicit DecorScene(int max_geoms) {
    mjv_defaultScene(&scn);
    mjv_makeScene(m.get(), &scn, max_geoms);
  }
  ~DecorScene() { mjv_freeScene(&scn); }
  DecorScene(const DecorScene&) = delete;
  DecorScene& operator=(const DecorScene&) = delete;
};

struct OverlayFrame : ::testing::Test {
  testing::ModelPtr m = load_inline(kWorld);
  DataPtr d{mj_makeData(m.get())};
  static constexpr int w = 320, h = 240;
  OffscreenRenderer r{m.get(), w, h};
  mjvCamera cam;
  OverlayStyle style;
  void SetUp() override {
    d->qpos[0] = 6;
    d->qpos[1] = 6;
    mj_forward(m.get(), d.get());
    cam = make_camera(m.get(), d.get(), CameraPreset::TopDown, double(w) / h);
    style.scale = 3;  // big enough markers to hit with a pixel test at 320x240
  }
  Image frame(const OverlayData* o) {
    Image img;
    render_frame(r, m.get(), d.get(), cam, o, style, img);
    return img;
  }
  // Frames with an overlay have the status band on top: the world is drawn below it.
  Eigen::Vector2d px(const Eigen::Vector3d& p) { return *r.pixel(p, true); }
};

TEST_F(OverlayFrame, ParticlesChangeThePixelsWhereTheyAreAndOnlyThere) {
  const OverlayData none;
  const Image plain = frame(&none);
  OverlayData o;
  o.particles = {{2, 2, 0.25}, {2, 5, 0.25}};
  o.weights = {1.0, 0.0};  // heaviest red, lightest blue
  const Image with = frame(&o);
  const Eigen::Vector2d heavy = px(o.particles[0]), light = px(o.particles[1]);
  EXPECT_GT(window_diff(plain, with, int(heavy.x()), int(heavy.y()), 1), 30);
  EXPECT_GT(window_diff(plain, with, int(light.x()), int(light.y()), 1), 30);
  const Eigen::Vector3d hot = chroma_at(with, int(heavy.x()), int(heavy.y()));
  const Eigen::Vector3d cold = chroma_at(with, int(light.x()), int(light.y()));
  EXPECT_GT(hot[0], hot[2]) << "a heavy particle is red: " << hot.transpose();
  EXPECT_GT(cold[2], cold[0]) << "a light particle is blue: " << cold.transpose();
  // Far from both (and from the robot) the floor is as it was.
  const Eigen::Vector2d empty = px({6, 2, 0});
  EXPECT_LT(window_diff(plain, with, int(empty.x()), int(empty.y()), 3), 1.0);
}

TEST_F(OverlayFrame, PlanReadingAndTargetBeliefAreDrawn) {
  const OverlayData none;
  const Image plain = frame(&none);
  OverlayData o;
  // Two robots' plans, each from its own position.
  o.plans = {{{1, 1, 0.3}, {1, 4, 0.3}, {4, 4, 0.3}}, {{7, 1, 0.3}, {7, 3, 0.3}}};
  o.readings.push_back({{3, 1.5, 0.3}, Eigen::Vector3d(6, 6, 0.3)});
  o.target_belief = Eigen::Vector3d(5, 3, 0.3);
  o.target_spread = Eigen::Vector3d::Constant(0.5);
  const Image with = frame(&o);
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(1, 2.5, 0.3), Eigen::Vector3d(2.5, 4, 0.3), Eigen::Vector3d(7, 2, 0.3),
        Eigen::Vector3d(3, 1.5, 0.3), Eigen::Vector3d(5, 3, 0.3)}) {
    const Eigen::Vector2d q = px(p);
    EXPECT_GT(window_diff(plain, with, int(q.x()), int(q.y()), 0), 30) << p.transpose();
  }
  const Eigen::Vector2d seg = px({1, 2.5, 0.3});
  const Eigen::Vector3d c = chroma_at(with, int(seg.x()), int(seg.y()));
  EXPECT_LT(c[0], 0.2) << "the plan is cyan: " << c.transpose();
}

// The status line sits in a band above the world: it changes the band's pixels and no others.
TEST_F(OverlayFrame, StatusLineCoversNoneOfTheWorld) {
  OverlayData empty;
  const Image plain = frame(&empty);
  OverlayData o;
  o.step = 123;
  o.reward = -12.5;
  o.planner = "rop";
  o.outcome = "running";
  o.note = "a long note to reach across the frame";
  const Image with = frame(&o);
  const int band = r.status_bar_height();
  ASSERT_GT(band, 8);
  double in_band = 0;
  for (int x = 0; x < w; ++x)
    for (int y = 0; y < band; ++y) in_band += window_diff(plain, with, x, y, 0);
  EXPECT_GT(in_band, 1000);
  for (int y = band; y < h; ++y)
    for (int x = 0; x < w; ++x)
      ASSERT_EQ(window_diff(plain, with, x, y, 0), 0) << "pixel " << x << "," << y;
}

TEST_F(OverlayFrame, StatusLineIsDrawnAtTheTopLeft) {
  OverlayData empty;
  const Image plain = frame(&empty);
  OverlayData o;
  o.step = 7;
  o.reward = -0.7;
  o.planner = "rop";
  o.outcome = "running";
  EXPECT_EQ(status_line(o), "step 7   reward -0.7   rop   running");
  const Image with = frame(&o);
  double changed = 0;
  for (int x = 0; x < 100; x += 2) changed += window_diff(plain, with, x, 10, 0);
  EXPECT_GT(changed, 100);
}

TEST(Overlay, StopsWhenTheSceneIsFull) {
  DecorScene decor(10);
  mjvScene& scn = decor.scn;
  OverlayData o;
  o.particles.assign(50, Eigen::Vector3d::Zero());
  EXPECT_EQ(add_overlay(scn, o), 10);
  EXPECT_EQ(scn.ngeom, 10);
}

TEST(Overlay, DrawsTheHeaviestParticlesWhenCapped) {
  DecorScene decor(100);
  mjvScene& scn = decor.scn;
  OverlayData o;
  for (int i = 0; i < 10; ++i) {
    o.particles.emplace_back(i, 0, 0);
    o.weights.push_back(i == 3 || i == 8 ? 5.0 : 1.0);
  }
  OverlayStyle style;
  style.max_particles = 2;
  ASSERT_EQ(add_overlay(scn, o, style), 2);
  EXPECT_FLOAT_EQ(scn.geoms[0].pos[0], 3);
  EXPECT_FLOAT_EQ(scn.geoms[1].pos[0], 8);
}

// The target belief's glyph is an ellipsoid with the spread as half-axes, and is left out (the
// particles show the belief) when it would cover more than style.max_glyph.
TEST(Overlay, TargetGlyphIsSizedByTheBeliefAndNeverHidesTheMap) {
  DecorScene decor(100);
  mjvScene& scn = decor.scn;
  OverlayData o;
  o.target_belief = Eigen::Vector3d(5, 3, 1);
  o.target_spread = Eigen::Vector3d(0.6, 0.9, 0.3);
  OverlayStyle style;
  style.max_glyph = 1.0;
  ASSERT_EQ(add_overlay(scn, o, style), 2);  // the ellipsoid and the centre
  EXPECT_EQ(scn.geoms[0].type, mjGEOM_ELLIPSOID);
  EXPECT_FLOAT_EQ(scn.geoms[0].size[0], 0.6f);
  EXPECT_FLOAT_EQ(scn.geoms[0].size[1], 0.9f);
  EXPECT_FLOAT_EQ(scn.geoms[0].size[2], 0.3f);
  scn.ngeom = 0;
  o.target_spread = Eigen::Vector3d(13, 12, 3);  // spread over the whole arena
  ASSERT_EQ(add_overlay(scn, o, style), 1);      // the centre alone
  EXPECT_LT(scn.geoms[0].size[0], 0.5f);
}

// With robot_halo set, each robot (the first point of its plan) gets a sphere of that radius
// times the scale and a line down to the floor; without it, neither.
TEST(Overlay, RobotHaloMarksEachRobotWithALineToTheFloor) {
  DecorScene decor(100);
  mjvScene& scn = decor.scn;
  OverlayData o;
  o.plans = {{{1, 1, 2}}, {{5, 6, 3}}};  // two robots at their places, no moves left
  OverlayStyle style;
  style.scale = 2;
  EXPECT_EQ(add_overlay(scn, o, style), 0);
  scn.ngeom = 0;
  style.robot_halo = 0.25;
  ASSERT_EQ(add_overlay(scn, o, style), 4);
  for (int r = 0; r < 2; ++r) {
    const mjvGeom& sphere = scn.geoms[2 * r];
    const mjvGeom& line = scn.geoms[2 * r + 1];
    EXPECT_EQ(sphere.type, mjGEOM_SPHERE);
    EXPECT_FLOAT_EQ(sphere.size[0], 0.5f);
    EXPECT_FLOAT_EQ(sphere.pos[0], float(o.plans[r][0].x()));
    EXPECT_FLOAT_EQ(sphere.pos[1], float(o.plans[r][0].y()));
    EXPECT_FLOAT_EQ(sphere.pos[2], float(o.plans[r][0].z()));
    EXPECT_EQ(line.type, mjGEOM_CAPSULE);
    // A vertical connector centred halfway down, half as long as the robot is high.
    EXPECT_FLOAT_EQ(line.pos[0], float(o.plans[r][0].x()));
    EXPECT_FLOAT_EQ(line.pos[2], float(o.plans[r][0].z() / 2));
    EXPECT_FLOAT_EQ(line.size[2], float(o.plans[r][0].z() / 2));
  }
}

// Opaque particles go to the renderer's one-call batch, translucent ones stay scene geoms.
TEST(Overlay, OpaqueParticlesAreBatchedTranslucentOnesAreGeoms) {
  DecorScene decor(100);
  mjvScene& scn = decor.scn;
  OverlayData o;
  for (int i = 0; i < 5; ++i) o.particles.emplace_back(i, 1, 0.5);
  std::vector<BoxMarker> batch;
  OverlayStyle style;
  EXPECT_EQ(add_overlay(scn, o, style, &batch), 5);
  EXPECT_EQ(scn.ngeom, 0);
  ASSERT_EQ(batch.size(), 5u);
  EXPECT_FLOAT_EQ(batch[3].pos[0], 3);
  EXPECT_FLOAT_EQ(batch[3].half, float(style.particle_radius));
  batch.clear();
  style.particle_alpha = 0.5f;
  EXPECT_EQ(add_overlay(scn, o, style, &batch), 5);
  EXPECT_EQ(scn.ngeom, 5);
  EXPECT_TRUE(batch.empty());
}

// `fast` draws no skybox: where nothing is, the frame shows the sky gradient, not black.
TEST_F(OverlayFrame, FastQualityShowsASkyWhereNothingIsDrawn) {
  mjvCamera up = cam;
  up.elevation = 30;  // looking up, away from the floor
  Image img;
  render_frame(r, m.get(), d.get(), up, nullptr, style, img);
  const std::uint8_t* px = img.at(w / 2, h / 4);
  EXPECT_GT(px[2], 150);
  EXPECT_GT(px[2], px[0]);  // bluish
}

// Batched particles are depth-tested against the world: one under the floor is hidden.
TEST_F(OverlayFrame, BatchedParticlesBelowTheFloorAreHidden) {
  OverlayData empty;
  const Image plain = frame(&empty);
  OverlayData o;
  o.particles.emplace_back(2, 2, -1.0);
  const Image with = frame(&o);
  const Eigen::Vector2d p = px({2, 2, -1.0});
  EXPECT_EQ(window_diff(plain, with, int(p.x()), int(p.y()), 2), 0);
}

// Particle boxes are drawn by the faces the eye sees only: one from straight above, three from
// above a corner, none from inside.
TEST(Overlay, MarkersDrawOnlyTheFacesTheEyeSees) {
  const BoxMarker b{{1, 2, 3}, 0.5f, {1, 0, 0, 1}};
  const float above[3] = {1, 2, 10};
  EXPECT_EQ(visible_faces(b, above), 0b000001u);  // +z
  const float below_corner[3] = {-4, 9, -2};
  EXPECT_EQ(visible_faces(b, below_corner), 0b011010u);  // -z, -x, +y
  const float inside[3] = {1, 2.2f, 3.4f};
  EXPECT_EQ(visible_faces(b, inside), 0u);
}

TEST(Overlay, WeightColourRunsFromBlueToRed) {
  float lo[4], hi[4];
  weight_color(0, lo);
  weight_color(1, hi);
  EXPECT_GT(lo[2], lo[0]);
  EXPECT_GT(hi[0], hi[2]);
}

}  // namespace
}  // namespace ropras3::sim::render
