#include "planner/pomdp/region_set.h"

#include <cmath>
#include <limits>
#include <utility>

namespace ropras3::planner::pomdp {

namespace stdx = std::experimental;

RegionSet::RegionSet(std::vector<const Region*> regions, bool planar)
    : regions_(std::move(regions)), planar_(planar) {
  const std::size_t n = (regions_.size() + kW - 1) / kW * kW;
  const float inf = std::numeric_limits<float>::infinity();
  for (int a = 0; a < 3; ++a) {
    lo_[a].assign(n, inf);
    hi_[a].assign(n, -inf);
  }
  for (std::size_t i = 0; i < regions_.size(); ++i) {
    const Region& r = *regions_[i];
    // The region in its own frame lies in [-e, e] (a sphere's and a cylinder's radius on both
    // radial axes); its world box is |rot| e about the centre, grown by far more than the exact
    // test's rounding, then rounded outwards to floats (rounding is monotone, so a point inside
    // the double box rounds to a float inside the float box).
    Eigen::Vector3d e = r.half;
    if (r.shape == RegionShape::Sphere) e = Eigen::Vector3d::Constant(r.half.x());
    if (r.shape == RegionShape::Cylinder) e = {r.half.x(), r.half.x(), r.half.z()};
    Eigen::Vector3d reach = r.rot.cwiseAbs() * e;
    reach.array() += 1e-9 * (1 + r.center.cwiseAbs().maxCoeff() + e.maxCoeff());
    for (int a = 0; a < 3; ++a) {
      lo_[a][i] = std::nextafter(float(r.center[a] - reach[a]), -inf);
      hi_[a][i] = std::nextafter(float(r.center[a] + reach[a]), inf);
    }
  }
}

bool RegionSet::scan(const Eigen::Vector3d& p) const {
  const float x = float(p.x()), y = float(p.y()), z = float(p.z());
  // The arrays' addresses read once, the index kept in a register (a lambda capturing it by
  // reference kept it on the stack, and every vector's address was reloaded each round).
  const float *lx = lo_[0].data(), *ly = lo_[1].data(), *lz = lo_[2].data();
  const float *hx = hi_[0].data(), *hy = hi_[1].data(), *hz = hi_[2].data();
  const std::size_t n = lo_[0].size();
  const bool planar = planar_;
  for (std::size_t j = 0; j < n; j += kW) {
    constexpr auto kAligned = stdx::element_aligned;
    // Comparisons that hold, so a NaN coordinate is in no box. In the plane a point takes each
    // region's own height, which its box always holds.
    auto in = FLanes(lx + j, kAligned) <= x && FLanes(hx + j, kAligned) >= x &&
              FLanes(ly + j, kAligned) <= y && FLanes(hy + j, kAligned) >= y;
    if (!planar) in = in && FLanes(lz + j, kAligned) <= z && FLanes(hz + j, kAligned) >= z;
    if (stdx::none_of(in)) continue;
    for (int k = 0; k < kW; ++k) {
      if (!in[k]) continue;
      const Region& r = *regions_[j + std::size_t(k)];
      Eigen::Vector3d q = p;
      if (planar) q.z() = r.center.z();
      if (r.contains(q)) return true;
    }
  }
  return false;
}

}  // namespace ropras3::planner::pomdp
