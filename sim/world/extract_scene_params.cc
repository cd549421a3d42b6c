// Task parameters from the world file's <custom> block (names and defaults: worlds/README.md).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "planner/scenarios/scenario.h"
#include "sim/world/extract_scene.h"
#include "sim/world/world_error.h"

namespace ropras3::sim::world {
namespace {

struct NumericField {
  const char* name;
  std::function<double&(planner::TaskParams&)> ref;
  std::function<bool(double)> ok;
  const char* range;
};

}  // namespace

planner::TaskParams extract_params(const mjModel* m, const std::string& path) {
  planner::TaskParams p;
  double max_steps = p.max_steps;
  const NumericField fields[] = {
      {"step_size", [](auto& t) -> double& { return t.step_size; }, [](double v) { return v > 0; },
       "must be > 0"},
      {"slip_prob", [](auto& t) -> double& { return t.slip_prob; },
       [](double v) { return v >= 0 && v <= 1; }, "must be in [0, 1]"},
      {"obs_noise", [](auto& t) -> double& { return t.obs_noise; }, [](double v) { return v >= 0; },
       "must be >= 0"},
      {"step_reward", [](auto& t) -> double& { return t.step_reward; }, [](double) { return true; },
       "must be finite"},
      {"goal_reward", [](auto& t) -> double& { return t.goal_reward; }, [](double) { return true; },
       "must be finite"},
      {"danger_reward", [](auto& t) -> double& { return t.danger_reward; },
       [](double) { return true; }, "must be finite"},
      {"max_steps", [&max_steps](auto&) -> double& { return max_steps; },
       [](double v) { return v >= 1 && v <= 1e9 && v == std::floor(v); },
       "must be a whole number >= 1"},
      {"discount", [](auto& t) -> double& { return t.discount; },
       [](double v) { return v > 0 && v <= 1; }, "must be in (0, 1]"},
  };

  bool have_scenario = false;
  for (int i = 0; i < m->ntext; ++i) {
    const std::string name = mj_id2name(m, mjOBJ_TEXT, i) ? mj_id2name(m, mjOBJ_TEXT, i) : "";
    if (name != "scenario") continue;
    const std::string value = m->text_data + m->text_adr[i];
    const std::vector<std::string> known = planner::scenarios::names();
    if (std::find(known.begin(), known.end(), value) == known.end())
      throw WorldError(fmt::format("{}: custom text 'scenario': unknown scenario '{}' ({})", path,
                                   value, fmt::join(known, ", ")));
    p.scenario = value;
    have_scenario = true;
  }
  if (!have_scenario)
    throw WorldError(fmt::format(
        "{}: custom text 'scenario': missing (<custom><text name=\"scenario\" data=\"…\"/>)",
        path));

  for (int i = 0; i < m->nnumeric; ++i) {
    const char* raw = mj_id2name(m, mjOBJ_NUMERIC, i);
    const std::string name = raw ? raw : "";
    const int size = m->numeric_size[i];
    const mjtNum* data = m->numeric_data + m->numeric_adr[i];
    const std::string element = fmt::format("{}: custom numeric '{}'", path, name);
    if (name == "bounds") continue;  // read by extract_scene
    if (size != 1) throw WorldError(fmt::format("{}: has {} values, expected 1", element, size));
    const double v = data[0];
    if (!std::isfinite(v)) throw WorldError(fmt::format("{}: must be finite", element));
    bool known = false;
    for (const NumericField& f : fields) {
      if (name != f.name) continue;
      if (!f.ok(v)) throw WorldError(fmt::format("{}: {} {}", element, v, f.range));
      f.ref(p) = v;
      known = true;
    }
    if (!known) p.extra[name] = v;
  }
  p.max_steps = int(max_steps);
  return p;
}

}  // namespace ropras3::sim::world
