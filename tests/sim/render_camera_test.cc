// Camera presets frame the world and project() agrees with what mjr_render draws: objects
// land at the pixels their world positions project to, under every preset.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "render_test_util.h"
#include "sim/render/camera.h"

namespace ropras3::sim::render {
namespace {

using testing::chroma_at;
using testing::DataPtr;
using testing::load_inline;

std::string scene(const std::string& scenario, bool z_joint) {
  return R"(
<mujoco>
  <custom><text name="scenario" data=")" +
         scenario + R"("/></custom>
  <worldbody>
    <light pos="0 0 10" dir="0 0 -1" directional="true"/>
    <geom type="plane" pos="5 3 0" size="5 3 0.1" rgba="0.5 0.5 0.5 1"/>
    <geom type="sphere" pos="1 1 0.4" size="0.4" rgba="0 0 1 1"/>
    <site name="goal0" type="box" pos="8.5 5 0.05" size="0.5 0.5 0.05" rgba="0 1 0 1"/>
    <body name="robot" pos="0 0 0.3">
      <joint name="robot_x" type="slide" axis="1 0 0"/>
      <joint name="robot_y" type="slide" axis="0 1 0"/>
      )" +
         std::string(z_joint ? R"(<joint name="robot_z" type="slide" axis="0 0 1"/>)" : "") + R"(
      <geom type="box" size="0.3 0.3 0.3" rgba="1 0 0 1"/>
    </body>
  </worldbody>
</mujoco>)";
}

TEST(CameraPreset, ParsesNamesAndRejectsOthers) {
  for (CameraPreset p : {CameraPreset::Auto, CameraPreset::TopDown, CameraPreset::Follow,
                         CameraPreset::Wide, CameraPreset::Free})
    EXPECT_EQ(parse_camera_preset(to_string(p)), p);
  try {
    parse_camera_preset("sideways");
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sideways"), std::string::npos);
  }
}

TEST(WorldExtent, CoversFloorAndSitesButNotTheRobot) {
  auto m = load_inline(scene("navigation", false));
  DataPtr d(mj_makeData(m.get()));
  d->qpos[0] = 40;  // a robot far outside must not stretch the view
  mj_forward(m.get(), d.get());
  const Extent e = world_extent(m.get(), d.get());
  EXPECT_NEAR(e.lo.x(), 0, 1e-9);
  EXPECT_NEAR(e.hi.x(), 10, 1e-9);
  EXPECT_NEAR(e.lo.y(), 0, 1e-9);
  EXPECT_NEAR(e.hi.y(), 6, 1e-9);
  EXPECT_NEAR(e.hi.z(), 0.8, 1e-9);
}

class EveryPreset : public ::testing::TestWithParam<CameraPreset> {};

TEST_P(EveryPreset, ObjectsAppearWhereTheyProject) {
  auto m = load_inline(scene("navigation", false));
  DataPtr d(mj_makeData(m.get()));
  d->qpos[0] = 6;
  d->qpos[1] = 2;
  mj_forward(m.get(), d.get());
  const int w = 320, h = 240;
  OffscreenRenderer r(m.get(), w, h);
  mjvCamera cam = make_camera(m.get(), d.get(), GetParam(), double(w) / h);
  const Image img = r.render(m.get(), d.get(), cam);

  struct Expect {
    Eigen::Vector3d at;
    int channel;  // the dominant colour there
  };
  // Top faces of the red robot and blue sphere, and the green goal pad.
  for (const Expect& e :
       {Expect{{6, 2, 0.55}, 0}, Expect{{1, 1, 0.75}, 2}, Expect{{8.5, 5, 0.1}, 1}}) {
    const auto px = project(r.scene(), w, h, e.at);
    ASSERT_TRUE(px) << "behind the camera: " << e.at.transpose();
    const int x = int(px->x()), y = int(px->y());
    const bool in_frame = x >= 0 && x < w && y >= 0 && y < h;
    // The follow view is close to the robot: only the robot must be in it.
    if (GetParam() == CameraPreset::Follow && e.channel != 0 && !in_frame) continue;
    ASSERT_TRUE(x >= 0 && x < w && y >= 0 && y < h)
        << to_string(GetParam()) << ": " << e.at.transpose() << " projects off-frame to " << x
        << "," << y;
    const Eigen::Vector3d c = chroma_at(img, x, y);
    EXPECT_GT(c[e.channel], 0.5) << to_string(GetParam()) << " at " << x << "," << y << " for "
                                 << e.at.transpose() << ": chroma " << c.transpose();
  }
}

INSTANTIATE_TEST_SUITE_P(Presets, EveryPreset,
                         ::testing::Values(CameraPreset::TopDown, CameraPreset::Follow,
                                           CameraPreset::Wide),
                         [](const auto& p) { return std::string(to_string(p.param)); });

TEST(TopDown, WholeFloorFitsInTheFrame) {
  auto m = load_inline(scene("lightdark", false));
  DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  const int w = 320, h = 240;
  OffscreenRenderer r(m.get(), w, h);
  mjvCamera cam = make_camera(m.get(), d.get(), CameraPreset::TopDown, double(w) / h);
  r.update_scene(m.get(), d.get(), cam);
  const auto lo = project(r.scene(), w, h, {0, 0, 0});
  const auto hi = project(r.scene(), w, h, {10, 6, 0});
  ASSERT_TRUE(lo && hi);
  // +x to the right, +y up the image, and the long axis spans most of the width.
  EXPECT_GT(lo->x(), 0);
  EXPECT_LT(hi->x(), w);
  EXPECT_GT(hi->x() - lo->x(), 0.85 * w);
  EXPECT_LT(lo->y(), h);
  EXPECT_GT(hi->y(), 0);
  EXPECT_GT(lo->y(), hi->y());
}

// The wide view (Drone Tag's) frames the whole world as tightly as the frame allows and centres
// it: before, a square arena filled half the frame's width with sky above it.
TEST(Wide, FramesTheWholeWorldTightlyAndCentred) {
  for (const double aspect : {4.0 / 3.0, 16.0 / 9.0}) {
    auto m = load_inline(scene("dronetag", true));
    DataPtr d(mj_makeData(m.get()));
    mj_forward(m.get(), d.get());
    const int h = 240, w = int(std::lround(h * aspect));
    OffscreenRenderer r(m.get(), w, h);
    mjvCamera cam = make_camera(m.get(), d.get(), CameraPreset::Wide, double(w) / h);
    r.update_scene(m.get(), d.get(), cam);
    const Extent e = world_extent(m.get(), d.get());
    Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d corner((k & 1 ? e.hi : e.lo).x(), (k & 2 ? e.hi : e.lo).y(),
                                   (k & 4 ? e.hi : e.lo).z());
      const auto p = project(r.scene(), w, h, corner);
      ASSERT_TRUE(p) << "corner behind the camera: " << corner.transpose();
      lo = lo.cwiseMin(*p);
      hi = hi.cwiseMax(*p);
    }
    SCOPED_TRACE("aspect " + std::to_string(aspect));
    EXPECT_GE(lo.x(), 0);
    EXPECT_GE(lo.y(), 0);
    EXPECT_LE(hi.x(), w);
    EXPECT_LE(hi.y(), h);
    // Tight: the world spans nearly all of the frame's width or of its height.
    EXPECT_GT(std::max((hi.x() - lo.x()) / w, (hi.y() - lo.y()) / h), 0.93);
    // Centred: as much room above it as below, and left as right.
    EXPECT_NEAR(lo.y(), h - hi.y(), 0.03 * h);
    EXPECT_NEAR(lo.x(), w - hi.x(), 0.03 * w);
  }
}

// The wide view looks down steeply enough that the arena's far half is not squeezed: its far
// edge is drawn at least four fifths as wide as its near edge (0.87 at 75 degrees down; at the
// 60 degrees before, 0.77, and the far half's drones and particles were drawn visibly smaller).
TEST(Wide, FarEdgeIsNearlyAsWideAsTheNearEdge) {
  auto m = load_inline(scene("dronetag", true));
  DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  const int w = 320, h = 240;
  OffscreenRenderer r(m.get(), w, h);
  mjvCamera cam = make_camera(m.get(), d.get(), CameraPreset::Wide, double(w) / h);
  r.update_scene(m.get(), d.get(), cam);
  const Extent e = world_extent(m.get(), d.get());
  auto width_at = [&](double y) {
    const auto west = project(r.scene(), w, h, Eigen::Vector3d(e.lo.x(), y, e.lo.z()));
    const auto east = project(r.scene(), w, h, Eigen::Vector3d(e.hi.x(), y, e.lo.z()));
    EXPECT_TRUE(west && east);
    return west && east ? east->x() - west->x() : 0.0;
  };
  const double near = width_at(e.lo.y()), far = width_at(e.hi.y());
  EXPECT_GT(near, 0);
  EXPECT_GE(far / near, 0.8) << "far " << far << " px, near " << near << " px";
}

// The follow camera turns when a block comes between it and the robot, to the clear view
// nearest the one it had, only after kBlockedFrames hidden frames in a row, and never while
// the robot is in sight.
TEST(FollowView, TurnsOnlyWhenTheRobotStaysHidden) {
  // A block hangs where the first view's line of sight from (6, 3) runs, out of the way of the
  // robot's start at (1, 4).
  const double a = 60 * M_PI / 180, e = -65 * M_PI / 180;
  const Eigen::Vector3d to_camera(-std::cos(e) * std::cos(a), -std::cos(e) * std::sin(a),
                                  -std::sin(e));
  const Eigen::Vector3d block = Eigen::Vector3d(6, 3, 0.3) + 2.0 * to_camera;
  std::string xml = scene("navigation", false);
  const std::string geom = "<geom type=\"box\" pos=\"" + std::to_string(block.x()) + " " +
                           std::to_string(block.y()) + " " + std::to_string(block.z()) +
                           "\" size=\"0.5 0.5 0.5\" rgba=\"1 1 1 1\"/>\n    <body name=\"robot\"";
  xml.replace(xml.find("<body name=\"robot\""), std::string("<body name=\"robot\"").size(), geom);
  auto m = load_inline(xml);
  DataPtr d(mj_makeData(m.get()));
  auto place = [&](double x, double y) {
    d->qpos[0] = x;
    d->qpos[1] = y;
    mj_kinematics(m.get(), d.get());
  };
  auto hidden = [&](const mjvCamera& cam) {
    const int body = mj_name2id(m.get(), mjOBJ_BODY, "robot");
    const double ca = cam.azimuth * M_PI / 180, ce = cam.elevation * M_PI / 180;
    const mjtNum dir[3] = {-std::cos(ce) * std::cos(ca), -std::cos(ce) * std::sin(ca),
                           -std::sin(ce)};
    int g = -1;
    const mjtNum hit = mj_ray(m.get(), d.get(), d->xpos + 3 * body, dir, nullptr, 1, body, &g);
    return hit >= 0 && hit <= cam.distance;
  };
  place(1, 4);
  mjvCamera cam = make_camera(m.get(), d.get(), CameraPreset::Follow, 4.0 / 3.0);
  ASSERT_EQ(cam.type, mjCAMERA_TRACKING);
  ASSERT_DOUBLE_EQ(cam.azimuth, 60);
  ASSERT_DOUBLE_EQ(cam.elevation, -65);
  FollowView follow;
  EXPECT_FALSE(follow.update(m.get(), d.get(), cam));  // in sight: left alone

  place(6, 3);
  ASSERT_TRUE(hidden(cam)) << "the block should hide the robot from the first view";
  // Hidden for fewer frames than the threshold, then seen again: no turn, and the count restarts.
  for (int i = 0; i + 1 < FollowView::kBlockedFrames; ++i)
    EXPECT_FALSE(follow.update(m.get(), d.get(), cam));
  place(1, 4);
  EXPECT_FALSE(follow.update(m.get(), d.get(), cam));
  place(6, 3);
  for (int i = 0; i + 1 < FollowView::kBlockedFrames; ++i)
    EXPECT_FALSE(follow.update(m.get(), d.get(), cam));
  EXPECT_DOUBLE_EQ(cam.azimuth, 60);
  EXPECT_DOUBLE_EQ(cam.elevation, -65);

  // The threshold's frame turns it to a clear view one candidate step away (45° round or a
  // change of elevation), which it then keeps.
  EXPECT_TRUE(follow.update(m.get(), d.get(), cam));
  EXPECT_FALSE(hidden(cam)) << cam.azimuth << ", " << cam.elevation;
  const double turn = std::hypot(std::remainder(cam.azimuth - 60, 360.0), cam.elevation + 65);
  EXPECT_GT(turn, 0);
  EXPECT_LE(turn, 45.0 + 1e-9);
  const double az = cam.azimuth, el = cam.elevation;
  for (int i = 0; i < 2 * FollowView::kBlockedFrames; ++i)
    EXPECT_FALSE(follow.update(m.get(), d.get(), cam));
  EXPECT_DOUBLE_EQ(cam.azimuth, az);
  EXPECT_DOUBLE_EQ(cam.elevation, el);

  // A camera that tracks nothing is never turned.
  mjvCamera top = make_camera(m.get(), d.get(), CameraPreset::TopDown, 4.0 / 3.0);
  const mjvCamera before = top;
  for (int i = 0; i < 2 * FollowView::kBlockedFrames; ++i)
    EXPECT_FALSE(follow.update(m.get(), d.get(), top));
  EXPECT_EQ(top.azimuth, before.azimuth);
}

}  // namespace
}  // namespace ropras3::sim::render
