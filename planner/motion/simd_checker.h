// SimdChecker: the validity checks of ScalarChecker, evaluated kLanes robot centres at once
// (one configuration per SIMD lane, struct of arrays), with a broad phase built once per scene
// and VAMP-style raked motion validation. It makes exactly the scalar checker's decisions (the
// overlap kernels are shared, see kernels.h) and is immutable after construction, so any number
// of threads may use one instance.
//
// The broad phase is a uniform grid over the scene's bounds: each cell lists the obstacles whose
// bounding box, grown by the robot's extent, reaches into it. A motion gathers the obstacles of
// the cells its swept box covers and keeps those whose grown box the centre's segment crosses
// (a slab test); a motion with none left, whose ends lie inside the bounds, is free without
// sampling. A single state tests the obstacles of its own cell. The grid is conservative (boxes
// grow by more than rounding can move a sample point), so it never changes an answer.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "planner/motion/kernels.h"
#include "planner/scene.h"

namespace ropras3::planner::motion {

class SimdChecker {
 public:
  // Throws std::invalid_argument naming the field when the robot is unusable. Without the
  // broad phase every obstacle is tested at every sample (the benchmark's comparison; same
  // answers).
  explicit SimdChecker(const Scene& scene, bool broad_phase = true);

  // One robot centred at c (2-D robots: c.z() = robot.fixed_z), as ScalarChecker::valid.
  // Non-finite coordinates are invalid.
  bool valid(const Eigen::Vector3d& c) const;
  // Checks n centres given as coordinate arrays; out[i] = valid(centre i).
  void valid_many(const double* xs, const double* ys, const double* zs, std::size_t n,
                  bool* out) const;
  // The straight motion a -> b at the scalar checker's sample points (ends included), checked
  // kLanes points at a time: the lanes start spread along the edge and step back together, so
  // a collision anywhere on the edge is usually found in the first rounds. Adds the number of
  // states checked to *states when given. Throws std::invalid_argument if resolution <= 0 (or
  // so small that the motion would need more than 2^30 samples); a non-finite end is invalid.
  bool motion_valid(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double resolution,
                    std::uint64_t* states = nullptr) const;

  // How many of motion_valid's sample points, taken in order from a, are valid before the
  // first invalid one (n + 1 when the whole motion is); n is returned in *segments. The
  // planner extends its trees up to the last free point with it.
  int valid_prefix(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double resolution,
                   int* segments, std::uint64_t* states = nullptr) const;
  int team_valid_prefix(std::span<const double> a, std::span<const double> b, double resolution,
                        int* segments, std::uint64_t* states = nullptr) const;

  // A team configuration: robot.count centres, 3 coordinates each (robot 0 first).
  bool team_valid(std::span<const double> q) const;
  // The straight team motion a -> b, sampled as ScalarChecker::team_motion_valid. Checked
  // robot by robot (each against the obstacles, then every pair apart), stopping at the first
  // collision found; the verdict is the scalar checker's.
  bool team_motion_valid(std::span<const double> a, std::span<const double> b, double resolution,
                         std::uint64_t* states = nullptr) const;

  const Robot& robot() const { return robot_; }

  // The broad phase's candidates (indices per obstacle kind). Public for tests and the
  // benchmark; callers normally never see it.
  static constexpr int kKinds =
      5;  // axis-aligned boxes, rotated boxes, spheres, capsules, cylinders
  struct Candidates {
    static constexpr int kCapacity = 256;
    std::array<std::uint32_t, kCapacity> index;
    std::array<int, kKinds + 1> begin{};
    std::array<bool, kKinds> all{};  // true: too many to list, test every obstacle of the kind
    int count() const { return begin[kKinds]; }
    bool any_all() const {
      for (bool a : all)
        if (a) return true;
      return false;
    }
  };
  // Obstacles that may touch a robot centred anywhere in the box [lo, hi].
  void gather(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, Candidates& out) const;
  // Obstacles that may touch a robot centred anywhere on the segment a-b.
  void gather_segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, Candidates& out) const;
  // Grid cells per axis (1 along z for 2-D robots).
  std::array<int, 3> grid_cells() const { return grid_.n; }

 private:
  struct AabbObs {
    Eigen::Vector3d center, limit;  // |p - center| <= limit overlaps (robot extents included)
  };
  struct CylObs {
    Cylinder cyl;
    int aligned_axis;
  };
  // Grown world bounding boxes of one kind of obstacle.
  struct CullBoxes {
    std::vector<Eigen::Vector3d> lo, hi;
  };
  // The uniform grid: per kind, the obstacles of each cell (compressed rows), and each
  // obstacle's lowest cell (so an obstacle spanning several cells of a query is listed once:
  // at the query's cell nearest that corner). Per cell, the axis-aligned boxes again as
  // padded coordinate arrays, for the SIMD single-state test.
  struct Grid {
    Eigen::Vector3d origin = Eigen::Vector3d::Zero(), inv = Eigen::Vector3d::Zero();
    std::array<int, 3> n{1, 1, 1};
    std::array<std::vector<std::uint32_t>, kKinds> start, items;
    std::array<std::vector<std::array<int, 3>>, kKinds> first;
    std::vector<std::uint32_t> aabb_start;    // per cell, into the arrays below (whole vectors)
    std::array<std::vector<double>, 6> aabb;  // centre x, y, z, limit x, y, z
    int coord(double v, int axis) const;
    int cell(int x, int y, int z) const { return (z * n[1] + y) * n[0] + x; }
  };
  using P = kernel::P3<Lanes>;

  void build_grid();
  // The candidates of the cells [lo, hi] covers, of the kinds from first_kind on, that
  // keep(grown lo, grown hi) accepts.
  template <class Keep>
  void gather_cells(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, Keep keep,
                    Candidates& out, int first_kind = 0) const;
  bool in_bounds(const Eigen::Vector3d& c) const;
  bool inside_by_slack(const Eigen::Vector3d& c) const;
  LaneMask out_of_bounds(const P& p) const;
  // The lanes (robot centres p) that are out of bounds or overlap a candidate. With
  // `any_exit`, stops at the first lane found (the mask is then only known non-empty).
  LaneMask invalid(const P& p, const Candidates& cand, bool any_exit) const;
  template <bool kBoxRobot>
  LaneMask hits(const P& p, const Candidates& cand, bool any_exit) const;
  // Sample points idx / n of a -> b (b exactly at idx = n), one per lane.
  static P samples(const Eigen::Vector3d& a, const Eigen::Vector3d& b, int n, const Lanes& idx);
  // Whether every sample 0..n of a -> b is valid (raked); the first invalid sample below
  // limit, in order (n + 1 when none).
  bool samples_valid(const Eigen::Vector3d& a, const Eigen::Vector3d& b, int n,
                     const Candidates& cand, std::uint64_t* states) const;
  int first_invalid(const Eigen::Vector3d& a, const Eigen::Vector3d& b, int n, int limit,
                    const Candidates& cand, std::uint64_t* states) const;
  // No candidate and both ends inside the bounds by more than rounding: every sample is free.
  bool free_without_samples(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                            const Candidates& cand) const;
  // The team's robot-robot checks, for the pairs whose swept boxes may meet (a bit per pair):
  // every sample keeps them apart (raked), or the first sample that does not (in order).
  std::uint32_t close_pairs(std::span<const double> a, std::span<const double> b) const;
  LaneMask team_touch(std::span<const double> a, std::span<const double> b, int n, const Lanes& idx,
                      std::uint32_t pairs) const;
  bool team_apart(std::span<const double> a, std::span<const double> b, int n,
                  std::uint64_t* states) const;
  int team_first_touch(std::span<const double> a, std::span<const double> b, int n, int limit,
                       std::uint64_t* states) const;
  // The checks shared by the team queries (sizes, resolution, team size; `who` names the
  // query in errors), and whether every robot of q is finite and inside the bounds.
  void team_checks(std::span<const double> a, std::span<const double> b, double resolution,
                   const char* who) const;
  bool team_in_bounds(std::span<const double> q) const;
  void add_cull(int kind, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);
  std::size_t kind_size(int kind) const;

  Robot robot_;
  Bounds bounds_;
  bool broad_phase_;
  Eigen::Vector3d extent_;  // robot half-extents (sphere: radius on every axis)
  std::vector<AabbObs> aabbs_;
  std::vector<kernel::ObbAxes> obb_axes_;  // box robot against rotated boxes
  std::vector<Box> obbs_;                  // sphere robot against rotated boxes
  std::vector<Sphere> spheres_;
  std::vector<Capsule> capsules_;
  std::vector<CylObs> cylinders_;
  std::array<CullBoxes, kKinds> cull_;
  Grid grid_;
};

}  // namespace ropras3::planner::motion
