// The OMPL side of bench_motion: OMPL 1.5's RRTConnect on our configuration box, range and
// collision resolution, with one of two checkers:
//  - ours: SimdChecker::valid as the state validity checker and SimdChecker::motion_valid (or
//    team_motion_valid) as the motion validator, as VAMP's OMPL integration plugs VAMP in:
//    planner against planner;
//  - FCL 0.7 (Debian's libfcl-dev): the scene's shapes in a dynamic AABB tree broad phase,
//    the robot a box or sphere collision object, OMPL's DiscreteMotionValidator at our
//    resolution: what a user of OMPL would pick instead (VAMP's baseline).
// Both reject centres outside the bounds as our checkers do. Path simplification is OMPL's
// PathSimplifier::reduceVertices with 32 attempts (ours: 32 random shortcuts and a greedy pass).
#pragma once

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/broadphase/default_broadphase_callbacks.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "planner/motion/rrt_settings.h"
#include "planner/motion/simd_checker.h"

namespace bench {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using ropras3::planner::Robot;
using ropras3::planner::RobotShape;
using ropras3::planner::Scene;

inline const double* values(const ob::State* s) {
  return s->as<ob::RealVectorStateSpace::StateType>()->values;
}

// A configuration of d coordinates as robot centres (2-D: at the robot's height).
inline Eigen::Vector3d centre(const double* q, int d, double z, int robot = 0) {
  return {q[3 * robot], q[3 * robot + 1], d == 2 ? z : q[3 * robot + 2]};
}

class SimdMotionValidator : public ob::MotionValidator {
 public:
  // `states`: where the checker counts the states it checks (as ours counts its own).
  SimdMotionValidator(const ob::SpaceInformationPtr& si,
                      const ropras3::planner::motion::SimdChecker& c, int d, double resolution,
                      std::uint64_t* states)
      : ob::MotionValidator(si), c_(c), d_(d), res_(resolution), states_(states) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = check(values(s1), values(s2));
    (ok ? valid_ : invalid_)++;
    return ok;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last) const override {
    // Not asked by RRTConnect; the plain answer with the start as the last valid state.
    const bool ok = checkMotion(s1, s2);
    if (!ok) {
      if (last.first) si_->copyState(last.first, s1);
      last.second = 0;
    }
    return ok;
  }

 private:
  bool check(const double* a, const double* b) const {
    if (d_ == 12)
      return c_.team_motion_valid(std::span<const double>(a, 12), std::span<const double>(b, 12),
                                  res_, states_);
    const double z = c_.robot().fixed_z;
    return c_.motion_valid(centre(a, d_, z), centre(b, d_, z), res_, states_);
  }
  const ropras3::planner::motion::SimdChecker& c_;
  int d_;
  double res_;
  std::uint64_t* states_;
};

// The scene in FCL: obstacles in a dynamic AABB tree, a collision object per robot.
class FclChecker {
 public:
  explicit FclChecker(const Scene& s) : robot_(s.robot), bounds_(s.bounds) {
    auto add = [&](std::shared_ptr<fcl::CollisionGeometryd> g, const Eigen::Matrix3d& rot,
                   const Eigen::Vector3d& at) {
      fcl::Transform3d tf = fcl::Transform3d::Identity();
      tf.linear() = rot;
      tf.translation() = at;
      objects_.push_back(std::make_unique<fcl::CollisionObjectd>(g, tf));
    };
    for (const auto& b : s.boxes)
      add(std::make_shared<fcl::Boxd>(2 * b.half.x(), 2 * b.half.y(), 2 * b.half.z()), b.rot,
          b.center);
    for (const auto& sp : s.spheres)
      add(std::make_shared<fcl::Sphered>(sp.radius), Eigen::Matrix3d::Identity(), sp.center);
    for (const auto& c : s.capsules) {
      const Eigen::Vector3d axis = c.p1 - c.p0;
      add(std::make_shared<fcl::Capsuled>(c.radius, axis.norm()), z_to(axis), 0.5 * (c.p0 + c.p1));
    }
    for (const auto& c : s.cylinders)
      add(std::make_shared<fcl::Cylinderd>(c.radius, 2 * c.half_length), z_to(c.axis), c.center);
    std::vector<fcl::CollisionObjectd*> raw;
    for (auto& o : objects_) raw.push_back(o.get());
    manager_.registerObjects(raw);
    manager_.setup();
    std::shared_ptr<fcl::CollisionGeometryd> shape;
    if (robot_.shape == RobotShape::Box)
      shape = std::make_shared<fcl::Boxd>(2 * robot_.half.x(), 2 * robot_.half.y(),
                                          2 * robot_.half.z());
    else
      shape = std::make_shared<fcl::Sphered>(robot_.radius);
    robot_object_ = std::make_unique<fcl::CollisionObjectd>(shape);
    extent_ =
        robot_.shape == RobotShape::Box ? robot_.half : Eigen::Vector3d::Constant(robot_.radius);
  }

  bool valid(const Eigen::Vector3d& c) const {
    const int n = robot_.dims == 2 ? 2 : 3;
    for (int i = 0; i < n; ++i)
      if (!(c[i] - extent_[i] >= bounds_.lo[i]) || !(c[i] + extent_[i] <= bounds_.hi[i]))
        return false;
    robot_object_->setTranslation(c);
    robot_object_->computeAABB();
    fcl::DefaultCollisionData<double> data;
    manager_.collide(robot_object_.get(), &data, fcl::DefaultCollisionFunction<double>);
    return !data.result.isCollision();
  }
  bool valid_team(const double* q, int count) const {
    for (int r = 0; r < count; ++r)
      if (!valid(centre(q, 3, 0, r))) return false;
    for (int r = 0; r < count; ++r)
      for (int s = r + 1; s < count; ++s) {
        const Eigen::Vector3d d = centre(q, 3, 0, r) - centre(q, 3, 0, s);
        if (robot_.shape == RobotShape::Box ? (d.array().abs() <= 2 * robot_.half.array()).all()
                                            : d.norm() <= 2 * robot_.radius)
          return false;
      }
    return true;
  }

 private:
  static Eigen::Matrix3d z_to(const Eigen::Vector3d& axis) {
    return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis.normalized())
        .toRotationMatrix();
  }
  Robot robot_;
  ropras3::planner::Bounds bounds_;
  Eigen::Vector3d extent_;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects_;
  mutable fcl::DynamicAABBTreeCollisionManagerd manager_;
  std::unique_ptr<fcl::CollisionObjectd> robot_object_;
};

// OMPL's generators seeded per run, before the clock starts, as ours is. By default every OMPL
// RNG draws its seed from one global sequence, so a query's samples depended on how many
// generators the problems recorded before it had made (a filtered run measured other OMPL
// times), and each solve after clear() seeded a new sampler's generator on the clock.
// RRTConnect samples from sampler_ (allocated in solve only when unset), the simplifier from its
// own generator.
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint32_t seed) : RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};
class SeededRrtConnect : public og::RRTConnect {
 public:
  using og::RRTConnect::RRTConnect;
  // After clear(): the next solve samples from a sampler seeded with s.
  void seed(std::uint32_t s) {
    sampler_ = std::make_shared<SeededSampler>(si_->getStateSpace().get(), s);
  }
};
class SeededSimplifier : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, std::uint32_t seed) : PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

// One scene's OMPL RRTConnect, with our SIMD checker or FCL.
struct OmplSetup {
  ob::SpaceInformationPtr si;
  std::shared_ptr<SeededRrtConnect> planner;
  std::unique_ptr<ropras3::planner::motion::SimdChecker> simd;
  std::unique_ptr<FclChecker> fcl;
  int d = 0;
  // States checked since the run began (run_ompl zeroes it): one a state-validity call, and the
  // SIMD checker's own count inside motions (whole lane rounds, as ours counts).
  std::unique_ptr<std::uint64_t> states = std::make_unique<std::uint64_t>(0);

  OmplSetup(const Scene& scene, int dims, const ropras3::planner::motion::RrtSettings& rs,
            bool use_fcl)
      : d(dims) {
    auto space = std::make_shared<ob::RealVectorStateSpace>(d);
    ob::RealVectorBounds bounds(d);
    const Robot& robot = scene.robot;
    const Eigen::Vector3d ext =
        robot.shape == RobotShape::Box ? robot.half : Eigen::Vector3d::Constant(robot.radius);
    for (int k = 0; k < d; ++k) {
      const int axis = d == 2 ? k : k % 3;
      bounds.setLow(k, scene.bounds.lo[axis] + ext[axis]);
      bounds.setHigh(k, scene.bounds.hi[axis] - ext[axis]);
    }
    space->setBounds(bounds);
    si = std::make_shared<ob::SpaceInformation>(space);
    const double z = robot.fixed_z;
    const int dd = d;
    if (use_fcl) {
      fcl = std::make_unique<FclChecker>(scene);
      const FclChecker* c = fcl.get();
      const int count = robot.count;
      std::uint64_t* n = states.get();
      si->setStateValidityChecker([c, dd, z, count, n](const ob::State* st) {
        ++*n;
        const double* v = values(st);
        return dd == 12 ? c->valid_team(v, count) : c->valid(centre(v, dd, z));
      });
      si->setStateValidityCheckingResolution(rs.resolution / space->getMaximumExtent());
    } else {
      simd = std::make_unique<ropras3::planner::motion::SimdChecker>(scene);
      const ropras3::planner::motion::SimdChecker* c = simd.get();
      std::uint64_t* n = states.get();
      si->setStateValidityChecker([c, dd, z, n](const ob::State* st) {
        ++*n;
        const double* v = values(st);
        return dd == 12 ? c->team_valid(std::span<const double>(v, 12))
                        : c->valid(centre(v, dd, z));
      });
      si->setMotionValidator(
          std::make_shared<SimdMotionValidator>(si, *c, d, rs.resolution, states.get()));
    }
    si->setup();
    planner = std::make_shared<SeededRrtConnect>(si);
    planner->setRange(rs.range);
  }
};

}  // namespace bench
