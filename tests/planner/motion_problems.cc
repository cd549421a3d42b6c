// The motion core tests' seeded problems and checker scenes (declared in scene_builder.h).
#include <Eigen/Geometry>
#include <algorithm>
#include <array>

#include "planner/motion/scalar_checker.h"
#include "planner/random.h"
#include "tests/planner/motion_test_scenes.h"
#include "tests/planner/scene_builder.h"

namespace ropras3::planner::testing {
using motion::ScalarChecker;

namespace {

Box wall(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const char* name) {
  Box b;
  b.center = 0.5 * (lo + hi);
  b.half = 0.5 * (hi - lo);
  b.name = name;
  return b;
}

Eigen::Vector3d sample_valid(const ScalarChecker& c, Rng& rng, const Eigen::Vector3d& lo,
                             const Eigen::Vector3d& hi) {
  for (;;) {
    const Eigen::Vector3d p(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()),
                            rng.uniform(lo.z(), hi.z()));
    if (c.valid(p)) return p;
  }
}

}  // namespace

Problem maze_problem(std::uint64_t seed) {
  constexpr int kCells = 10;
  constexpr double kCell = 5, kThick = 0.4, kHeight = 1;
  Problem p;
  Scene& s = p.scene;
  s.bounds = {{0, 0, 0}, {50, 50, kHeight}};
  s.robot.shape = RobotShape::Box;
  s.robot.half = {0.25, 0.25, 0.25};
  s.robot.dims = 2;
  s.robot.fixed_z = 0.5;
  s.params.step_size = 1;
  // Randomised depth-first carving: open[c][d] says whether cell c's wall d (E, N) is gone.
  Rng rng(seed);
  std::array<std::array<bool, 2>, kCells * kCells> open{};
  std::array<bool, kCells * kCells> seen{};
  std::vector<int> stack = {0};
  seen[0] = true;
  while (!stack.empty()) {
    const int c = stack.back();
    const int x = c % kCells, y = c / kCells;
    int options[4], n = 0;
    if (x + 1 < kCells && !seen[c + 1]) options[n++] = 0;
    if (x > 0 && !seen[c - 1]) options[n++] = 1;
    if (y + 1 < kCells && !seen[c + kCells]) options[n++] = 2;
    if (y > 0 && !seen[c - kCells]) options[n++] = 3;
    if (n == 0) {
      stack.pop_back();
      continue;
    }
    const int d = options[rng.below(n)];
    const int next = d == 0 ? c + 1 : d == 1 ? c - 1 : d == 2 ? c + kCells : c - kCells;
    if (d == 0) open[c][0] = true;
    if (d == 1) open[next][0] = true;
    if (d == 2) open[c][1] = true;
    if (d == 3) open[next][1] = true;
    seen[next] = true;
    stack.push_back(next);
  }
  const double t = kThick / 2;
  for (int c = 0; c < kCells * kCells; ++c) {
    const double x = (c % kCells + 1) * kCell, y = (c / kCells + 1) * kCell;
    if (c % kCells + 1 < kCells && !open[c][0])
      s.boxes.push_back(wall({x - t, y - kCell - t, 0}, {x + t, y + t, kHeight}, "wall"));
    if (c / kCells + 1 < kCells && !open[c][1])
      s.boxes.push_back(wall({x - kCell - t, y - t, 0}, {x + t, y + t, kHeight}, "wall"));
  }
  // The outer walls, inside the bounds.
  s.boxes.push_back(wall({0, 0, 0}, {kThick, 50, kHeight}, "outer"));
  s.boxes.push_back(wall({50 - kThick, 0, 0}, {50, 50, kHeight}, "outer"));
  s.boxes.push_back(wall({0, 0, 0}, {50, kThick, kHeight}, "outer"));
  s.boxes.push_back(wall({0, 50 - kThick, 0}, {50, 50, kHeight}, "outer"));
  p.start = {2.5, 2.5};
  p.goal = {47.5, 47.5};
  return p;
}

void wall_in_goal_cell(Scene& scene) {
  Box cage;
  cage.center = {47.5, 47.5, 0.5};
  for (int side = 0; side < 4; ++side) {
    Box w = cage;
    const int axis = side / 2;
    w.center[axis] += (side % 2 ? -1 : 1) * 2;
    w.half = {2.5, 2.5, 0.5};
    w.half[axis] = 0.2;
    scene.boxes.push_back(w);
  }
}

Problem random3d_problem(int boxes, std::uint64_t seed) {
  Problem p;
  Scene& s = p.scene;
  s.bounds = {{0, 0, 0}, {50, 50, 6}};
  s.robot.shape = RobotShape::Box;
  s.robot.half = {0.25, 0.25, 0.25};
  s.robot.dims = 3;
  s.params.step_size = 1;
  Rng rng(seed);
  const Eigen::Vector3d centre(25, 25, 3);
  while (int(s.boxes.size()) < boxes) {
    Box b;
    b.center = {rng.uniform(0, 50), rng.uniform(0, 50), rng.uniform(0, 6)};
    b.half = {rng.uniform(0.3, 1.5), rng.uniform(0.3, 1.5), rng.uniform(0.3, 1.5)};
    b.name = "box";
    // Keep the start free.
    if (((b.center - centre).cwiseAbs() - b.half).maxCoeff() < 1.0) continue;
    s.boxes.push_back(b);
  }
  const ScalarChecker c(s);
  const Eigen::Vector3d lo(0.25, 0.25, 0.25), hi(49.75, 49.75, 5.75);
  Eigen::Vector3d goal;
  do goal = sample_valid(c, rng, lo, hi);
  while ((goal - centre).norm() < 20);
  p.start = {centre.x(), centre.y(), centre.z()};
  p.goal = {goal.x(), goal.y(), goal.z()};
  return p;
}

Problem drones_problem(std::uint64_t seed) {
  Problem p;
  Scene& s = p.scene;
  s.bounds = {{0, 0, 0}, {30, 30, 4}};
  s.robot.shape = RobotShape::Sphere;
  s.robot.radius = 0.2;
  s.robot.dims = 3;
  s.robot.count = 4;
  s.params.step_size = 0.5;
  s.params.scenario = "dronetag";
  Rng rng(seed);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      Cylinder c;
      c.center = {4.5 + 7 * i + rng.uniform(-1, 1), 4.5 + 7 * j + rng.uniform(-1, 1), 2};
      c.axis = {0, 0, 1};
      c.half_length = 2;
      c.radius = rng.uniform(0.5, 1);
      c.name = "pillar";
      s.cylinders.push_back(c);
    }
  const ScalarChecker c(s);
  const Eigen::Vector3d offsets[4] = {{-1, -1, 0}, {1, -1, 0}, {-1, 1, 0}, {1, 1, 0}};
  for (const auto& o : offsets) {
    const Eigen::Vector3d q = Eigen::Vector3d(15, 15, 2) + o;
    p.start.insert(p.start.end(), {q.x(), q.y(), q.z()});
  }
  for (;;) {
    p.goal.clear();
    for (int r = 0; r < 4; ++r) {
      const Eigen::Vector3d q = sample_valid(c, rng, {0.2, 0.2, 0.2}, {29.8, 29.8, 3.8});
      p.goal.insert(p.goal.end(), {q.x(), q.y(), q.z()});
    }
    if (c.valid_team(p.goal)) break;
  }
  return p;
}

Scene mixed_scene(Rng& rng, RobotShape shape, int dims, int count, int n) {
  Scene s;
  s.bounds = {{0, 0, 0}, {20, 20, 6}};
  s.robot.shape = shape;
  s.robot.half = {0.3, 0.2, 0.25};
  s.robot.radius = 0.2;
  s.robot.dims = dims;
  s.robot.count = count;
  s.robot.fixed_z = 0.5;
  const Eigen::Vector3d lo = s.bounds.lo, hi = s.bounds.hi;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d c = motion::testing::uniform_in(rng, lo, hi);
    switch (i % 6) {
      case 0:
      case 1: {
        Box b;
        b.center = c;
        b.half = motion::testing::uniform_in(rng, {0.2, 0.2, 0.2}, {1.5, 1.5, 1.5});
        if (i % 6 == 1) {
          b.rot = Eigen::Quaterniond(
                      Eigen::Vector4d(rng.normal(), rng.normal(), rng.normal(), rng.normal())
                          .normalized())
                      .toRotationMatrix();
          b.axis_aligned = false;
        }
        s.boxes.push_back(b);
        break;
      }
      case 2: {
        Sphere sp;
        sp.center = c;
        sp.radius = rng.uniform(0.2, 1.2);
        s.spheres.push_back(sp);
        break;
      }
      case 3: {
        Capsule cap;
        cap.p0 = c;
        cap.p1 = c + 2 * motion::testing::unit_vector(rng);
        cap.radius = rng.uniform(0.1, 0.6);
        s.capsules.push_back(cap);
        break;
      }
      default: {
        Cylinder cyl;
        cyl.center = c;
        // Mostly upright pillars; one in three tilted (the GJK path for box robots).
        cyl.axis = (i % 18 == 4) ? motion::testing::unit_vector(rng)
                                 : Eigen::Vector3d::Unit(int(rng.below(3)));
        cyl.radius = rng.uniform(0.2, 1);
        cyl.half_length = rng.uniform(0.3, 2);
        s.cylinders.push_back(cyl);
      }
    }
  }
  return s;
}

}  // namespace ropras3::planner::testing
