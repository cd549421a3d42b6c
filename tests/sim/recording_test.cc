// A recording that fails mid-episode (the encoder gone) costs the video, never the results:
// every episode's record is written and says why its video failed (issue 18: with ffmpeg
// failing, a 3-episode batch stopped and wrote no record).
#include "sim/experiment/recording.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "sim/experiment/results.h"
#include "world_test_util.h"

namespace ropras3::sim::experiment {
namespace {
namespace fs = std::filesystem;

TEST(Recording, AnEncoderThatDiesMidEpisodeKeepsTheRecords) {
  const fs::path dir =
      fs::temp_directory_path() / ("ropras3_recording_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  // An "ffmpeg" that exits at once: the frames written after that fail (EPIPE) mid-episode.
  const fs::path fake = dir / "dead-ffmpeg";
  std::ofstream(fake) << "#!/bin/sh\nexit 3\n";
  ::chmod(fake.c_str(), 0755);

  BatchSettings s;
  s.world = testing::world_path("lightdark");
  s.episode.budget = planner::solvers::Budget::sims(2);
  s.episode.particles = 20;
  s.episode.max_steps = 4;
  s.episodes = 2;
  s.jobs = 1;
  s.out = (dir / "rec.jsonl").string();
  s.progress = false;
  fs::remove(s.out);
  render::RecordOptions o;
  o.width = 160;  // 57 KB a frame: the socket's buffer fills within a few frames
  o.height = 120;
  o.video_options.ffmpeg = fake.string();
  const Batch batch(s);
  const BatchSummary summary =
      batch.run(recording_hooks(o, (dir / "v.mp4").string(), batch.settings()));
  EXPECT_EQ(summary.ran, 2);
  const auto recs = read_results(s.out);
  ASSERT_EQ(recs.size(), 2u);
  for (const auto& r : recs) {
    SCOPED_TRACE(r["episode"].dump());
    ASSERT_TRUE(r.contains("video_error"));
    EXPECT_NE(r["video_error"].get<std::string>().find("v-ep"), std::string::npos)
        << "the error names the episode's video: " << r["video_error"];
    EXPECT_NE(r["video_error"].get<std::string>().find("stopped reading"), std::string::npos)
        << "failed mid-episode, in a frame's write: " << r["video_error"];
    EXPECT_FALSE(r.contains("trace")) << "no trace is named for a failed recording";
    EXPECT_GT(r["steps"].get<int>(), 0);
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ropras3::sim::experiment
