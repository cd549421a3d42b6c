// DistanceField: the number of primitive moves from any lattice node to the nearest goal.
//
// Computed once per world (multi-source breadth-first search over the move lattice) and
// then shared read-only by every solver thread: it gives the leaf value of long-horizon
// navigation problems (the goal reward discounted by the moves still to make) and the
// distance sampling heuristic's notion of "near".
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "planner/scene.h"

namespace ropras3::planner::heuristics {

class DistanceField {
 public:
  using MoveValid = std::function<bool(const Eigen::Vector3d& from, const Eigen::Vector3d& to)>;

  // Lattice of spacing scene.params.step_size through `anchor` (e.g. a spawn point), covering
  // scene.bounds, 2-D (z fixed at anchor.z()) when scene.robot.dims == 2, else 3-D. Multi-source
  // BFS from every lattice node inside a goal region; edges are primitive moves for which
  // move_valid(from, to) holds (and whose ends are in bounds). Throws std::invalid_argument on
  // a non-positive step size, an anchor outside the bounds or an empty lattice.
  //
  // fill_valid (optional) gives the nodes move_valid leaves unreached a distance of their own:
  // a second pass continues the search into them along moves fill_valid allows, in order of
  // distance. The kit passes the keep-out space (danger zones grown by a step) as move_valid
  // and the danger-free space as fill_valid, so a cell in the keep-out band beside a danger
  // zone is worth its moves out of the band and on to the goal instead of "unreachable".
  DistanceField(const Scene& scene, const Eigen::Vector3d& anchor, const MoveValid& move_valid,
                const MoveValid& fill_valid = {});

  // The moves to a goal by way of one of `regions` (e.g. landmarks, to localise on the way):
  // for each node, the fewest moves to some node inside such a region plus that node's moves
  // to the goal in `to_goal`, whose lattice it shares. Same move_valid/fill_valid rules as the
  // constructor's (the moves to the region); unreachable nodes (or no region): +infinity.
  static DistanceField through(const Scene& scene, const std::vector<const Region*>& regions,
                               const DistanceField& to_goal, const MoveValid& move_valid,
                               const MoveValid& fill_valid = {});

  // Moves from the lattice node nearest p to the nearest goal; +infinity if unreachable.
  // Points outside the bounds are clamped to the nearest lattice node inside them.
  double moves_to_goal(const Eigen::Vector3d& p) const;

  // The lattice node nearest p (clamped to the lattice), in world coordinates.
  Eigen::Vector3d nearest_node(const Eigen::Vector3d& p) const;

  // How many lattice nodes reach a goal; 0 means no goal is reachable from anywhere.
  std::size_t reachable_nodes() const { return reachable_; }
  // Lattice extent per axis (z is 1 in 2-D).
  Eigen::Vector3i shape() const { return n_; }

 private:
  DistanceField() = default;
  // Fills moves_ from `seeds` (lattice cells with their starting distances) by the rules
  // described at the constructor; sets reachable_.
  void search(const std::vector<std::pair<Eigen::Vector3i, std::int32_t>>& seeds, int axes,
              const MoveValid& move_valid, const MoveValid& fill_valid);
  std::size_t index(const Eigen::Vector3i& c) const {
    return (std::size_t(c.z()) * n_.y() + c.y()) * n_.x() + c.x();
  }
  Eigen::Vector3d position(const Eigen::Vector3i& c) const {
    return origin_ + step_ * c.cast<double>();
  }
  Eigen::Vector3i cell_of(const Eigen::Vector3d& p) const;

  Eigen::Vector3d origin_;  // world position of lattice cell (0, 0, 0)
  double step_ = 1;
  Eigen::Vector3i n_ = Eigen::Vector3i::Ones();
  std::vector<std::int32_t> moves_;  // -1: no goal reachable
  std::size_t reachable_ = 0;
};

}  // namespace ropras3::planner::heuristics
