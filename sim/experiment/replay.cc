#include "sim/experiment/replay.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "sim/experiment/results.h"
#include "sim/render/contact_sheet.h"
#include "sim/render/trace.h"
#include "sim/scenarios/scenario.h"
#include "sim/world/world.h"

namespace ropras3::sim::experiment {
namespace {
namespace fs = std::filesystem;

// The trace file episode K of a results file points at.
std::string trace_of_episode(const std::string& results, int episode) {
  const auto records = read_results(results);
  if (episode < 0) {
    if (records.size() != 1)
      throw std::invalid_argument(results + " holds " + std::to_string(records.size()) +
                                  " episodes: choose one with --episode K");
    episode = records.front().at("episode").get<int>();
  }
  for (const auto& r : records) {
    if (r.at("episode").get<int>() != episode) continue;
    if (!r.contains("trace") || !r["trace"].is_string())
      throw std::runtime_error(results + ": episode " + std::to_string(episode) +
                               " was run without recording (no \"trace\" field); run it again "
                               "with --video FILE or --frames DIR");
    const fs::path t = r["trace"].get<std::string>();
    return t.is_absolute() ? t.string() : (fs::path(results).parent_path() / t).string();
  }
  throw std::invalid_argument(results + " has no episode " + std::to_string(episode));
}

}  // namespace

std::string trace_to_replay(const std::string& input, int episode) {
  return render::is_trace_file(input) ? input : trace_of_episode(input, episode);
}

namespace {

// A trace with the world it ran in: a private copy of the model with the episode's own layout
// (sites moved per episode), the camera preset resolved by the world's scenario.
struct Loaded {
  render::EpisodeTrace trace;
  std::unique_ptr<mjModel, void (*)(mjModel*)> model{nullptr, mj_deleteModel};
};
Loaded load_for_replay(const std::string& trace_path, const std::string& world_file,
                       render::RecordOptions& o) {
  Loaded l;
  l.trace = render::load_trace(trace_path);
  const std::string file = world_file.empty() ? l.trace.world : world_file;
  if (file.empty()) throw std::invalid_argument(trace_path + " names no world: pass --world FILE");
  const world::World world = world::World::load(file);
  o.fps = l.trace.fps;  // the frames were taken at this rate: play them back at it
  o.camera = scenarios::camera_for(world.scene(), o.camera);
  o.focus = scenarios::camera_focus(world.scene());
  l.model.reset(mj_copyModel(nullptr, world.model()));
  render::apply_sites(l.model.get(), l.trace);
  return l;
}

}  // namespace

std::vector<int> still_of_trace(const std::string& trace_path, const std::string& world_file,
                                render::RecordOptions o, const std::string& png, int sheet) {
  const Loaded l = load_for_replay(trace_path, world_file, o);
  const std::vector<int> which = render::evenly_spread(l.trace, std::max(1, sheet));
  if (which.empty()) throw std::invalid_argument(trace_path + " has no frames");
  const auto images = render::render_trace_frames(l.model.get(), l.trace, o, which);
  const auto parent = fs::path(png).parent_path();
  if (!parent.empty()) fs::create_directories(parent);
  render::write_png(images.size() == 1 ? images[0] : render::tile(images, 3), png);
  return which;
}

Replayed replay_trace(const std::string& trace_path, const std::string& world_file,
                      render::RecordOptions o, const std::function<void(int, int)>& progress) {
  const Loaded l = load_for_replay(trace_path, world_file, o);
  auto sink = render::make_sink(o);
  Replayed out;
  out.frames = render::replay(l.model.get(), l.trace, o, *sink, progress);
  sink->finish();
  out.sink = sink->describe();
  out.fps = o.fps;
  return out;
}

}  // namespace ropras3::sim::experiment
