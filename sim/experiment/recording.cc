#include "sim/experiment/recording.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "sim/experiment/step_overlay.h"
#include "sim/scenarios/scenario.h"

namespace ropras3::sim::experiment {
namespace fs = std::filesystem;

namespace {

// The video file of episode k: FILE itself for a single episode, else FILE-epK.EXT.
std::string video_path(const std::string& file, int k, int episodes) {
  if (episodes == 1) return file;
  const fs::path p(file);
  return (p.parent_path() / fmt::format("{}-ep{}{}", p.stem().string(), k, p.extension().string()))
      .string();
}

}  // namespace

// Per-episode recording through the episode hooks. A video that fails (ffmpeg missing or
// failing) is reported and noted in the record; the episode's results are saved regardless.
bool RecordedEpisodes::chosen(int k) const {
  if (!list.empty()) return std::find(list.begin(), list.end(), k) != list.end();
  return every > 0 && k % every == 0;
}

HooksFor recording_hooks(const render::RecordOptions& base, const std::string& video,
                         const BatchSettings& s, const RecordedEpisodes& which) {
  const bool frames = !base.frames_dir.empty();
  if (video.empty() && !frames) return {};
  const std::string out_dir = fs::path(s.out).parent_path().string();
  return [=](int k, nlohmann::json& extra) -> EpisodeHooks {
    if (!which.chosen(k)) return {};
    struct Live {
      std::unique_ptr<render::Recorder> recorder;
      std::unique_ptr<StepOverlay> overlay;
    };
    auto live = std::make_shared<Live>();
    render::RecordOptions o = base;
    o.world = s.world;
    if (frames) {
      o.frames_dir = s.episodes == 1
                         ? base.frames_dir
                         : (fs::path(base.frames_dir) / fmt::format("ep{}", k)).string();
      o.trace = (fs::path(o.frames_dir) / "trace.json").string();
    } else {
      o.video = video_path(video, k, s.episodes);
      o.trace = o.video + ".trace.json";
    }
    extra["trace"] =
        fs::relative(fs::absolute(o.trace), fs::absolute(out_dir.empty() ? "." : out_dir)).string();
    if (!o.video.empty()) extra["video"] = o.video;
    auto fail = [&extra, k](const std::exception& e) {
      std::fprintf(stderr, "\nepisode %d: recording failed, results kept: %s\n", k, e.what());
      extra["video_error"] = e.what();
      extra.erase("trace");
    };
    EpisodeHooks h;
    h.on_start = [live, o, fail, planner = s.episode.planner](const mjModel* m, const mjData* d,
                                                              const planner::Scene& scene,
                                                              const Positions& start) {
      try {
        render::RecordOptions framed = o;
        framed.camera = scenarios::camera_for(scene, o.camera);
        framed.focus = scenarios::camera_focus(scene);
        live->recorder = std::make_unique<render::Recorder>(m, d, framed);
        live->overlay = std::make_unique<StepOverlay>(planner, scene.params.step_size,
                                                      scene.robot.fixed_z, start);
      } catch (const std::exception& e) {
        live->recorder.reset();
        fail(e);
      }
    };
    // A recording that fails mid-episode (ffmpeg gone, a full disk) is caught here as at the
    // start and the end: the episode goes on unrecorded and its record is written.
    h.on_substep = [live, fail](const mjModel* m, mjData* d, const StepRecord& step) {
      if (!live->recorder) return;
      try {
        live->recorder->on_substep(m, d, live->overlay->during(step));
      } catch (const std::exception& e) {
        live->recorder.reset();
        fail(e);
      }
    };
    h.on_step = [live, fail](const mjModel*, mjData*, const StepRecord& step) {
      if (!live->recorder) return;
      try {
        live->overlay->after(step);
      } catch (const std::exception& e) {
        live->recorder.reset();
        fail(e);
      }
    };
    h.on_end = [live, fail](const mjModel* m, mjData* d, const std::string& outcome) {
      if (!live->recorder) return;
      try {
        live->recorder->capture(m, d, live->overlay->finished(outcome));
        live->recorder->hold();  // the outcome stays on screen long enough to read
        live->recorder->finish();
      } catch (const std::exception& e) {
        fail(e);
      }
      live->recorder.reset();
    };
    return h;
  };
}

}  // namespace ropras3::sim::experiment
