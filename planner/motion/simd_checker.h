// SimdChecker: the validity checks of ScalarChecker, evaluated for kLanes robot centres at
// once (one configuration per SIMD lane, struct of arrays), with a SIMD broad phase over the
// obstacles and VAMP-style raked motion validation. It makes exactly the scalar checker's
// decisions (the overlap kernels are shared, see kernels.h) and is immutable after
// construction, so any number of threads may use one instance.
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
  // broad phase every obstacle is tested (the benchmark's comparison; same answers).
  explicit SimdChecker(const Scene& scene, bool broad_phase = true);

  // One robot centred at c (2-D robots: c.z() = robot.fixed_z), as ScalarChecker::valid.
  bool valid(const Eigen::Vector3d& c) const;
  // Checks n centres given as coordinate arrays; out[i] = valid(centre i).
  void valid_many(const double* xs, const double* ys, const double* zs, std::size_t n,
                  bool* out) const;
  // The straight motion a -> b at the scalar checker's sample points (ends included), checked
  // kLanes points at a time: the lanes start spread along the edge and step back together, so
  // a collision anywhere on the edge is usually found in the first rounds. Adds the number of
  // states checked to *states when given. Throws std::invalid_argument if resolution <= 0.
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
  // The straight team motion a -> b, sampled as ScalarChecker::team_motion_valid.
  bool team_motion_valid(std::span<const double> a, std::span<const double> b, double resolution,
                         std::uint64_t* states = nullptr) const;

  const Robot& robot() const { return robot_; }

  // The broad phase's candidates for one query box (indices per obstacle kind). Public so the
  // benchmark can switch it off; callers normally never see it.
  static constexpr int kKinds =
      5;  // axis-aligned boxes, rotated boxes, spheres, capsules, cylinders
  struct Candidates {
    static constexpr int kCapacity = 384;
    std::array<std::uint32_t, kCapacity> index;
    std::array<int, kKinds + 1> begin{};
    std::array<bool, kKinds> all{};  // true: too many to list, test every obstacle of the kind
  };
  // Obstacles that may touch a robot centred anywhere in [lo, hi]; `cull` false lists all.
  void gather(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, Candidates& out,
              bool cull = true) const;
  // The lanes (robot centres p) that are out of bounds or overlap a candidate. With
  // `any_exit`, stops at the first lane found (the mask is then only known non-empty).
  LaneMask invalid(const kernel::P3<Lanes>& p, const Candidates& cand, bool any_exit) const;

 private:
  struct AabbObs {
    Eigen::Vector3d center, limit;  // |p - center| <= limit overlaps (robot extents included)
  };
  struct CylObs {
    Cylinder cyl;
    int aligned_axis;
  };
  // Inflated world bounding boxes of one kind of obstacle, padded to whole SIMD vectors.
  struct CullBoxes {
    std::array<std::vector<double>, 3> lo, hi;
    std::size_t count = 0;
    void add(const Eigen::Vector3d& l, const Eigen::Vector3d& h);
    void pad();
  };

  LaneMask out_of_bounds(const kernel::P3<Lanes>& p) const;
  LaneMask team_invalid(std::span<const double> a, std::span<const double> b, int n,
                        const Lanes& idx, const Candidates* cand) const;
  // The checks shared by the team motion queries (sizes, resolution, team size; `who` names
  // the query in errors); gathers each robot's obstacle candidates over its swept box and
  // returns the number of resolution steps from a to b.
  int team_segments(std::span<const double> a, std::span<const double> b, double resolution,
                    const char* who, Candidates* cand) const;
  template <bool kBoxRobot>
  LaneMask hits(const kernel::P3<Lanes>& p, const Candidates& cand, bool any_exit) const;
  void add_cull(int kind, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);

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
};

}  // namespace ropras3::planner::motion
