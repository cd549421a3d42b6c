// RegionSet: whether a point lies in any of a list of regions, asked once or more per simulated
// step (danger zones, goals, landmarks). A world has tens of them (Random3D #1: 16 danger zones
// and 24 landmarks), and testing each exactly (a rotation into its frame) was a quarter of a
// plan's time there. So the regions' world-axis bounding boxes are tested first, a SIMD vector
// of float boxes at a time (rounded outwards: a point inside a region is inside its float box),
// and only a box that holds the point runs the exact Region::contains. The answers are
// rules::in_any's.
#pragma once

#include <Eigen/Core>
#include <array>
#include <experimental/simd>
#include <vector>

#include "planner/scene.h"

namespace ropras3::planner::pomdp {

class RegionSet {
 public:
  RegionSet() = default;
  // planar: test in the plane, as rules::in_any (the point moved to each region's own height).
  // The regions must outlive the set.
  RegionSet(std::vector<const Region*> regions, bool planar);

  // Inline for the empty set (Light-Dark's dangers, every step): no call, no scan.
  bool contains(const Eigen::Vector3d& p) const { return !regions_.empty() && scan(p); }
  bool empty() const { return regions_.empty(); }
  const std::vector<const Region*>& regions() const { return regions_; }

 private:
  bool scan(const Eigen::Vector3d& p) const;  // contains() of a set with regions
  using FLanes = std::experimental::native_simd<float>;
  static constexpr int kW = int(FLanes::size());
  std::vector<const Region*> regions_;
  // The boxes' lower and upper corners, coordinate by coordinate, padded to whole vectors
  // with empty boxes (lo > hi).
  std::array<std::vector<float>, 3> lo_, hi_;
  bool planar_ = false;
};

}  // namespace ropras3::planner::pomdp
