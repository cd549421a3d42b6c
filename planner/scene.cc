#include "planner/scene.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

namespace ropras3::planner {

double TaskParams::extra_or(const std::string& name, double fallback, double lo, double hi,
                            bool whole) const {
  const auto it = extra.find(name);
  if (it == extra.end()) return fallback;
  const double v = it->second;
  if (!(v >= lo && v <= hi) || (whole && v != std::floor(v)))
    throw std::invalid_argument(fmt::format("custom numeric '{}' = {}: must be {}in [{}, {}]", name,
                                            v, whole ? "a whole number " : "", lo, hi));
  return v;
}

bool Region::contains(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d local = rot.transpose() * (p - center);
  switch (shape) {
    case RegionShape::Box:
      return (local.array().abs() <= half.array()).all();
    case RegionShape::Sphere:
      return local.squaredNorm() <= half.x() * half.x();
    case RegionShape::Cylinder:
      return std::abs(local.z()) <= half.z() &&
             local.head<2>().squaredNorm() <= half.x() * half.x();
  }
  return false;
}

std::vector<const Region*> Scene::regions_of(RegionKind kind) const {
  std::vector<const Region*> out;
  for (const Region& r : regions)
    if (r.kind == kind) out.push_back(&r);
  return out;
}

const char* to_string(RegionKind kind) {
  switch (kind) {
    case RegionKind::Landmark:
      return "landmark";
    case RegionKind::Danger:
      return "danger";
    case RegionKind::Goal:
      return "goal";
    case RegionKind::Spawn:
      return "spawn";
    case RegionKind::Light:
      return "light";
  }
  return "?";
}

}  // namespace ropras3::planner
