#include "sim/world/world.h"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <filesystem>

#include "planner/scenarios/scenario.h"
#include "sim/world/extract_scene.h"
#include "sim/world/mujoco_errors.h"
#include "sim/world/reachability.h"
#include "sim/world/task_checks.h"
#include "sim/world/without_keyframes.h"

namespace ropras3::sim::world {
namespace {

constexpr std::array<const char*, 3> kAxisSuffix = {"_x", "_y", "_z"};

[[noreturn]] void refuse(const std::string& path, const std::string& element,
                         const std::string& problem) {
  throw WorldError(fmt::format("{}: {}: {}", path, element, problem));
}

std::string name_of(const mjModel* m, mjtObj type, int id) {
  const char* n = mj_id2name(m, type, id);
  return n ? n : "";
}

// The robot body `name`: slide joints name_x, name_y (name_z when `need_z` or present), each
// driven by a position actuator of the same name, the body a child of the world at x = y = 0.
RobotHandle read_robot(const mjModel* m, const std::string& path, const std::string& name,
                       bool need_z) {
  RobotHandle r;
  r.name = name;
  r.body = mj_name2id(m, mjOBJ_BODY, name.c_str());
  const std::string body = fmt::format("body '{}'", name);
  if (m->body_parentid[r.body] != 0) refuse(path, body, "must be a direct child of <worldbody>");
  const mjtNum* q = m->body_quat + 4 * r.body;
  if (q[0] != 1 || q[1] != 0 || q[2] != 0 || q[3] != 0)
    refuse(path, body, "must not be rotated (its joints' positions are world coordinates)");
  for (int a = 0; a < 3; ++a) {
    const std::string jname = name + kAxisSuffix[a];
    const int j = mj_name2id(m, mjOBJ_JOINT, jname.c_str());
    if (j < 0) {
      if (a < 2 || need_z) refuse(path, fmt::format("joint '{}'", jname), "missing");
      continue;
    }
    const std::string joint = fmt::format("joint '{}'", jname);
    if (m->jnt_type[j] != mjJNT_SLIDE) refuse(path, joint, "must be a slide joint");
    if (m->jnt_bodyid[j] != r.body) refuse(path, joint, fmt::format("must belong to {}", body));
    const mjtNum* ax = m->jnt_axis + 3 * j;
    for (int k = 0; k < 3; ++k)
      if (std::abs(ax[k] - (k == a ? 1.0 : 0.0)) > 1e-9)
        refuse(path, joint, fmt::format("axis must be the world {} axis", "xyz"[a]));
    if (m->qpos0[m->jnt_qposadr[j]] != 0) refuse(path, joint, "ref must be 0");
    const int act = mj_name2id(m, mjOBJ_ACTUATOR, jname.c_str());
    const std::string actuator = fmt::format("actuator '{}'", jname);
    if (act < 0) refuse(path, actuator, "missing (a position actuator named after its joint)");
    if (m->actuator_trntype[act] != mjTRN_JOINT || m->actuator_trnid[2 * act] != j)
      refuse(path, actuator, fmt::format("must drive {}", joint));
    const mjtNum kp = m->actuator_gainprm[mjNGAIN * act];
    if (m->actuator_biastype[act] != mjBIAS_AFFINE || kp <= 0 ||
        m->actuator_biasprm[mjNBIAS * act + 1] != -kp)
      refuse(path, actuator, "must be a <position> actuator with kp > 0");
    r.joint[a] = j;
    r.qpos_adr[a] = m->jnt_qposadr[j];
    r.dof_adr[a] = m->jnt_dofadr[j];
    r.actuator[a] = act;
  }
  for (int k = 0; k < m->njnt; ++k)
    if (m->jnt_bodyid[k] == r.body && k != r.joint[0] && k != r.joint[1] && k != r.joint[2])
      refuse(path, body, fmt::format("has an extra joint '{}'", name_of(m, mjOBJ_JOINT, k)));
  r.home = Eigen::Vector3d(m->body_pos[3 * r.body], m->body_pos[3 * r.body + 1],
                           m->body_pos[3 * r.body + 2]);
  if (r.home.x() != 0 || r.home.y() != 0 || (r.dims() == 3 && r.home.z() != 0))
    refuse(path, body,
           r.dims() == 3 ? "must sit at pos=\"0 0 0\"" : "must sit at x = y = 0 (pos=\"0 0 z\")");
  for (int g = 0; g < m->ngeom; ++g)
    if (m->geom_bodyid[g] == r.body && (m->geom_contype[g] || m->geom_conaffinity[g]))
      r.geoms.push_back(g);
  if (r.geoms.empty()) refuse(path, body, "has no colliding geom");
  return r;
}

// The robot, or the drone team and its target, as the contract asks (world.h).
struct Robots {
  std::vector<RobotHandle> robots;
  int target_body = -1, target_mocap = -1;
};
Robots read_robots(const mjModel* m, const std::string& path) {
  Robots out;
  const bool has_robot = mj_name2id(m, mjOBJ_BODY, "robot") >= 0;
  const bool has_drones = mj_name2id(m, mjOBJ_BODY, "drone0") >= 0;
  if (has_robot == has_drones)
    refuse(path, "body 'robot'",
           has_robot ? "a world has either a body 'robot' or the drones drone0…drone3, not both"
                     : "missing (a world needs a body 'robot' or the drones drone0…drone3)");
  if (has_robot) {
    out.robots.push_back(read_robot(m, path, "robot", false));
    return out;
  }
  for (int k = 0; k < 4; ++k) {
    const std::string name = fmt::format("drone{}", k);
    if (mj_name2id(m, mjOBJ_BODY, name.c_str()) < 0)
      refuse(path, fmt::format("body '{}'", name), "missing (drone worlds have drone0…drone3)");
    out.robots.push_back(read_robot(m, path, name, true));
  }
  out.target_body = mj_name2id(m, mjOBJ_BODY, "target");
  if (out.target_body < 0) refuse(path, "body 'target'", "missing (drone worlds need a target)");
  out.target_mocap = m->body_mocapid[out.target_body];
  if (out.target_mocap < 0) refuse(path, "body 'target'", "must be mocap=\"true\"");
  return out;
}

}  // namespace

World World::load(const std::string& path, const std::map<std::string, double>& overrides) {
  install_mujoco_handlers();
  if (!std::filesystem::is_regular_file(path)) refuse(path, "file", "cannot be read");
  std::array<char, 1024> err{};
  mjModel* raw = nullptr;
  std::string compile_error;
  try {
    raw = mj_loadXML(path.c_str(), nullptr, err.data(), int(err.size()));
  } catch (const MujocoError& e) {
    compile_error = e.what();
  }
  if (!raw) {
    if (compile_error.empty()) compile_error = err.data();
    // MuJoCo checks keyframe sizes first: a world that lost its robot fails there. Without
    // the keyframes, the contract says which body is missing (and throws so); if nothing is,
    // MuJoCo's own message stands.
    if (compile_error.find("key ") != std::string::npos ||
        compile_error.find("keyframe") != std::string::npos)
      if (const auto bare = load_without_keyframes(path)) (void)read_robots(bare.get(), path);
    refuse(path, "MJCF", compile_error);
  }

  World w;
  w.path_ = path;
  w.model_ = std::shared_ptr<const mjModel>(
      raw, [](const mjModel* p) { mj_deleteModel(const_cast<mjModel*>(p)); });
  const mjModel* m = raw;

  Robots robots = read_robots(m, path);
  w.robots_ = std::move(robots.robots);
  w.target_body_ = robots.target_body;
  w.target_mocap_ = robots.target_mocap;
  const bool has_drones = w.target_body_ >= 0;

  ExtractOptions opt;
  opt.path = path;
  for (const RobotHandle& r : w.robots_) opt.excluded_bodies.push_back(r.body);
  if (w.target_body_ >= 0) opt.excluded_bodies.push_back(w.target_body_);
  opt.robot_geoms = w.robots_.front().geoms;
  opt.robot_count = int(w.robots_.size());
  opt.robot_dims = w.robots_.front().dims();
  opt.robot_fixed_z = w.robots_.front().home.z();
  try {
    w.scene_ = extract_scene(m, opt, &w.region_sites_);  // steps MuJoCo to the first state
  } catch (const MujocoError& e) {
    refuse(path, "MuJoCo, at the world's first state", naming_size_setting(e.what()));
  }
  static const char* const kTaskFields[] = {
      "scenario",    "bounds",      "step_size",     "slip_prob", "obs_noise",
      "step_reward", "goal_reward", "danger_reward", "max_steps", "discount"};
  for (const auto& [name, value] : overrides) {
    for (const char* f : kTaskFields)
      if (name == f)
        refuse(path, fmt::format("--set {}", name),
               "is a task parameter: edit the world file to change the task");
    if (!std::isfinite(value))
      refuse(path, fmt::format("--set {}", name), fmt::format("{} is not a finite number", value));
    w.scene_.params.extra[name] = value;
  }

  // What the world's scenario needs beyond the contract (planner/scenarios/).
  const std::string& scenario = w.scene_.params.scenario;
  const planner::scenarios::WorldNeeds needs = planner::scenarios::find(scenario).needs();
  if (needs.team != has_drones) {
    std::vector<std::string> teams;
    for (const std::string& name : planner::scenarios::names())
      if (planner::scenarios::find(name).needs().team) teams.push_back(name);
    refuse(path, "custom text 'scenario'",
           has_drones ? fmt::format("'{}' does not match the world's drones (use {})", scenario,
                                    fmt::join(teams, " or "))
                      : fmt::format("'{}' does not match the world's robot ({} needs drones)",
                                    scenario, scenario));
  }
  for (planner::RegionKind kind : needs.regions)
    if (w.scene_.regions_of(kind).empty())
      refuse(path, fmt::format("site '{}*'", planner::to_string(kind)),
             fmt::format("missing (a {} world needs at least one)", scenario));

  check_step_size(path, w.scene_);  // before the reachability search walks the move lattice
  check_drone_starts(path, w.scene_);
  check_goals_reachable(path, w.scene_);

  w.home_key_ = mj_name2id(m, mjOBJ_KEY, "home");

  w.obstacle_geom_.assign(std::size_t(m->ngeom), false);
  w.geom_robot_.assign(std::size_t(m->ngeom), -1);
  for (int g = 0; g < m->ngeom; ++g) {
    const int b = m->geom_bodyid[g];
    bool excluded = false;
    for (std::size_t k = 0; k < w.robots_.size(); ++k)
      if (w.robots_[k].body == b) {
        w.geom_robot_[std::size_t(g)] = int(k);
        excluded = true;
      }
    if (b == w.target_body_) excluded = true;
    w.obstacle_geom_[std::size_t(g)] =
        !excluded && (m->geom_contype[g] != 0 || m->geom_conaffinity[g] != 0);
  }
  return w;
}

}  // namespace ropras3::sim::world
