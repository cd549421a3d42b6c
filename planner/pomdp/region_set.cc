#include "planner/pomdp/region_set.h"

#include <utility>

namespace ropras3::planner::pomdp {

RegionSet::RegionSet(std::vector<const Region*> regions, bool planar)
    : regions_(std::move(regions)), planar_(planar) {
  for (const Region* r : regions_) {
    // The region in its own frame lies in [-e, e] (a sphere's and a cylinder's radius on both
    // radial axes); its world box is |rot| e about the centre.
    Eigen::Vector3d e = r->half;
    if (r->shape == RegionShape::Sphere) e = Eigen::Vector3d::Constant(r->half.x());
    if (r->shape == RegionShape::Cylinder) e = {r->half.x(), r->half.x(), r->half.z()};
    Eigen::Vector3d reach = r->rot.cwiseAbs() * e;
    // Far more than the exact test's rounding (a few ulps of the coordinates involved).
    const double slack = 1e-9 * (1 + r->center.cwiseAbs().maxCoeff() + e.maxCoeff());
    reach.array() += slack;
    lo_.push_back(r->center - reach);
    hi_.push_back(r->center + reach);
  }
}

bool RegionSet::contains(const Eigen::Vector3d& p) const {
  for (std::size_t i = 0; i < regions_.size(); ++i) {
    const Region& r = *regions_[i];
    Eigen::Vector3d q = p;
    if (planar_) q.z() = r.center.z();
    const Eigen::Vector3d& lo = lo_[i];
    const Eigen::Vector3d& hi = hi_[i];
    // Written as the comparisons that hold, so a NaN coordinate is never inside.
    if (!(q.x() >= lo.x() && q.x() <= hi.x() && q.y() >= lo.y() && q.y() <= hi.y() &&
          q.z() >= lo.z() && q.z() <= hi.z()))
      continue;
    if (r.contains(q)) return true;
  }
  return false;
}

}  // namespace ropras3::planner::pomdp
