// The seeded Random3D generator (SCENARIOS.md): uniformly random obstacle boxes, landmarks,
// danger zones and a goal in [0, 50]^2 x [0, 6], the spawn at the centre.
#include <fmt/format.h>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "planner/heuristics/distance_field.h"
#include "planner/random.h"
#include "sim/worldgen/worldgen.h"

namespace ropras3::sim::worldgen {
namespace {

// The lattice: cells are unit cubes centred on integer points (0..50, 0..50, 0..6); z = 0 is
// blocked by the floor (the robot's 0.25 m box would cut it). Obstacles fill whole cells.
constexpr int kNx = 51, kNy = 51, kNz = 7;
const Eigen::Vector3d kSpawn(25, 25, 3);

struct CellBox {  // cells lo..hi inclusive
  Eigen::Vector3i lo, hi;
  Eigen::Vector3d center() const { return (lo + hi).cast<double>() / 2; }
  Eigen::Vector3d half() const {
    return (hi - lo).cast<double>() / 2 + Eigen::Vector3d::Constant(0.5);
  }
  bool contains(const Eigen::Vector3i& c) const {
    return (c.array() >= lo.array()).all() && (c.array() <= hi.array()).all();
  }
};

class Grid {
 public:
  Grid() : blocked_(std::size_t(kNx) * kNy * kNz, false) {
    for (int x = 0; x < kNx; ++x)
      for (int y = 0; y < kNy; ++y) set({x, y, 0});
  }
  static bool inside(const Eigen::Vector3i& c) {
    return c.x() >= 0 && c.y() >= 0 && c.z() >= 0 && c.x() < kNx && c.y() < kNy && c.z() < kNz;
  }
  bool blocked(const Eigen::Vector3i& c) const { return !inside(c) || blocked_[index(c)]; }
  void set(const Eigen::Vector3i& c) {
    if (inside(c)) blocked_[index(c)] = true;
  }
  void fill(const CellBox& b) {
    for (int x = b.lo.x(); x <= b.hi.x(); ++x)
      for (int y = b.lo.y(); y <= b.hi.y(); ++y)
        for (int z = b.lo.z(); z <= b.hi.z(); ++z) set({x, y, z});
  }

 private:
  static std::size_t index(const Eigen::Vector3i& c) {
    return (std::size_t(c.z()) * kNy + c.y()) * kNx + c.x();
  }
  std::vector<bool> blocked_;
};

Eigen::Vector3i cell_of(const Eigen::Vector3d& p) {
  return Eigen::Vector3i(int(std::lround(p.x())), int(std::lround(p.y())), int(std::lround(p.z())));
}

int uniform_int(planner::Rng& rng, int lo, int hi) {  // inclusive
  return lo + int(rng.below(std::uint64_t(hi - lo + 1)));
}

CellBox random_box(planner::Rng& rng, int max_xy, int max_z, bool grounded) {
  const Eigen::Vector3i size(uniform_int(rng, 1, max_xy), uniform_int(rng, 1, max_xy),
                             uniform_int(rng, 1, max_z));
  CellBox b;
  b.lo = Eigen::Vector3i(uniform_int(rng, 0, kNx - size.x()), uniform_int(rng, 0, kNy - size.y()),
                         grounded ? 1 : uniform_int(rng, 1, kNz - size.z()));
  b.hi = b.lo + size - Eigen::Vector3i::Ones();
  return b;
}

std::string v3(const Eigen::Vector3d& v) {
  return fmt::format("{:g} {:g} {:g}", v.x(), v.y(), v.z());
}

}  // namespace

std::string generate_random3d(const Random3dSpec& spec, const std::string& models_dir) {
  if (spec.obstacles < 0 || spec.dangers < 0 || spec.landmarks < 0)
    throw std::invalid_argument("random3d: obstacle, danger and landmark counts must be >= 0");
  if (spec.obstacles > 2000)
    throw std::invalid_argument(fmt::format(
        "random3d: {} obstacles do not fit a 50 x 50 x 6 map (at most 2000)", spec.obstacles));
  planner::Rng rng(spec.seed);
  const Eigen::Vector3i spawn = cell_of(kSpawn);
  CellBox keep_free{spawn - Eigen::Vector3i::Ones(), spawn + Eigen::Vector3i::Ones()};

  Grid grid;
  std::vector<CellBox> obstacles;
  while (int(obstacles.size()) < spec.obstacles) {
    // Most stand on the floor (their geom reaches down to z = 0); the rest float.
    const bool grounded = rng.bernoulli(0.6);
    CellBox b = random_box(rng, 3, grounded ? 6 : 3, grounded);
    bool touches_spawn = false;
    for (int x = b.lo.x(); x <= b.hi.x() && !touches_spawn; ++x)
      for (int y = b.lo.y(); y <= b.hi.y() && !touches_spawn; ++y)
        for (int z = b.lo.z(); z <= b.hi.z() && !touches_spawn; ++z)
          touches_spawn = keep_free.contains({x, y, z});
    if (touches_spawn) continue;
    grid.fill(b);
    obstacles.push_back(b);
  }

  std::vector<CellBox> dangers;
  for (int tries = 0; int(dangers.size()) < spec.dangers; ++tries) {
    if (tries > 100000) throw std::invalid_argument("random3d: cannot place the danger zones");
    CellBox b = random_box(rng, 2, 2, false);
    if (grid.blocked(b.lo) || b.contains(spawn)) continue;
    bool near_spawn = false;
    for (int x = b.lo.x(); x <= b.hi.x(); ++x)
      for (int y = b.lo.y(); y <= b.hi.y(); ++y)
        for (int z = b.lo.z(); z <= b.hi.z(); ++z) near_spawn |= keep_free.contains({x, y, z});
    if (near_spawn) continue;
    dangers.push_back(b);
  }
  auto in_danger = [&](const Eigen::Vector3i& c) {
    for (const CellBox& d : dangers)
      if (d.contains(c)) return true;
    return false;
  };

  std::vector<CellBox> landmarks;
  while (int(landmarks.size()) < spec.landmarks) {
    CellBox b;
    b.lo = Eigen::Vector3i(uniform_int(rng, 0, kNx - 2), uniform_int(rng, 0, kNy - 2),
                           uniform_int(rng, 1, kNz - 2));
    b.hi = b.lo + Eigen::Vector3i::Ones();
    landmarks.push_back(b);
  }

  // Moves from the spawn over free, danger-free cells: the distance field's "goal" is the spawn
  // (moves are reversible, so this is also each cell's distance to the spawn).
  planner::Scene lattice;
  lattice.bounds.lo = Eigen::Vector3d(0, 0, 0);
  lattice.bounds.hi = Eigen::Vector3d(kNx - 1, kNy - 1, kNz - 1);
  lattice.robot.dims = 3;
  lattice.params.step_size = 1.0;
  planner::Region spawn_region;
  spawn_region.kind = planner::RegionKind::Goal;
  spawn_region.shape = planner::RegionShape::Sphere;
  spawn_region.center = kSpawn;
  spawn_region.half = Eigen::Vector3d(0.35, 0, 0);
  lattice.regions.push_back(spawn_region);
  auto free_cell = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3i c = cell_of(p);
    return !grid.blocked(c) && !in_danger(c);
  };
  const planner::heuristics::DistanceField from_spawn(
      lattice, kSpawn, [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
        return free_cell(a) && free_cell(b);
      });

  std::vector<Eigen::Vector3i> candidates;
  for (int x = 0; x < kNx; ++x)
    for (int y = 0; y < kNy; ++y)
      for (int z = 1; z < kNz; ++z) {
        const Eigen::Vector3i c(x, y, z);
        const double moves = from_spawn.moves_to_goal(c.cast<double>());
        if (free_cell(c.cast<double>()) && std::isfinite(moves) && moves >= spec.min_goal_moves)
          candidates.push_back(c);
      }
  if (candidates.empty())
    throw std::invalid_argument(
        fmt::format("random3d: seed {}: no free cell is {} moves from the spawn (fewer obstacles?)",
                    spec.seed, spec.min_goal_moves));
  const Eigen::Vector3i goal = candidates[rng.below(candidates.size())];
  const double goal_moves = from_spawn.moves_to_goal(goal.cast<double>());

  std::ostringstream s;
  s << fmt::format(
      R"(<!-- Random3D "{name}" (SCENARIOS.md), written by `ropras3 world gen random3d --obstacles {o}
     --dangers {d} --landmarks {l} --seed {seed} --min-goal-moves {mg}`: do not edit by hand. The
     lattice is the integer points of [0, 50]^2 x [0, 6] (spawn at the centre, 25 25 3); obstacles fill
     whole unit cells around lattice points, so a lattice point is either inside an obstacle or 0.25 m
     clear of every face with the 0.25 m robot box; `bounds`, the box the robot's body stays in,
     is that lattice grown by 0.5 m (the walls' inner faces). The goal's shortest danger-free path from the spawn
     is {gm:g} moves. -->
<mujoco model="{name}">
  <option timestep="0.002" gravity="0 0 0"/>
  <visual>
    <global offwidth="1920" offheight="1440"/>
    <quality shadowsize="4096" offsamples="8"/>
    <headlight ambient="0.35 0.35 0.38" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05"/>
    <map znear="0.01" zfar="400"/>
  </visual>
  <asset>
    <texture name="sky" type="skybox" builtin="flat" rgb1="0.69 0.69 0.8" rgb2="0.69 0.69 0.8" width="32" height="32"/>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.93 0.93 0.93" rgb2="0.9 0.9 0.9" mark="edge" markrgb="0.8 0.8 0.82" width="256" height="256"/>
    <material name="floor" texture="grid" texuniform="true" texrepeat="0.5 0.5" reflectance="0"/>
    <material name="obstacle" rgba="0.93 0.93 0.95 1" specular="0.1"/>
    <material name="wall" rgba="0.6 0.6 0.62 1"/>
  </asset>
  <custom>
    <text name="scenario" data="navigation"/>
    <numeric name="bounds" data="-0.5 -0.5 0 50.5 50.5 6.5"/>
    <numeric name="step_size" data="1"/>
    <numeric name="slip_prob" data="0.2"/>
    <numeric name="obs_noise" data="0.1"/>
    <numeric name="step_reward" data="-0.1"/>
    <numeric name="goal_reward" data="800"/>
    <numeric name="danger_reward" data="-800"/>
    <numeric name="max_steps" data="800"/>
    <numeric name="discount" data="0.99"/>
    <numeric name="goal_path_moves" data="{gm:g}"/>
  </custom>
  <include file="{models}/robot3d.xml"/>
  <worldbody>
    <light name="sun" directional="true" pos="25 25 40" dir="-0.3 -0.2 -1" diffuse="0.55 0.55 0.55" castshadow="true"/>
    <light name="fill" directional="true" pos="25 25 40" dir="0.3 0.4 -1" diffuse="0.2 0.2 0.2" castshadow="false"/>
    <geom name="floor" type="plane" pos="25 25 0" size="26 26 0.1" material="floor"/>
    <geom name="wall_w" type="box" pos="-0.7 25 3.25" size="0.2 25.9 3.25" material="wall"/>
    <geom name="wall_e" type="box" pos="50.7 25 3.25" size="0.2 25.9 3.25" material="wall"/>
    <geom name="wall_s" type="box" pos="25 -0.7 3.25" size="25.5 0.2 3.25" material="wall"/>
    <geom name="wall_n" type="box" pos="25 50.7 3.25" size="25.5 0.2 3.25" material="wall"/>
)",
      fmt::arg("name", spec.name), fmt::arg("o", spec.obstacles), fmt::arg("d", spec.dangers),
      fmt::arg("l", spec.landmarks), fmt::arg("seed", spec.seed),
      fmt::arg("mg", spec.min_goal_moves), fmt::arg("gm", goal_moves),
      fmt::arg("models", models_dir));
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    Eigen::Vector3d c = obstacles[i].center(), h = obstacles[i].half();
    if (obstacles[i].lo.z() == 1) {  // grounded: reach down to the floor
      const double top = c.z() + h.z();
      c.z() = top / 2;
      h.z() = top / 2;
    }
    s << fmt::format(
             R"(    <geom name="obstacle{}" type="box" pos="{}" size="{}" material="obstacle"/>)",
             i, v3(c), v3(h))
      << "\n";
  }
  for (std::size_t i = 0; i < landmarks.size(); ++i)
    s << fmt::format(
             R"(    <site name="landmark{}" type="box" pos="{}" size="{}" rgba="0.85 0.2 0.85 0.55"/>)",
             i, v3(landmarks[i].center()), v3(landmarks[i].half()))
      << "\n";
  for (std::size_t i = 0; i < dangers.size(); ++i)
    s << fmt::format(
             R"(    <site name="danger{}" type="box" pos="{}" size="{}" rgba="0.9 0.22 0.22 0.55"/>)",
             i, v3(dangers[i].center()), v3(dangers[i].half()))
      << "\n";
  s << fmt::format(
      R"(    <site name="spawn0" type="sphere" pos="{}" size="0.35" rgba="1 0.6 0.2 0.6"/>
    <site name="goal0" type="sphere" pos="{}" size="0.5" rgba="0.15 0.85 0.2 0.75"/>
  </worldbody>
  <keyframe>
    <key name="home" qpos="{}" ctrl="{}"/>
  </keyframe>
</mujoco>
)",
      v3(kSpawn), v3(goal.cast<double>()), v3(kSpawn), v3(kSpawn));
  return s.str();
}

}  // namespace ropras3::sim::worldgen
