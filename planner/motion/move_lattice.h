// MoveLattice: the scene's move lattice as a graph, built once: the robot centres the primitive
// moves reach (the first spawn plus whole steps of step_size along each axis; 2-D robots at
// robot.fixed_z), which of them are free, which cardinal moves between them are free, and the
// connected components. The POMDP's robot only ever moves on this lattice, so it is the truth
// about what a macro action can reach. The reference planner uses it twice: a query whose start
// and goal lie in different components fails at once (RRT-Connect would spend its whole cap on
// it), and a query RRT-Connect gives up on takes the lattice's fewest-moves path instead.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "planner/motion/simd_checker.h"
#include "planner/scene.h"

namespace ropras3::planner::motion {

class MoveLattice {
 public:
  static constexpr std::size_t kMaxNodes = std::size_t(1) << 21;

  MoveLattice() = default;  // unusable
  // Checks nodes and moves with `checker` at `resolution` (the checker must outlive this).
  // Unusable when the scene has no positive step_size or the lattice would have more than
  // kMaxNodes nodes.
  MoveLattice(const SimdChecker& checker, const Scene& scene, double resolution);

  bool usable() const { return !comp_.empty(); }
  int nodes() const { return int(comp_.size()); }
  int free_nodes() const { return free_nodes_; }
  int components() const { return components_; }
  Eigen::Vector3d position(int node) const;
  // The free nodes at the corners of p's lattice cell (p itself when it is a node) that a free
  // straight motion joins to p; returns how many (at most 8) were written to out.
  int attach(const Eigen::Vector3d& p, std::array<int, 8>& out) const;
  // The component of every free corner of p's lattice cell when they all share one (no motion
  // is checked), else -1: then attach() says which corners p really reaches.
  int corner_component(const Eigen::Vector3d& p) const;
  int component(int node) const { return comp_[std::size_t(node)]; }
  // Whether some node of `a` shares a component with some node of `b`.
  bool connected(std::span<const int> a, std::span<const int> b) const;

  // Per-thread scratch of shortest(): stamped so that nothing is cleared between queries.
  struct Scratch {
    std::vector<int> parent, queue;
    std::vector<std::uint32_t> seen;
    std::uint32_t epoch = 0;
  };
  // The fewest-moves path from any node of `from` to any of `to` (breadth first over the free
  // moves), its nodes written to `path` from the first; false when there is none.
  bool shortest(std::span<const int> from, std::span<const int> to, Scratch& scratch,
                std::vector<int>& path) const;

 private:
  int index(const std::array<int, 3>& i) const { return (i[2] * n_[1] + i[1]) * n_[0] + i[0]; }
  std::array<int, 3> coords(int node) const;
  bool cell_of(const Eigen::Vector3d& p, std::array<int, 3>& base) const;
  // The indices of the cell corners of `base` that lie in the grid (at most 2^dims).
  int corners_in_grid(const std::array<int, 3>& base, std::array<int, 8>& out) const;

  const SimdChecker* checker_ = nullptr;
  double resolution_ = 0;
  int dims_ = 0;
  double step_ = 0;
  double fixed_z_ = 0;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();  // position of node (0, 0, 0)
  std::array<int, 3> n_{1, 1, 1};
  std::vector<std::uint8_t> moves_;  // bit 2 * axis + (sign > 0): that move from the node is free
  std::vector<int> comp_;            // component of each node, -1 where the node is not free
  int free_nodes_ = 0, components_ = 0;
};

}  // namespace ropras3::planner::motion
