// MoveLattice: its free nodes and moves are the scalar checker's, its components separate what
// a wall cuts off, and its paths have the fewest moves (checked against a breadth-first search
// written here over the scalar checker).
#include "planner/motion/move_lattice.h"

#include <gtest/gtest.h>

#include <map>
#include <queue>

#include "planner/motion/scalar_checker.h"
#include "planner/random.h"
#include "tests/planner/scene_builder.h"

namespace ropras3::planner::motion {
namespace {
using planner::testing::maze_problem;
using planner::testing::Problem;
using planner::testing::random3d_problem;

using Eigen::Vector3d;

// Fewest unit moves from a to b over the scalar checker's free moves (-1: none).
int reference_moves(const ScalarChecker& scalar, const Vector3d& a, const Vector3d& b, int dims,
                    double step, double res) {
  auto key = [](const Vector3d& p) {
    return std::tuple(std::lround(p.x() * 8), std::lround(p.y() * 8), std::lround(p.z() * 8));
  };
  std::map<std::tuple<long, long, long>, int> dist;
  std::queue<Vector3d> q;
  dist[key(a)] = 0;
  q.push(a);
  while (!q.empty()) {
    const Vector3d u = q.front();
    q.pop();
    const int d = dist[key(u)];
    if ((u - b).norm() < 1e-9) return d;
    for (int axis = 0; axis < dims; ++axis)
      for (int s : {-1, 1}) {
        Vector3d w = u;
        w[axis] += s * step;
        if (dist.count(key(w)) || !scalar.motion_valid(u, w, res)) continue;
        dist[key(w)] = d + 1;
        q.push(w);
      }
  }
  return -1;
}

TEST(MoveLattice, NodesMovesComponentsAndShortestPaths) {
  for (int kind = 0; kind < 2; ++kind) {
    const Problem p = kind == 0 ? maze_problem(3) : random3d_problem(100, 4);
    const Scene& s = p.scene;
    const int dims = s.robot.dims == 2 ? 2 : 3;
    const double res = 0.125;
    const SimdChecker simd(s);
    const ScalarChecker scalar(s);
    const MoveLattice lattice(simd, s, res);
    ASSERT_TRUE(lattice.usable());
    ASSERT_GT(lattice.free_nodes(), lattice.nodes() / 4);
    Rng rng(9 + kind);
    MoveLattice::Scratch scratch;
    std::vector<int> path;
    int paths = 0;
    for (int trial = 0; trial < 8; ++trial) {
      const int a = int(rng.below(lattice.nodes())), b = int(rng.below(lattice.nodes()));
      const Vector3d pa = lattice.position(a), pb = lattice.position(b);
      EXPECT_EQ(lattice.component(a) >= 0, scalar.valid(pa)) << pa.transpose();
      if (lattice.component(a) < 0 || lattice.component(b) < 0) continue;
      const int from[] = {a}, to[] = {b};
      const bool found = lattice.shortest(from, to, scratch, path);
      EXPECT_EQ(found, lattice.component(a) == lattice.component(b));
      const int ref = reference_moves(scalar, pa, pb, dims, s.params.step_size, res);
      EXPECT_EQ(found, ref >= 0);
      if (!found) continue;
      ++paths;
      ASSERT_EQ(int(path.size()) - 1, ref) << "fewest moves";
      EXPECT_EQ(path.front(), a);
      EXPECT_EQ(path.back(), b);
      for (std::size_t i = 0; i + 1 < path.size(); ++i) {
        const Vector3d u = lattice.position(path[i]), w = lattice.position(path[i + 1]);
        EXPECT_NEAR((w - u).norm(), s.params.step_size, 1e-12);
        EXPECT_TRUE(scalar.motion_valid(u, w, res));
      }
    }
    EXPECT_GE(paths, 3);
    // A free point between nodes attaches to the free corners it sees.
    std::array<int, 8> near{};
    const Vector3d mid = lattice.position(path.front()) + Vector3d(0.3, 0.4, dims == 3 ? 0.2 : 0);
    if (scalar.valid(mid)) {
      const int n = lattice.attach(mid, near);
      EXPECT_GE(n, 1);
      for (int i = 0; i < n; ++i)
        EXPECT_TRUE(scalar.motion_valid(mid, lattice.position(near[std::size_t(i)]), res));
    }
  }
}

TEST(MoveLattice, AWallSplitsTheComponents) {
  Problem p = maze_problem(5);
  Box wall;  // right across the map at x = 25
  wall.center = {25, 25, 0.5};
  wall.half = {0.2, 26, 0.5};
  p.scene.boxes.push_back(wall);
  const SimdChecker simd(p.scene);
  const MoveLattice lattice(simd, p.scene, 0.125);
  std::array<int, 8> west{}, east{};
  ASSERT_GT(lattice.attach({12.25, 12.25, 0.5}, west), 0);
  ASSERT_GT(lattice.attach({37.25, 12.25, 0.5}, east), 0);
  EXPECT_FALSE(lattice.connected(std::span(west.data(), 1), std::span(east.data(), 1)));
  MoveLattice::Scratch scratch;
  std::vector<int> path;
  EXPECT_FALSE(
      lattice.shortest(std::span(west.data(), 1), std::span(east.data(), 1), scratch, path));
  EXPECT_GE(lattice.components(), 2);
}

}  // namespace
}  // namespace ropras3::planner::motion
