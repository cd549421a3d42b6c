// The SIMD checker makes exactly the scalar checker's decisions: on 10^6 states and 10^5
// motions in each space (2-D and 3-D box robots, a 3-D sphere, a team of four drones), many
// of them exactly touching obstacle faces, edges, corners, curved surfaces and the bounds.
#include "planner/motion/simd_checker.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "planner/motion/scalar_checker.h"
#include "tests/planner/motion_test_scenes.h"
#include "tests/planner/scene_builder.h"

namespace ropras3::planner::motion {
namespace {

using Eigen::Vector3d;
using planner::testing::mixed_scene;
using testing::tricky_centre;

struct Space {
  const char* name;
  RobotShape shape;
  int dims, count;
};
const Space kSpaces[] = {{"2-D box", RobotShape::Box, 2, 1},
                         {"3-D box", RobotShape::Box, 3, 1},
                         {"3-D sphere", RobotShape::Sphere, 3, 1},
                         {"12-D drones", RobotShape::Sphere, 3, 4}};

class SimdAgreement : public ::testing::TestWithParam<Space> {};

std::vector<double> team_state(Rng& rng, const Scene& s) {
  std::vector<double> q;
  for (int r = 0; r < s.robot.count; ++r) {
    // Mostly free-flying drones, so that whole teams are valid often enough.
    Vector3d c = rng.bernoulli(0.3) ? tricky_centre(rng, s)
                                    : testing::uniform_in(rng, s.bounds.lo, s.bounds.hi);
    // Now and then a drone exactly touching (or just clear of) the previous one.
    if (r > 0 && rng.bernoulli(0.2)) {
      const Vector3d prev(q[3 * r - 3], q[3 * r - 2], q[3 * r - 1]);
      c = prev +
          (2 * s.robot.radius + (rng.bernoulli(0.5) ? 0.0 : 1e-9)) * testing::unit_vector(rng);
    }
    q.insert(q.end(), {c.x(), c.y(), c.z()});
  }
  return q;
}

TEST_P(SimdAgreement, MillionStates) {
  const Space sp = GetParam();
  Rng rng(1000 + sp.dims * 10 + sp.count + int(sp.shape));
  const Scene scene = mixed_scene(rng, sp.shape, sp.dims, sp.count);
  const ScalarChecker scalar(scene);
  const SimdChecker simd(scene);
  constexpr int kStates = 1'000'000;
  int valid_count = 0, mismatches = 0;
  if (sp.count == 1) {
    constexpr int kBatch = 1000;
    std::vector<double> xs(kBatch), ys(kBatch), zs(kBatch);
    bool out[kBatch];
    for (int done = 0; done < kStates; done += kBatch) {
      for (int i = 0; i < kBatch; ++i) {
        const Vector3d c = tricky_centre(rng, scene);
        xs[i] = c.x(), ys[i] = c.y(), zs[i] = c.z();
      }
      simd.valid_many(xs.data(), ys.data(), zs.data(), kBatch, out);
      for (int i = 0; i < kBatch; ++i) {
        const Vector3d c(xs[i], ys[i], zs[i]);
        const bool ref = scalar.valid(c);
        valid_count += ref;
        if (ref != out[i] && ++mismatches <= 5)
          ADD_FAILURE() << sp.name << ": state (" << c.transpose() << ") scalar " << ref;
        // The one-state entry point every 16th state.
        if (i % 16 == 0 && simd.valid(c) != ref && ++mismatches <= 5)
          ADD_FAILURE() << sp.name << ": valid(" << c.transpose() << ") != scalar " << ref;
      }
    }
  } else {
    for (int i = 0; i < kStates / sp.count; ++i) {
      const std::vector<double> q = team_state(rng, scene);
      const bool ref = scalar.valid_team(q);
      valid_count += ref;
      if (simd.team_valid(q) != ref && ++mismatches <= 5)
        ADD_FAILURE() << sp.name << ": team state " << i << " scalar " << ref;
    }
  }
  EXPECT_EQ(mismatches, 0);
  // Both verdicts are common, or the comparison would prove little.
  const int n = sp.count == 1 ? kStates : kStates / sp.count;
  EXPECT_GT(valid_count, n / 20) << sp.name;
  EXPECT_LT(valid_count, n - n / 20) << sp.name;
}

TEST_P(SimdAgreement, HundredThousandMotions) {
  const Space sp = GetParam();
  Rng rng(2000 + sp.dims * 10 + sp.count + int(sp.shape));
  const Scene scene = mixed_scene(rng, sp.shape, sp.dims, sp.count);
  const ScalarChecker scalar(scene);
  const SimdChecker simd(scene);
  constexpr int kMotions = 100'000;
  int valid_count = 0, mismatches = 0;
  for (int i = 0; i < kMotions; ++i) {
    const double res = rng.uniform(0.05, 0.5);
    bool ref = false, got = false;
    if (sp.count == 1) {
      const Vector3d a = tricky_centre(rng, scene);
      Vector3d b =
          rng.bernoulli(0.1) ? a : Vector3d(a + rng.uniform(0, 3) * testing::unit_vector(rng));
      if (sp.dims == 2) b.z() = a.z();
      ref = scalar.motion_valid(a, b, res);
      got = simd.motion_valid(a, b, res);
    } else {
      const std::vector<double> a = team_state(rng, scene);
      std::vector<double> b = a;
      for (double& v : b) v += rng.uniform(-0.5, 0.5);
      ref = scalar.team_motion_valid(a, b, res);
      got = simd.team_motion_valid(a, b, res);
    }
    valid_count += ref;
    if (ref != got && ++mismatches <= 5)
      ADD_FAILURE() << sp.name << ": motion " << i << " scalar " << ref;
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(valid_count, kMotions / 50) << sp.name;
  EXPECT_LT(valid_count, kMotions - kMotions / 50) << sp.name;
}

INSTANTIATE_TEST_SUITE_P(Spaces, SimdAgreement, ::testing::ValuesIn(kSpaces),
                         [](const auto& param_info) {
                           std::string n = param_info.param.name;
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

// The grid (used from SimdChecker::kGridMinItems reachable obstacles), the tree and no broad
// phase at all give the scalar checker's verdicts and the same first invalid sample, on a
// scene crowded enough for the grid, in every space, for short motions and long ones.
TEST(SimdChecker, EveryBroadPhaseAgreesOnACrowdedScene) {
  using BP = SimdChecker::BroadPhase;
  for (const Space& sp : kSpaces) {
    Rng rng(3000 + sp.dims * 10 + sp.count + int(sp.shape));
    const Scene scene = mixed_scene(rng, sp.shape, sp.dims, sp.count, 150);
    const ScalarChecker scalar(scene);
    const SimdChecker grid(scene), tree(scene, BP::Tree), none(scene, BP::None);
    ASSERT_EQ(grid.broad_phase(), BP::Grid) << sp.name;
    ASSERT_GT(grid.grid_cells(), 1) << sp.name;
    ASSERT_GT(tree.tree_nodes(), 1) << sp.name;
    const SimdChecker* simd[] = {&grid, &tree, &none};
    int mismatches = 0, valid_states = 0, valid_motions = 0;
    constexpr int kStates = 20'000, kMotions = 6'000;
    for (int i = 0; i < kStates / sp.count; ++i) {
      bool ref = false;
      std::array<bool, 3> got;
      if (sp.count == 1) {
        const Vector3d c = tricky_centre(rng, scene);
        ref = scalar.valid(c);
        for (int k = 0; k < 3; ++k) got[k] = simd[k]->valid(c);
      } else {
        const std::vector<double> q = team_state(rng, scene);
        ref = scalar.valid_team(q);
        for (int k = 0; k < 3; ++k) got[k] = simd[k]->team_valid(q);
      }
      valid_states += ref;
      for (int k = 0; k < 3; ++k)
        if (got[k] != ref && ++mismatches <= 5)
          ADD_FAILURE() << sp.name << ": state " << i << ", broad phase " << k << ", scalar "
                        << ref;
    }
    for (int i = 0; i < kMotions / sp.count; ++i) {
      const double res = rng.uniform(0.05, 0.5);
      bool ref = false;
      std::array<bool, 3> got;
      std::array<int, 3> prefix;
      int n = 0;
      if (sp.count == 1) {
        const Vector3d a = tricky_centre(rng, scene);
        // A third are long, across many of the grid's cells (and a tree's boxes).
        const double len = i % 3 == 2 ? rng.uniform(3, 20) : rng.uniform(0, 3);
        Vector3d b = a + len * testing::unit_vector(rng);
        if (sp.dims == 2) b.z() = a.z();
        ref = scalar.motion_valid(a, b, res);
        for (int k = 0; k < 3; ++k) {
          got[k] = simd[k]->motion_valid(a, b, res);
          prefix[k] = simd[k]->valid_prefix(a, b, res, &n);
        }
      } else {
        const std::vector<double> a = team_state(rng, scene);
        std::vector<double> b = a;
        const double reach = i % 3 == 2 ? 8 : 0.5;
        for (double& v : b) v += rng.uniform(-reach, reach);
        ref = scalar.team_motion_valid(a, b, res);
        for (int k = 0; k < 3; ++k) {
          got[k] = simd[k]->team_motion_valid(a, b, res);
          prefix[k] = simd[k]->team_valid_prefix(a, b, res, &n);
        }
      }
      valid_motions += ref;
      for (int k = 0; k < 3; ++k)
        if ((got[k] != ref || prefix[k] != prefix[2] || (prefix[k] == n + 1) != ref) &&
            ++mismatches <= 5)
          ADD_FAILURE() << sp.name << ": motion " << i << ", broad phase " << k << ", scalar "
                        << ref << ", prefix " << prefix[k] << " against " << prefix[2];
    }
    EXPECT_EQ(mismatches, 0) << sp.name;
    // Both verdicts are common, or the comparison would prove little.
    EXPECT_GT(valid_states, kStates / sp.count / 100) << sp.name;
    EXPECT_LT(valid_states, kStates / sp.count * 99 / 100) << sp.name;
    EXPECT_GT(valid_motions, kMotions / sp.count / 200) << sp.name;
    EXPECT_LT(valid_motions, kMotions / sp.count * 199 / 200) << sp.name;
  }
}

// Motions along one or two axes, with the other axes' extents zero, denormal in double,
// denormal in float or merely tiny: the broad phase's slab test takes an axis whose float
// inverse is not finite by its box alone, and every such motion gets the scalar checker's
// verdict and the same first invalid sample, for the grid, the tree and no broad phase.
TEST(SimdChecker, AxisParallelAndNearlyFlatMotionsAgree) {
  using BP = SimdChecker::BroadPhase;
  const double kTiny[] = {0.0, 4e-320, 1e-41, 3e-39, 1e-37, 1e-20};
  for (const Space& sp : kSpaces) {
    if (sp.count != 1) continue;
    Rng rng(4000 + sp.dims * 10 + int(sp.shape));
    const Scene scene = mixed_scene(rng, sp.shape, sp.dims, sp.count, 150);
    const ScalarChecker scalar(scene);
    const SimdChecker grid(scene), tree(scene, BP::Tree), none(scene, BP::None);
    ASSERT_EQ(grid.broad_phase(), BP::Grid) << sp.name;
    const SimdChecker* simd[] = {&grid, &tree, &none};
    int mismatches = 0, valid_motions = 0, motions = 0;
    for (int i = 0; i < 6000; ++i) {
      const double res = rng.uniform(0.05, 0.5);
      const Vector3d a = tricky_centre(rng, scene);
      Vector3d b = a;
      const int axis = int(rng.below(std::uint64_t(sp.dims)));
      b[axis] += rng.uniform(-8, 8);
      if (i % 2 == 1) {  // a second moving axis
        const int other = (axis + 1) % sp.dims;
        b[other] += rng.uniform(-8, 8);
      }
      for (int k = 0; k < sp.dims; ++k)
        if (b[k] == a[k]) b[k] += (rng.bernoulli(0.5) ? 1 : -1) * kTiny[rng.below(6)];
      if (sp.dims == 2) b.z() = a.z();
      const bool ref = scalar.motion_valid(a, b, res);
      std::array<int, 3> prefix;
      std::array<bool, 3> got;
      int n = 0;
      for (int k = 0; k < 3; ++k) {
        got[k] = simd[k]->motion_valid(a, b, res);
        prefix[k] = simd[k]->valid_prefix(a, b, res, &n);
      }
      for (int k = 0; k < 3; ++k)
        if ((got[k] != ref || prefix[k] != prefix[2] || (prefix[k] == n + 1) != ref) &&
            ++mismatches <= 5)
          ADD_FAILURE() << sp.name << ": motion " << a.transpose() << " -> " << b.transpose()
                        << ", broad phase " << k << ", scalar " << ref << ", prefix " << prefix[k]
                        << " against " << prefix[2];
      valid_motions += ref;
      ++motions;
    }
    EXPECT_EQ(mismatches, 0) << sp.name;
    EXPECT_GT(valid_motions, motions / 100) << sp.name;
    EXPECT_LT(valid_motions, motions * 99 / 100) << sp.name;
  }
}

// valid_many takes kLanes states a round: all obstacles at once in small scenes, the broad
// phase's obstacles of the round's box when its states are neighbours in a crowded scene, and
// valid() state by state when they are spread. Every way gives the scalar checker's verdicts,
// for batches of any length (partial last rounds), with non-finite and out-of-bounds states
// among them, for every broad phase and robot.
TEST(SimdChecker, BatchesOfStatesAgreeWithTheScalarChecker) {
  using BP = SimdChecker::BroadPhase;
  int rounds_near = 0;
  for (const Space& sp : kSpaces) {
    if (sp.count != 1) continue;
    for (int obstacles : {12, 150}) {
      Rng rng(4000 + sp.dims * 10 + int(sp.shape) + obstacles);
      const Scene scene = mixed_scene(rng, sp.shape, sp.dims, 1, obstacles);
      const ScalarChecker scalar(scene);
      const SimdChecker grid(scene), tree(scene, BP::Tree), none(scene, BP::None);
      ASSERT_EQ(grid.broad_phase(), obstacles > 100 ? BP::Grid : BP::Tree) << sp.name;
      int mismatches = 0, valid = 0, states = 0;
      for (int batch = 0; batch < 600; ++batch) {
        const int n = 1 + int(rng.below(37));
        // Neighbours (within a metre or two of one centre, many on obstacle surfaces) or
        // spread over the map.
        const bool near = batch % 3 != 0;
        const Vector3d anchor = tricky_centre(rng, scene);
        std::vector<double> xs, ys, zs;
        for (int i = 0; i < n; ++i) {
          Vector3d c = tricky_centre(rng, scene);
          for (int tries = 0; near && (c - anchor).norm() > 2 && tries < 30; ++tries)
            c = tricky_centre(rng, scene);
          if (near && (c - anchor).norm() > 2)
            c = anchor + Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
          if (sp.dims == 2) c.z() = scene.robot.fixed_z;
          // (A 2-D robot's z is its fixed height; a non-finite one is invalid too.)
          const int odd = int(rng.below(40)), axis = int(rng.below(3));
          if (odd == 0) c[axis] = std::nan("");
          if (odd == 1) c[axis] = -std::numeric_limits<double>::infinity();
          if (odd == 2) c.x() = scene.bounds.hi.x() + 1;
          xs.push_back(c.x());
          ys.push_back(c.y());
          zs.push_back(c.z());
        }
        rounds_near += near;
        for (const SimdChecker* simd : {&grid, &tree, &none}) {
          std::vector<char> out(std::size_t(n), 2);
          simd->valid_many(xs.data(), ys.data(), zs.data(), std::size_t(n),
                           reinterpret_cast<bool*>(out.data()));
          for (int i = 0; i < n; ++i) {
            const bool ref = scalar.valid(Vector3d(xs[i], ys[i], zs[i]));
            valid += ref;
            ++states;
            if (out[std::size_t(i)] != char(ref) && ++mismatches <= 5)
              ADD_FAILURE() << sp.name << ", " << obstacles << " obstacles, broad phase "
                            << int(simd->broad_phase()) << ": state " << i << " of " << n << " ("
                            << xs[i] << ", " << ys[i] << ", " << zs[i] << "), scalar " << ref;
          }
        }
      }
      EXPECT_EQ(mismatches, 0) << sp.name << ", " << obstacles << " obstacles";
      EXPECT_GT(valid, states / 20) << sp.name;
      EXPECT_LT(valid, states - states / 20) << sp.name;
    }
  }
  EXPECT_GT(rounds_near, 0);
}

// Scenes of few boxes (axis-aligned or rotated), spheres and axis-aligned cylinders, or none
// at all, take valid_many's float rounds (twice the lanes, a margin beyond float
// rounding, valid() for the lanes too close to tell): their verdicts are the scalar checker's
// for states exactly on, just inside and just outside every surface and the bounds (nudges far
// below the margin and just beyond it), states far out, NaN and infinite coordinates.
TEST(SimdChecker, FloatBatchesAgreeWithTheScalarChecker) {
  struct Case {
    const char* name;
    RobotShape shape;
    int dims;
    int boxes, rotated, spheres, cylinders;
  };
  const Case cases[] = {
      {"3-D sphere, boxes + rotated + spheres + cylinders", RobotShape::Sphere, 3, 16, 6, 8, 9},
      {"3-D box, boxes + rotated + spheres + cylinders", RobotShape::Box, 3, 20, 5, 8, 9},
      {"2-D sphere, boxes + rotated + cylinders", RobotShape::Sphere, 2, 12, 5, 0, 6},
      {"2-D box, boxes + rotated + cylinders", RobotShape::Box, 2, 16, 4, 0, 7},
      {"2-D box, boxes", RobotShape::Box, 2, 30, 0, 0, 0},
      {"2-D sphere, no obstacles", RobotShape::Sphere, 2, 0, 0, 0, 0},
      {"3-D sphere, no obstacles", RobotShape::Sphere, 3, 0, 0, 0, 0}};
  for (const Case& cs : cases) {
    Rng rng(9100 + 7 * cs.boxes + 5 * cs.rotated + cs.spheres + 3 * cs.cylinders + cs.dims);
    Scene scene;
    scene.bounds = {{-3, 2, 0}, {27, 31, cs.dims == 2 ? 2.0 : 6.0}};
    scene.robot.shape = cs.shape;
    scene.robot.dims = cs.dims;
    scene.robot.half = {0.3, 0.2, 0.25};
    scene.robot.radius = 0.35;
    scene.robot.fixed_z = 1.0;
    const Vector3d lo = scene.bounds.lo, hi = scene.bounds.hi;
    for (int i = 0; i < cs.boxes + cs.rotated; ++i) {
      Box b;
      b.center = testing::uniform_in(rng, lo, hi);
      b.half = {rng.uniform(0.1, 2), rng.uniform(0.1, 2), rng.uniform(0.1, 2)};
      if (i >= cs.boxes) {  // a 2-D world's turn about z, a 3-D world's about any axis
        const Vector3d axis = cs.dims == 2 ? Vector3d::UnitZ() : testing::unit_vector(rng);
        b.rot = Eigen::AngleAxisd(rng.uniform(0.1, 3), axis).toRotationMatrix();
        b.axis_aligned = false;
      }
      scene.boxes.push_back(b);
    }
    for (int i = 0; i < cs.spheres; ++i)
      scene.spheres.push_back({testing::uniform_in(rng, lo, hi), rng.uniform(0.2, 1.5), ""});
    for (int i = 0; i < cs.cylinders; ++i) {
      Cylinder c;
      c.center = testing::uniform_in(rng, lo, hi);
      c.axis = Vector3d::Unit(cs.dims == 2 ? 2 : i % 3);
      c.half_length = rng.uniform(0.3, 3);
      c.radius = rng.uniform(0.2, 1.2);
      scene.cylinders.push_back(c);
    }
    const ScalarChecker scalar(scene);
    const SimdChecker simd(scene);
    const double ext = cs.shape == RobotShape::Box ? 0.0 : scene.robot.radius;
    std::vector<double> xs, ys, zs;
    for (int i = 0; i < 60'000; ++i) {
      Vector3d c = tricky_centre(rng, scene);
      const int pick = int(rng.below(12));
      if (pick == 0) {  // just beyond the float test's margin from a bound, either side
        const int axis = int(rng.below(std::uint64_t(cs.dims)));
        const double e = rng.uniform(1e-4, 1e-3) * (rng.bernoulli(0.5) ? 1 : -1);
        const double edge = cs.shape == RobotShape::Box ? scene.robot.half[axis] : ext;
        c[axis] = (rng.bernoulli(0.5) ? lo[axis] + edge : hi[axis] - edge) + e;
      } else if (pick == 1 && !scene.spheres.empty()) {  // a sphere's surface, a little off
        const Sphere& sp = scene.spheres[rng.below(scene.spheres.size())];
        const double reach = sp.radius + (cs.shape == RobotShape::Box ? 0.0 : ext);
        c = sp.center + (reach + rng.uniform(-1e-3, 1e-3)) * testing::unit_vector(rng);
      } else if (pick == 2) {  // far out, or not a number (also a 2-D robot's z)
        const int axis = int(rng.below(3));
        const double odd[] = {std::nan(""),
                              std::numeric_limits<double>::infinity(),
                              -std::numeric_limits<double>::infinity(),
                              1e300,
                              -1e39,
                              5e38};
        c[axis] = odd[rng.below(6)];
      }
      if (cs.dims == 2 && pick != 2) c.z() = scene.robot.fixed_z;
      xs.push_back(c.x());
      ys.push_back(c.y());
      zs.push_back(c.z());
    }
    std::vector<char> out(xs.size(), 2);
    // Batches of every length up to a few rounds, so that partial last rounds occur.
    for (std::size_t at = 0; at < xs.size();) {
      const std::size_t n = std::min<std::size_t>(1 + rng.below(70), xs.size() - at);
      simd.valid_many(&xs[at], &ys[at], &zs[at], n, reinterpret_cast<bool*>(&out[at]));
      at += n;
    }
    int mismatches = 0, valid = 0;
    for (std::size_t i = 0; i < xs.size(); ++i) {
      const Vector3d c(xs[i], ys[i], zs[i]);
      const bool ref = scalar.valid(c);
      valid += ref;
      if (out[i] != char(ref) && ++mismatches <= 5)
        ADD_FAILURE() << cs.name << ": state " << i << " (" << c.transpose() << "), scalar " << ref
                      << ", batch " << int(out[i]);
      if (simd.valid(c) != ref && ++mismatches <= 5)
        ADD_FAILURE() << cs.name << ": valid(" << c.transpose() << ") != scalar " << ref;
    }
    EXPECT_EQ(mismatches, 0) << cs.name;
    EXPECT_GT(valid, int(xs.size()) / 20) << cs.name;
    EXPECT_LT(valid, int(xs.size()) - int(xs.size()) / 20) << cs.name;
  }
}

// box_clear says a box is clear only when every robot centre in it is valid (and so every
// motion between two of its points): states and motions sampled in each clear box, on its
// corners and faces among them, are all valid for the scalar checker, with the tree and the
// grid; boxes near obstacles or the bounds are not clear; without a broad phase none is.
TEST(SimdChecker, AClearBoxHoldsOnlyValidCentres) {
  for (const Space& sp : kSpaces) {
    if (sp.count != 1) continue;
    Rng rng(4100 + sp.dims * 10 + int(sp.shape));
    for (const int obstacles : {12, 120}) {
      const Scene scene = mixed_scene(rng, sp.shape, sp.dims, 1, obstacles);
      const ScalarChecker scalar(scene);
      const SimdChecker simd(scene), none(scene, SimdChecker::BroadPhase::None);
      ASSERT_EQ(simd.broad_phase(),
                obstacles == 12 ? SimdChecker::BroadPhase::Tree : SimdChecker::BroadPhase::Grid)
          << sp.name;
      const double z = scene.robot.fixed_z;
      int clear = 0, boxes = 0, bad = 0;
      for (; boxes < 4000; ++boxes) {
        Vector3d c = testing::uniform_in(rng, scene.bounds.lo, scene.bounds.hi);
        const double size = obstacles == 12 ? 3 : 0.6;  // boxes that are clear now and then
        Vector3d half(rng.uniform(0, size), rng.uniform(0, size), rng.uniform(0, size));
        if (sp.dims == 2) {
          c.z() = z;
          half.z() = 0;
        }
        const Vector3d lo = c - half, hi = c + half;
        if (none.box_clear(lo, hi)) ++bad;
        if (!simd.box_clear(lo, hi)) continue;
        ++clear;
        for (int k = 0; k < 40; ++k) {
          Vector3d p = testing::uniform_in(rng, lo, hi), q = testing::uniform_in(rng, lo, hi);
          for (int a = 0; a < 3; ++a)  // on the box's faces, edges and corners too
            if (rng.bernoulli(0.3)) p[a] = rng.bernoulli(0.5) ? lo[a] : hi[a];
          if (!scalar.valid(p) || !scalar.motion_valid(p, q, rng.uniform(0.01, 0.5))) ++bad;
        }
      }
      EXPECT_EQ(bad, 0) << sp.name << ", " << obstacles << " obstacles";
      // Both answers are common, or the test would prove little.
      EXPECT_GT(clear, boxes / 50) << sp.name << ", " << obstacles << " obstacles";
      EXPECT_LT(clear, boxes * 19 / 20) << sp.name << ", " << obstacles << " obstacles";
      // A box around an obstacle's centre, or over the bounds, is not clear.
      if (!scene.boxes.empty()) {
        const Box& b = scene.boxes.front();
        const Vector3d at(b.center.x(), b.center.y(), sp.dims == 2 ? z : b.center.z());
        EXPECT_FALSE(simd.box_clear(at, at)) << sp.name;
      }
      const Vector3d corner(scene.bounds.lo.x(), scene.bounds.lo.y(),
                            sp.dims == 2 ? z : scene.bounds.lo.z());
      EXPECT_FALSE(simd.box_clear(corner, corner + Vector3d(1, 1, 0))) << sp.name;
    }
  }
}

// A witness (the obstacle a probe found blocking a motion) blocks a motion only where the
// scalar checker finds it invalid, in every space with a single robot, also when tried on
// other motions than the one that found it (as the planner tries a node's witness on that
// node's next extensions); motion_valid records the obstacle it was blocked by, which then
// blocks that motion again; no witness, or one naming no obstacle of this checker, blocks nothing.
TEST(SimdChecker, AWitnessBlocksOnlyInvalidMotions) {
  for (const Space& sp : kSpaces) {
    if (sp.count != 1) continue;
    Rng rng(4400 + sp.dims * 10 + int(sp.shape));
    const Scene scene = mixed_scene(rng, sp.shape, sp.dims, 1, 120);
    const ScalarChecker scalar(scene);
    const SimdChecker simd(scene);
    SimdChecker::Witness w;
    int recorded = 0, reused = 0, wrong = 0;
    constexpr int kMotions = 40000;
    for (int i = 0; i < kMotions; ++i) {
      const Vector3d a = tricky_centre(rng, scene);
      Vector3d b = a + rng.uniform(0, 3) * testing::unit_vector(rng);
      if (sp.dims == 2) b.z() = a.z();
      const double res = rng.uniform(0.05, 0.5);
      const bool ref = scalar.motion_valid(a, b, res);
      EXPECT_FALSE(simd.witness_blocks(a, b, res, SimdChecker::Witness{}));
      // Another checker's obstacles (out of this one's range) block nothing either.
      EXPECT_FALSE(simd.witness_blocks(a, b, res, SimdChecker::Witness{0, 1u << 20}));
      EXPECT_FALSE(simd.witness_blocks(a, b, res, SimdChecker::Witness{SimdChecker::kKinds, 0}));
      if (simd.witness_blocks(a, b, res, w)) {  // the last motion's witness, on this one
        ++reused;
        if (ref) ++wrong;
      }
      SimdChecker::Witness found;
      const bool got = simd.motion_valid(a, b, res, nullptr, &found);
      EXPECT_EQ(got, ref) << sp.name << ": motion " << i;
      if (found.kind < 0) continue;
      ++recorded;
      EXPECT_FALSE(got) << sp.name << ": motion " << i << " recorded a witness and is valid";
      EXPECT_TRUE(simd.witness_blocks(a, b, res, found)) << sp.name << ": motion " << i;
      w = found;
    }
    EXPECT_EQ(wrong, 0) << sp.name;
    // Both uses are common, or the test would prove little.
    EXPECT_GT(recorded, kMotions / 10) << sp.name;
    EXPECT_GT(reused, kMotions / 100) << sp.name;
  }
}

// motion_valid_recent gives motion_valid's verdict whatever its witnesses, and keeps them in
// the order of their last use: a slot that blocks moves first, and an obstacle a probe hit is
// put first, the others after it.
TEST(SimdChecker, RecentWitnessesKeepTheVerdictAndTheirOrder) {
  for (const Space& sp : kSpaces) {
    if (sp.count != 1) continue;
    Rng rng(4500 + sp.dims * 10 + int(sp.shape));
    const Scene scene = mixed_scene(rng, sp.shape, sp.dims, 1, 120);
    const ScalarChecker scalar(scene);
    const SimdChecker simd(scene);
    std::array<SimdChecker::Witness, 2> recent;
    auto same = [](const SimdChecker::Witness& x, const SimdChecker::Witness& y) {
      return x.kind == y.kind && x.index == y.index;
    };
    int first = 0, second = 0, probed = 0;
    constexpr int kMotions = 40000;
    Vector3d a = tricky_centre(rng, scene);
    for (int i = 0; i < kMotions; ++i) {
      if (i % 8 == 0) a = tricky_centre(rng, scene);  // runs of motions from one start
      Vector3d b = a + rng.uniform(0, 3) * testing::unit_vector(rng);
      if (sp.dims == 2) b.z() = a.z();
      const double res = rng.uniform(0.05, 0.5);
      const std::array<SimdChecker::Witness, 2> before = recent;
      const bool by0 = simd.witness_blocks(a, b, res, before[0]);
      const bool by1 = simd.witness_blocks(a, b, res, before[1]);
      const bool got = simd.motion_valid_recent(a, b, res, recent);
      ASSERT_EQ(got, scalar.motion_valid(a, b, res)) << sp.name << ": motion " << i;
      if (by0) {
        ++first;
        EXPECT_TRUE(same(recent[0], before[0]) && same(recent[1], before[1])) << i;
      } else if (by1) {
        ++second;
        EXPECT_TRUE(same(recent[0], before[1]) && same(recent[1], before[0])) << i;
      } else if (!same(recent[0], before[0])) {
        ++probed;
        EXPECT_FALSE(got) << sp.name << ": motion " << i << " recorded a witness and is valid";
        EXPECT_TRUE(simd.witness_blocks(a, b, res, recent[0])) << sp.name << ": motion " << i;
        EXPECT_TRUE(same(recent[1], before[0])) << sp.name << ": motion " << i;
      }
    }
    // Each way is common, or the test would prove little.
    EXPECT_GT(first, kMotions / 100) << sp.name;
    EXPECT_GT(second, kMotions / 1000) << sp.name;
    EXPECT_GT(probed, kMotions / 20) << sp.name;
  }
}

// chain_valid_prefix counts the valid motions of a chain up to the first invalid one, each
// verdict motion_valid's, with every broad phase, for chains of short and long steps that start
// on and beside obstacles and leave the bounds now and then.
TEST(SimdChecker, AChainsPrefixIsMotionValidsStepByStep) {
  using BP = SimdChecker::BroadPhase;
  for (const Space& sp : kSpaces) {
    if (sp.count != 1) continue;
    Rng rng(4300 + sp.dims * 10 + int(sp.shape));
    const Scene scene = mixed_scene(rng, sp.shape, sp.dims, 1, 150);
    const SimdChecker grid(scene), tree(scene, BP::Tree), none(scene, BP::None);
    ASSERT_EQ(grid.broad_phase(), BP::Grid) << sp.name;
    int mismatches = 0, whole = 0, cut = 0;
    for (int i = 0; i < 3000; ++i) {
      const double res = rng.uniform(0.05, 0.3), step = rng.uniform(0.1, i % 4 == 3 ? 4.0 : 0.8);
      std::vector<Vector3d> chain{tricky_centre(rng, scene)};
      const int steps = 1 + int(rng.below(12));
      for (int k = 0; k < steps; ++k) {
        Vector3d next = chain.back() + step * testing::unit_vector(rng);
        if (sp.dims == 2) next.z() = chain.front().z();
        chain.push_back(next);
      }
      int expected = steps;
      for (int k = 0; k < steps; ++k)
        if (!tree.motion_valid(chain[std::size_t(k)], chain[std::size_t(k) + 1], res)) {
          expected = k;
          break;
        }
      whole += expected == steps;
      cut += expected > 0 && expected < steps;
      for (const SimdChecker* c : {&grid, &tree, &none})
        if (c->chain_valid_prefix(chain, res) != expected && ++mismatches <= 5)
          ADD_FAILURE() << sp.name << ": chain " << i << ", broad phase " << int(c->broad_phase())
                        << ", expected " << expected;
    }
    EXPECT_EQ(mismatches, 0) << sp.name;
    EXPECT_GT(whole, 100) << sp.name;  // chains valid to the end, and cut in the middle
    EXPECT_GT(cut, 100) << sp.name;
  }
}

TEST(SimdChecker, BroadPhaseOverflowStillChecksEveryObstacle) {
  // More candidates than the list holds: the kind falls back to testing all of them.
  Scene s;
  s.bounds = {{0, 0, 0}, {100, 100, 2}};
  s.robot.half = {0.25, 0.25, 0.25};
  for (int i = 0; i < 1000; ++i) {
    Box b;
    b.center = {5.0 + 0.09 * i, 50, 1};
    b.half = {0.01, 0.01, 0.01};
    s.boxes.push_back(b);
  }
  const SimdChecker simd(s);
  const ScalarChecker scalar(s);
  SimdChecker::Candidates cand;
  simd.gather({0, 0, 0}, {100, 100, 2}, cand);
  EXPECT_TRUE(cand.all[0]);
  EXPECT_FALSE(simd.motion_valid({1, 50, 1}, {99, 50, 1}, 0.1));
  EXPECT_TRUE(simd.motion_valid({1, 49, 1}, {99, 49, 1}, 0.1));
  EXPECT_EQ(simd.valid({50, 50, 1}), scalar.valid({50, 50, 1}));
}

TEST(SimdChecker, CountsStatesAndRejectsBadResolution) {
  Rng rng(5);
  Scene s = mixed_scene(rng, RobotShape::Box, 3, 1, 0);
  const SimdChecker empty(s);
  std::uint64_t states = 0;
  // Nothing near the motion and both ends inside the bounds: free without sampling.
  EXPECT_TRUE(empty.motion_valid({1, 1, 1}, {1, 10, 1}, 0.1, &states));
  EXPECT_EQ(states, 0u);
  // A sphere whose grown bounding box the motion crosses, clear of the robot's box by 0.03:
  // every sample is checked.
  Sphere sp;
  sp.center = {1.7, 5, 1.6};
  sp.radius = 0.5;
  s.spheres.push_back(sp);
  const SimdChecker simd(s);
  EXPECT_TRUE(simd.motion_valid({1, 1, 1}, {1, 10, 1}, 0.1, &states));
  EXPECT_GE(states, 91u);  // 90 segments: 91 points, in whole lane batches
  EXPECT_LT(states, 91u + kLanes);
  EXPECT_TRUE(ScalarChecker(s).motion_valid({1, 1, 1}, {1, 10, 1}, 0.1));
  EXPECT_THROW(simd.motion_valid({1, 1, 1}, {2, 1, 1}, -1), std::invalid_argument);
  // A resolution far too fine for the motion is refused, not looped over or overflowed.
  EXPECT_THROW(simd.motion_valid({1, 1, 1}, {19, 1, 1}, 1e-12), std::invalid_argument);
  EXPECT_THROW(ScalarChecker(s).motion_valid({1, 1, 1}, {19, 1, 1}, 1e-12), std::invalid_argument);
  // Also where the broad phase alone decides (no obstacle near: the sample count is otherwise
  // never computed), and a fine resolution within the limit (2^29 samples) is not refused.
  EXPECT_THROW(empty.motion_valid({1, 1, 1}, {1, 10, 1}, 1e-12), std::invalid_argument);
  EXPECT_TRUE(empty.motion_valid({1, 1, 1}, {1, 10, 1}, 9.0 / double(1 << 29)));
}

}  // namespace
}  // namespace ropras3::planner::motion
