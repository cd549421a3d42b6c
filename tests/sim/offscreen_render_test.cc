// The off-screen renderer draws what MuJoCo says is there: a red box seen from straight
// above lands in the middle of the frame, the grey floor around it.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <array>
#include <cstring>
#include <memory>

#include "sim/render/offscreen.h"
#include "sim/world/mujoco_errors.h"

namespace ropras3::sim::render {
namespace {

constexpr char kScene[] = R"(
<mujoco>
  <worldbody>
    <light pos="0 0 10" dir="0 0 -1" directional="true"/>
    <geom type="plane" size="5 5 0.1" rgba="0.5 0.5 0.5 1"/>
    <body name="box" pos="0 0 1">
      <freejoint/>
      <geom type="box" size="0.5 0.5 0.5" rgba="1 0 0 1"/>
    </body>
    <camera name="top" pos="0 0 8" xyaxes="1 0 0 0 1 0"/>
  </worldbody>
</mujoco>)";

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};

TEST(OffscreenRender, RedBoxProjectsToFrameCentre) {
  world::install_mujoco_handlers();
  std::array<char, 512> err{};
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  ASSERT_EQ(mj_makeEmptyFileVFS(&vfs, "scene.xml", sizeof(kScene)), 0);
  std::memcpy(vfs.filedata[vfs.nfile - 1], kScene, sizeof(kScene));
  std::unique_ptr<mjModel, ModelDeleter> m(
      mj_loadXML("scene.xml", &vfs, err.data(), int(err.size())));
  mj_deleteVFS(&vfs);
  ASSERT_TRUE(m) << err.data();
  mjData* d = mj_makeData(m.get());
  for (int i = 0; i < 200; ++i) mj_step(m.get(), d);  // the box falls onto the floor
  EXPECT_NEAR(d->qpos[2], 0.5, 0.02);

  OffscreenRenderer renderer(m.get(), 320, 240);
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FIXED;
  cam.fixedcamid = mj_name2id(m.get(), mjOBJ_CAMERA, "top");
  const Image img = renderer.render(m.get(), d, cam);
  ASSERT_EQ(img.width, 320);
  ASSERT_EQ(img.height, 240);

  const auto* centre = img.at(160, 120);
  // Lighting brightens every channel, so ask for red dominance rather than pure red.
  EXPECT_GT(int(centre[0]), int(centre[1]) + 80) << "box should be red at the centre";
  EXPECT_GT(int(centre[0]), int(centre[2]) + 80);
  // Near the corner the floor is grey: channels roughly equal, not red.
  const auto* corner = img.at(10, 10);
  EXPECT_LT(std::abs(int(corner[0]) - int(corner[1])), 30);
  EXPECT_GT(int(corner[1]), 20);
  mj_deleteData(d);
}

TEST(MujocoHandlers, ErrorsRaiseInsteadOfExiting) {
  world::install_mujoco_handlers();
  EXPECT_THROW(mju_error("boom"), world::MujocoError);
  EXPECT_THROW(mju_warning("careful"), world::MujocoError);
}

}  // namespace
}  // namespace ropras3::sim::render
