// SimdChecker: the validity checks of ScalarChecker, evaluated kLanes robot centres at once
// (one configuration per SIMD lane, struct of arrays), with a broad phase built once per scene
// and VAMP-style raked motion validation. It makes exactly the scalar checker's decisions (the
// overlap kernels are shared, see kernels.h) and is immutable after construction, so any number
// of threads may use one instance.
//
// The broad phase is a bounding-volume tree built once over the obstacles' bounding boxes grown
// by the robot's extent: 8 children per node on AVX2 (16 on AVX-512), tested as one vector of
// floats (a slab test for a motion's segment of robot centres, a box test for states), the
// obstacles it reaches then tested exactly in double. A motion keeps the obstacles
// whose grown box its segment crosses; with none left and both ends inside the bounds it is
// free without sampling. The tree is conservative (boxes grow by more than rounding can move a
// sample point), so it never changes an answer.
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
  // The broad phase: none (every obstacle tested at every sample: the benchmark's comparison),
  // the bounding-volume tree, or a uniform grid of cells over the bounds, each listing the
  // obstacles its cell may meet in blocks of kFanout float boxes (the tree's leaves without the
  // tree: a query reads the blocks of the cells its box covers). All three give the same
  // answers. Grid asks for the grid where it pays and fits (kGridMinItems to kGridItems
  // obstacles the robot can reach, at most kGridCells cells) and takes the tree otherwise.
  enum class BroadPhase { None, Tree, Grid };
  static constexpr int kGridMinItems = 96;
  static constexpr int kGridItems = 8192;
  static constexpr int kGridCells = 32768;
  // Throws std::invalid_argument naming the field when the robot is unusable.
  explicit SimdChecker(const Scene& scene, BroadPhase broad_phase = BroadPhase::Grid);
  SimdChecker(const Scene& scene, bool broad_phase)
      : SimdChecker(scene, broad_phase ? BroadPhase::Grid : BroadPhase::None) {}
  BroadPhase broad_phase() const { return mode_; }

  // One robot centred at c (2-D robots: c.z() = robot.fixed_z), as ScalarChecker::valid.
  // Non-finite coordinates are invalid.
  bool valid(const Eigen::Vector3d& c) const;
  // Checks n centres given as coordinate arrays; out[i] = valid(centre i). kLanes centres a
  // round, one per lane (see the .cc), so neighbouring centres (a lattice's rows, a particle
  // cloud) are cheapest; centres spread over a crowded map fall back to valid() one by one.
  void valid_many(const double* xs, const double* ys, const double* zs, std::size_t n,
                  bool* out) const;
  // valid_many tests every obstacle at once in scenes of at most kBatchAll obstacles (in float
  // lanes, twice kLanes states a round, when every obstacle is a box, a sphere or an
  // axis-aligned cylinder: FloatBatch below), and in larger ones the broad phase's obstacles of
  // a round's box when at most kBatchPerState per state of the round.
  static constexpr std::size_t kBatchAll = 64;
  static constexpr int kBatchPerState = 2;
  // An obstacle that blocked a motion (the one motion_valid's probe hit; kind < 0: none), for
  // a caller to try first on its next motions from nearby (the planner keeps one a tree node).
  struct Witness {
    int kind = -1;
    std::uint32_t index = 0;
  };
  // The straight motion a -> b at the scalar checker's sample points (ends included), checked
  // kLanes points at a time: the lanes start spread along the edge and step back together, so
  // a collision anywhere on the edge is usually found in the first rounds. Adds the number of
  // states checked to *states when given. Throws std::invalid_argument if resolution <= 0 (or
  // so small that the motion would need more than 2^30 samples); a non-finite end is invalid.
  // With `blocked`, the obstacle is recorded there when a probe finds the motion invalid (else
  // *blocked is left as it was).
  bool motion_valid(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double resolution,
                    std::uint64_t* states = nullptr, Witness* blocked = nullptr) const;
  // Whether the witness's obstacle surely blocks a -> b: one of motion_valid's sample points
  // (the one nearest the middle of the segment's stretch through the obstacle's grown box)
  // overlaps it, by the exact kernel, so motion_valid would say invalid. False says nothing (and
  // is the answer for a witness this checker has no such obstacle for).
  bool witness_blocks(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double resolution,
                      const Witness& w, std::uint64_t* states = nullptr) const;
  // motion_valid with the obstacles of `recent` tried first, in order (witness_blocks each, the
  // motion's sample count computed once for all; kind < 0: an empty slot). `recent` is kept in
  // the order of last use: a witness that blocks moves first, and an obstacle a probe hit is
  // put first, the others after it (the last dropped). The verdict is motion_valid's.
  // `segments`: the motion's sample count, motion_segments(|b - a|, resolution), when the caller
  // knows it without the square root (RRT-Connect's steps of its full range:
  // full_step_segments in rrt_connect.h); -1: computed here when needed. Another count samples
  // other points.
  bool motion_valid_recent(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double resolution,
                           std::span<Witness> recent, std::uint64_t* states = nullptr,
                           int segments = -1) const;
  // Whether every robot centre in the box [lo, hi] (a 2-D robot's z ignored) is surely valid:
  // inside the bounds by more than rounding, and no obstacle's grown box meets the box grown by
  // that rounding. Then every motion between two points of the box is valid at any resolution.
  // False when not known without samples (an obstacle near, the bounds near, no broad phase).
  bool box_clear(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) const;
  // How many of the motions points[0] -> points[1] -> ... are valid, counted from the first
  // up to the first invalid one (points.size() - 1 when all are): each motion's answer is
  // motion_valid's, with one broad-phase query for the whole chain's box instead of one a
  // motion (a macro action's short steps).
  int chain_valid_prefix(std::span<const Eigen::Vector3d> points, double resolution) const;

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
  // Nodes of the bounding-volume tree (0 without obstacles or without the broad phase).
  int tree_nodes() const { return int(bvh_.size()); }
  // Cells of the grid (0 when the tree or no broad phase is used).
  int grid_cells() const { return mode_ == BroadPhase::Grid ? int(grid_.first.size()) - 1 : 0; }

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
  // A node of the bounding-volume tree: one SIMD vector of floats' worth of child boxes (8 on
  // AVX2, 16 on AVX-512) as coordinate arrays, rounded outwards and grown by more than float
  // rounding of the tests can move them (empty slots have lo > hi), and what each child is: an
  // inner node (> 0) or an obstacle, ~(kind << 28 | index).
  static constexpr int kFanout = int(stdx::native_simd<float>::size());
  struct BvhNode {
    alignas(64) std::array<std::array<float, kFanout>, 3> lo, hi;
    std::array<std::int32_t, kFanout> child;
  };
  using P = kernel::P3<Lanes>;

  // The grid's cells: cell coordinates of a point along each axis, monotone in the point (an
  // obstacle listed in the cells of its grown box's corners' range is in the cell of every
  // point inside that box, whatever the rounding), clamped to the grid.
  struct Grid {
    Eigen::Vector3d origin = Eigen::Vector3d::Zero(), inv = Eigen::Vector3d::Zero();
    std::array<int, 3> n{1, 1, 1};
    std::vector<int> first;  // cell c's blocks: [first[c], first[c + 1]), c = x + n0 (y + n1 z)
    std::vector<BvhNode> blocks;  // kFanout obstacles each (empty slots: lo > hi)
    // Cells of slack: more than slack() of any point in the grid, in cell units (a segment's
    // query box grown by it after the transform, off the critical path of the arithmetic).
    Eigen::Vector3d pad = Eigen::Vector3d::Zero();
    int coord(double v, int axis, double offset = 0) const;
  };
  void build_bvh();
  bool build_grid();
  static void group_by_kind(const std::array<std::uint32_t, Candidates::kCapacity>& found,
                            const std::array<int, kKinds>& count, int n, Candidates& out);
  // Every obstacle in the blocks of the cells covering [lo, hi] that hit_mask accepts, once.
  // What a broad phase's keep(kind, index) says of an obstacle it reached: leave it out, list
  // it, or stop (the query is decided: a probe hit).
  enum class Take { Drop, Keep, Stop };
  // Both return true when keep stopped them (`out` is then incomplete).
  // `grow`: the cells of [lo, hi] grown by slack() on every side (Grid::pad).
  template <class HitMask, class Keep>
  bool grid_collect(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, HitMask hit_mask,
                    Keep keep, Candidates& out, int first_kind, bool grow = false) const;
  int build_node(std::vector<std::uint32_t>& items, int lo, int hi);
  void set_slot(std::vector<BvhNode>& nodes, int id, int k, std::int32_t child, int a, int b,
                const std::vector<std::uint32_t>& items) const;
  const Eigen::Vector3d& item_lo(std::uint32_t item) const;
  const Eigen::Vector3d& item_hi(std::uint32_t item) const;
  // Every obstacle whose grown box hit_mask accepts (kFanout child boxes at once), by kind;
  // keep(kind, index) refines the leaves (exact double tests).
  template <class HitMask, class Keep>
  bool traverse(HitMask hit_mask, Keep keep, Candidates& out, int first_kind) const;
  // The obstacles whose grown boxes meet [lo, hi], in `out`; with stop_at_first, true at the
  // first such obstacle (`out` is then incomplete).
  bool gather_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, Candidates& out,
                  int first_kind, bool stop_at_first = false) const;
  bool flat_aabb_hit(const Eigen::Vector3d& c) const;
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
  // A motion's n (motion_segments of its length), computed when first asked: its square root
  // and division lie on no path to a verdict the broad phase gives alone (no candidate: free
  // without samples), and held nearly half of motion_valid's own time (Drone Tag, Random3D).
  struct LazySegments {
    const Eigen::Vector3d& a;
    const Eigen::Vector3d& b;
    double resolution;
    const char* who;
    int n = -1;
    Witness* hit = nullptr;  // where a probe's hit is recorded, when asked
    int get();               // n, computed at the first call
  };
  // witness_blocks with the motion's n (computed only when the segment meets the box).
  bool witness_hits(const Eigen::Vector3d& a, const Eigen::Vector3d& b, LazySegments& n,
                    const Witness& w, std::uint64_t* states) const;
  // motion_valid past its argument checks, with its n.
  bool motion_valid_checked(const Eigen::Vector3d& a, const Eigen::Vector3d& b, LazySegments& n,
                            std::uint64_t* states) const;
  // With `probe` (its n), each candidate is probed as found (see the .cc).
  bool collect_segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, LazySegments* probe,
                       Candidates& out, std::uint64_t* states) const;
  // Whether one well-chosen sample of a -> b (n segments) hits obstacle i of a kind, whose
  // grown box the segment crosses over parameters [t0, t1] (see the .cc).
  bool probe_one(const Eigen::Vector3d& a, const Eigen::Vector3d& b, int n, int kind,
                 std::uint32_t i, double t0, double t1, std::uint64_t* states) const;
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
  bool reachable(int kind, std::size_t index) const;

  Robot robot_;
  Bounds bounds_;
  BroadPhase mode_;
  bool broad_phase_;
  Eigen::Vector3d extent_;               // robot half-extents (sphere: radius on every axis)
  Eigen::Vector3d inner_lo_, inner_hi_;  // centres inside these are inside_by_slack
  std::vector<AabbObs> aabbs_;
  std::vector<kernel::ObbAxes> obb_axes_;  // box robot against rotated boxes
  std::vector<Box> obbs_;                  // sphere robot against rotated boxes
  std::vector<Sphere> spheres_;
  std::vector<Capsule> capsules_;
  std::vector<CylObs> cylinders_;
  std::array<CullBoxes, kKinds> cull_;
  std::vector<BvhNode> bvh_;
  Grid grid_;
  std::array<std::uint32_t, kKinds + 1> dense_first_{};  // an obstacle's number across kinds
  // valid()'s flat float scan of the axis-aligned boxes (scenes with at most kFlatStates of
  // them): centre x, y, z and limit x, y, z, padded to whole float vectors.
  static constexpr std::size_t kFlatStates = 128;
  std::array<std::vector<float>, 6> flat_;
  float flat_margin_ = 0;
  int first_kind_ = 0;  // valid()'s tree queries skip the kinds below (scanned flat)
  bool others_ = true;  // obstacles of a kind other than axis-aligned boxes exist

  // valid_many's float rounds, in scenes of at most kBatchAll reachable obstacles that are all
  // boxes, spheres or axis-aligned cylinders: FLanes::size() states a round (twice kLanes),
  // each classified in floats, with a margin beyond what their rounding can move the answer, as
  // surely valid, surely invalid, or too close to tell, which valid() then decides; the answers
  // are valid()'s. Every such obstacle is one shape to floats:
  // the excesses g = |p - c| - l along its three axes (a cylinder's two radial ones replaced by
  // the distance from its axis less its radius; a rotated box's measured in its own frame)
  // overlap the robot when the sum of max(0, g)^2 is at most rho^2 (rho = 0, a box robot
  // against a box: when every g <= 0). A box robot against a cylinder overlaps when the axial
  // excess is at most 0 and the two radial box excesses' squares sum to at most rho^2; against
  // a rotated box, when none of the 15 separating axes separates them (FloatSat).
  struct FloatObstacle {
    std::array<float, 3> c, l;   // centre; limits (a cylinder: l[axis] its half-length)
    int axis = -1;               // -1: a box or sphere; k: a cylinder along world axis k
    bool rotated = false;        // a rotated box: its frame's axes are the columns of rot
    bool box_robot = false;      // a cylinder against a box robot (l: the robot's half-extents,
                                 // l[axis] plus the half-length; rho the radius)
    std::array<float, 9> rot{};  // column-major
    float rho = 0;
    float hit_below = 0;   // float_below((rho - 2 margin)^2): sums under it surely overlap
    float miss_above = 0;  // float_above((rho + 2 margin)^2): sums over it surely do not
  };
  // A box robot against a rotated box (kernel::aabb_obb_overlap): separated along axis k when
  // |axis[k] . (p - c)| > limit[k]. Only the `axes` of the 15 that can separate a robot inside
  // the bounds are kept (a box turned about z has cross axes of length 0 or of rounding noise,
  // whose tiny limits floats could never tell from 0).
  struct FloatSat {
    std::array<float, 3> c;
    std::array<std::array<float, 3>, 15> axis;
    std::array<float, 15> limit;
    int axes = 0;
  };
  struct FloatBatch {
    bool usable = false;
    std::array<float, 3> in_lo{}, in_hi{};    // every coordinate inside: surely in bounds
    std::array<float, 3> out_lo{}, out_hi{};  // any coordinate outside (or NaN): surely out
    // A 2-D robot's z (not bounded) is trusted to floats in [z_lo, z_hi], the bounds' z range
    // grown by the robot's extent and a metre, and left to valid() outside it.
    float z_lo = 0, z_hi = 0;
    float margin = 0;
    std::vector<FloatObstacle> obstacles;
    std::vector<FloatSat> sat;  // a box robot's rotated boxes
  };
  void build_float_batch();
  void valid_many_float(const double* xs, const double* ys, const double* zs, std::size_t n,
                        bool* out) const;
  FloatBatch batch_;
};

}  // namespace ropras3::planner::motion
