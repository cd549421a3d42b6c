// Light-Dark in MuJoCo: each episode draws its light stripe, goal and start mean (SCENARIOS.md)
// and moves the world's light and goal sites to them (and hides its spawn sphere), so the video
// shows the episode the agent faces. No slip, no props; framed from above; 0.1 s per plan, as the
// paper.
#include "planner/scenarios/lightdark_rules.h"
#include "sim/scenarios/scenario.h"

namespace ropras3::sim::scenarios {
namespace {
namespace rules = planner::scenarios::rules;

class LightDark final : public Scenario {
 public:
  std::string name() const override { return "lightdark"; }

  planner::Scene draw_scene(const world::World& world, planner::Rng& rng,
                            const std::function<mjModel*()>& episode_model) const override {
    planner::Scene scene = world.scene();
    const rules::LightDarkRules ld = rules::LightDarkRules::from_params(scene.params);
    const rules::LightDarkEpisode ep = rules::draw_lightdark_episode(scene.bounds, rng, ld);
    rules::apply_lightdark_episode(scene, ep);
    // Move the world's own light and goal sites to the episode's layout in a private copy of
    // the model, so the video shows the episode the agent faces.
    mjModel* m = episode_model();
    const auto& regions = world.scene().regions;
    for (std::size_t i = 0; i < regions.size(); ++i) {
      const int site = world.region_site(i);
      if (site < 0) continue;
      // Sizes too: the world's light_half_width / goal_radius may differ from its sites'.
      if (regions[i].kind == planner::RegionKind::Light) {
        m->site_pos[3 * site] = ep.light_x;
        m->site_size[3 * site] = ld.light_half_width;
      }
      // The file's spawn sphere is not this episode's start: hide it (the planner's spawn
      // region, which sets its lattice, stays as the file has it). The first frames' particles
      // show the start belief where it is.
      if (regions[i].kind == planner::RegionKind::Spawn) m->site_rgba[4 * site + 3] = 0;
      if (regions[i].kind == planner::RegionKind::Goal) {
        m->site_pos[3 * site] = ep.goal.x();
        m->site_pos[3 * site + 1] = ep.goal.y();
        m->site_size[3 * site] = ld.goal_radius;
      }
    }
    return scene;
  }

  nlohmann::json layout(const planner::Scene& scene) const override {
    const auto ep = rules::lightdark_episode_of(scene);
    return {{"start_mean", {ep.start_mean.x(), ep.start_mean.y()}},
            {"goal", {ep.goal.x(), ep.goal.y()}},
            {"light_x", ep.light_x}};
  }

  render::CameraPreset camera(const planner::Scene&) const override {
    return render::CameraPreset::TopDown;
  }
  // The box episodes are drawn in (start, goal and light all lie in it), 1.5 m around: the
  // floor and the stripe reach 8 m beyond it, and framing those would make the robot a speck.
  std::optional<render::Extent> camera_focus(const planner::Scene& scene) const override {
    const rules::LightDarkRules ld = rules::LightDarkRules::from_params(scene.params);
    const planner::Bounds b = ld.draw_box.value_or(scene.bounds);
    render::Extent e;
    e.lo = b.lo - Eigen::Vector3d(1.5, 1.5, 0);
    e.hi = b.hi + Eigen::Vector3d(1.5, 1.5, 0);
    return e;
  }
  double plan_seconds() const override { return 0.1; }
};

}  // namespace

const Scenario& lightdark() {
  static const LightDark scenario;
  return scenario;
}

}  // namespace ropras3::sim::scenarios
