// Every committed world renders with the robot's colour where the robot projects and the
// goal's colour where the goal projects (Drone Tag: the target's), under its own camera
// preset and from straight above.
#include <gtest/gtest.h>

#include <filesystem>
#include <optional>

#include "render_test_util.h"
#include "sim/render/camera.h"
#include "sim/render/offscreen.h"
#include "sim/render/recorder.h"
#include "sim/scenarios/scenario.h"
#include "sim/world/world.h"
#include "sim/world/world_files.h"

namespace ropras3::sim::render {
namespace {

namespace fs = std::filesystem;
using testing::chroma_at;
using testing::chroma_of;
using testing::DataPtr;

std::vector<std::string> committed_worlds() {
  std::vector<std::string> out;
  for (const auto& e :
       fs::directory_iterator(fs::path(ropras3::sim::world::source_tree()) / "worlds"))
    if (e.path().extension() == ".xml") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

// The visible top of a body's first geom, and that geom's colour.
struct Mark {
  Eigen::Vector3d top;
  const float* rgba;
  bool site = false;
  int id = -1;    // the site (site == true) or the body
  int body = -1;  // the body, for robots
};

// Removes a body's geoms, or one site, from the scene, as if they were not there.
void drop_from_scene(mjvScene& scn, const mjModel* m, int type, int id) {
  int k = 0;
  for (int i = 0; i < scn.ngeom; ++i) {
    const mjvGeom& g = scn.geoms[i];
    const bool drop =
        (type == mjOBJ_SITE && g.objtype == mjOBJ_SITE && g.objid == id) ||
        (type == mjOBJ_BODY && g.objtype == mjOBJ_GEOM && m->geom_bodyid[g.objid] == id);
    if (!drop) scn.geoms[k++] = g;
  }
  scn.ngeom = k;
}
std::optional<Mark> body_mark(const mjModel* m, const mjData* d, const char* body) {
  const int b = mj_name2id(m, mjOBJ_BODY, body);
  if (b < 0) return std::nullopt;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != b || m->geom_group[g] > 2) continue;  // groups 0-2 are drawn
    const double up = m->geom_type[g] == mjGEOM_BOX      ? m->geom_size[3 * g + 2]
                      : m->geom_type[g] == mjGEOM_SPHERE ? m->geom_size[3 * g]
                                                         : 0.0;  // meshes: their centre
    const float* rgba =
        m->geom_matid[g] >= 0 ? m->mat_rgba + 4 * m->geom_matid[g] : m->geom_rgba + 4 * g;
    return Mark{Eigen::Vector3d(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1],
                                d->geom_xpos[3 * g + 2] + 0.9 * up),
                rgba, false, b, b};
  }
  return std::nullopt;
}

std::optional<Mark> goal_mark(const mjModel* m, const mjData* d) {
  for (int s = 0; s < m->nsite; ++s) {
    const char* name = mj_id2name(m, mjOBJ_SITE, s);
    if (!name || std::string(name).rfind("goal", 0) != 0) continue;
    const float* rgba =
        m->site_matid[s] >= 0 ? m->mat_rgba + 4 * m->site_matid[s] : m->site_rgba + 4 * s;
    return Mark{
        Eigen::Vector3d(d->site_xpos[3 * s], d->site_xpos[3 * s + 1], d->site_xpos[3 * s + 2]),
        rgba, true, s};
  }
  return body_mark(m, d, "target");
}

class RenderedWorld : public ::testing::TestWithParam<std::string> {};

TEST_P(RenderedWorld, RobotAndGoalShowTheirColoursWhereTheyProject) {
  auto m = testing::load_file(GetParam());
  DataPtr d(mj_makeData(m.get()));
  if (m->nkey > 0) mj_resetDataKeyframe(m.get(), d.get(), 0);  // the robot at its spawn
  mj_forward(m.get(), d.get());
  const auto robot = body_mark(m.get(), d.get(), "robot") ? body_mark(m.get(), d.get(), "robot")
                                                          : body_mark(m.get(), d.get(), "drone0");
  const auto goal = goal_mark(m.get(), d.get());
  ASSERT_TRUE(robot) << GetParam() << " has no robot or drone0 body";
  ASSERT_TRUE(goal) << GetParam() << " has no goal site or target body";

  const int w = 320, h = 240;
  OffscreenRenderer r(m.get(), w, h);
  // `auto`, as the world's scenario resolves it, and top-down.
  const CameraPreset automatic =
      scenarios::camera_for(world::World::load(GetParam()).scene(), CameraPreset::Auto);
  for (CameraPreset preset : {automatic, CameraPreset::TopDown}) {
    SCOPED_TRACE(std::string(fs::path(GetParam()).filename()) + " camera " + to_string(preset));
    mjvCamera cam = make_camera(m.get(), d.get(), preset, double(w) / h);
    // Spawn markers surround the robot at its start; they are not what is under test.
    auto update = [&] {
      r.update_scene(m.get(), d.get(), cam);
      for (int i = 0; i < m->nsite; ++i) {
        const char* name = mj_id2name(m.get(), mjOBJ_SITE, i);
        if (name && std::string(name).rfind("spawn", 0) == 0)
          drop_from_scene(r.scene(), m.get(), mjOBJ_SITE, i);
      }
    };
    update();
    Image img;
    r.draw(img);

    // A pixel shows a thing's colour when it has that colour's strongest channel and is
    // nearer to it (in chromaticity, so lighting matters less) than the same pixel with the
    // thing taken out of the scene.
    auto check = [&](const Mark& mark, const char* what, int skip_type, int skip_id) -> bool {
      update();
      const auto p = project(r.scene(), w, h, mark.top);
      if (!p) return false;
      const int x = int(p->x()), y = int(p->y());
      if (x < 0 || x >= w || y < 0 || y >= h) return false;
      Image bare;
      drop_from_scene(r.scene(), m.get(), skip_type, skip_id);
      r.draw(bare);
      const Eigen::Vector3d want = chroma_of(mark.rgba), got = chroma_at(img, x, y);
      Eigen::Index want_max, got_max;
      want.maxCoeff(&want_max);
      got.maxCoeff(&got_max);
      EXPECT_EQ(got_max, want_max) << what << " pixel " << x << "," << y << ": " << got.transpose()
                                   << " vs its colour " << want.transpose();
      EXPECT_LT((got - want).norm(), (chroma_at(bare, x, y) - want).norm())
          << what << " pixel " << x << "," << y << " is no nearer its colour with it drawn";
      EXPECT_GT(testing::window_diff(img, bare, x, y, 0), 10) << what << " is not drawn there";
      return true;
    };
    EXPECT_TRUE(check(*robot, "robot", mjOBJ_BODY, robot->body)) << "robot off-frame";
    const bool goal_seen = check(*goal, "goal", goal->site ? mjOBJ_SITE : mjOBJ_BODY, goal->id);
    // The follow view shows the robot's neighbourhood; the goal is far (≥ 40 m in Random3D).
    if (preset != CameraPreset::Follow) {
      EXPECT_TRUE(goal_seen) << "goal off-frame";
    }
  }
}

// Robots get a marker where the frame would show them as specks (Drone Tag's drones in the
// wide view, the maze's robot from the top), and none where they read well.
TEST(RobotHalo, MarksRobotsOnlyWhereTheyAreTooSmallToSee) {
  auto halo = [](const std::string& world, CameraPreset preset) {
    const std::string path = ropras3::sim::world::source_tree() + "/worlds/" + world + ".xml";
    auto m = testing::load_file(path);
    DataPtr d(mj_makeData(m.get()));
    if (m->nkey > 0) mj_resetDataKeyframe(m.get(), d.get(), 0);
    mj_forward(m.get(), d.get());
    if (preset == CameraPreset::Auto)
      preset = scenarios::camera_for(world::World::load(path).scene(), CameraPreset::Auto);
    return robot_halo(m.get(), d.get(), make_camera(m.get(), d.get(), preset, 4.0 / 3.0));
  };
  EXPECT_GT(halo("maze2d", CameraPreset::TopDown), 0);
  // The wide view's far half is small: larger markers there than from straight above.
  EXPECT_GT(halo("dronetag", CameraPreset::Auto), halo("maze2d", CameraPreset::TopDown));
  EXPECT_EQ(halo("maze2d", CameraPreset::Follow), 0);
  EXPECT_EQ(halo("random3d_1", CameraPreset::Auto), 0);  // follows the robot
  EXPECT_EQ(halo("lightdark", CameraPreset::Auto), 0);   // an 8 m box: the robot reads well
}

// Drone Tag's target is a few pixels across in the wide view, like the drones: where they get
// halos it gets one in its own colour (green), and without halos it stays as small as it is.
TEST(RobotHalo, MarksDroneTagsTargetToo) {
  const std::string path = ropras3::sim::world::source_tree() + "/worlds/dronetag.xml";
  auto m = testing::load_file(path);
  DataPtr d(mj_makeData(m.get()));
  if (m->nkey > 0) mj_resetDataKeyframe(m.get(), d.get(), 0);
  mj_forward(m.get(), d.get());
  const int target = mj_name2id(m.get(), mjOBJ_BODY, "target");
  ASSERT_GE(target, 0);
  const int w = 320, h = 240;
  OffscreenRenderer renderer(m.get(), w, h);
  mjvCamera camera = make_camera(m.get(), d.get(), CameraPreset::Wide, double(w) / h);
  OverlayData overlay;  // no plans: the drones get no halos, only the target is marked
  OverlayStyle style;
  style.scale = overlay_scale(m.get(), d.get());
  const auto green_pixels = [&](double halo) {
    style.robot_halo = halo;
    Image img;
    render_frame(renderer, m.get(), d.get(), camera, &overlay, style, img);
    int n = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) n += chroma_at(img, x, y)[1] > 0.5;
    return n;
  };
  const int plain = green_pixels(0), marked = green_pixels(robot_halo(m.get(), d.get(), camera));
  EXPECT_GT(marked, plain + 20) << plain << " green pixels without the halo, " << marked << " with";
}

INSTANTIATE_TEST_SUITE_P(Render, RenderedWorld, ::testing::ValuesIn(committed_worlds()),
                         [](const auto& p) {
                           std::string n = fs::path(p.param).stem().string();
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

}  // namespace
}  // namespace ropras3::sim::render
