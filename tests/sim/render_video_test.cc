// Frames reach their sink at the frame clock's rate: an MP4 with the expected frame count and
// size (checked with ffprobe), numbered PNGs, and clear errors when ffmpeg is missing or fails.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "render_test_util.h"
#include "sim/render/frame_clock.h"
#include "sim/render/recorder.h"
#include "sim/render/video.h"

namespace ropras3::sim::render {
namespace {

namespace fs = std::filesystem;
using testing::DataPtr;
using testing::load_inline;

// A fresh folder under the system temp dir, removed afterwards.
struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() /
           ("ropras3-render-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

Image solid(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  Image img{w, h, std::vector<std::uint8_t>(std::size_t(w) * h * 3)};
  for (std::size_t i = 0; i < img.rgb.size(); i += 3) {
    img.rgb[i] = r;
    img.rgb[i + 1] = g;
    img.rgb[i + 2] = b;
  }
  return img;
}

// "width,height,frames" of the first video stream, as ffprobe counts them.
std::string probe(const fs::path& video) {
  const std::string cmd =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=width,height,nb_read_frames,pix_fmt -of csv=p=0 '" +
      video.string() + "'";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return "popen failed";
  char buf[256] = {};
  std::string out;
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  pclose(p);
  while (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

TEST(FrameClock, OneFramePerPeriodOfSimulatedTime) {
  FrameClock clock(30);
  int frames = 0;
  for (int i = 0; i < 500; ++i) frames += clock.due(i * 0.002);  // one second at 2 ms
  EXPECT_EQ(frames, 30);
  EXPECT_EQ(clock.frames(), 30);
}

TEST(FrameClock, LongSubStepsSkipFramesInsteadOfRepeating) {
  FrameClock clock(10, 1.0);
  EXPECT_FALSE(clock.due(0.5));  // before the start
  EXPECT_TRUE(clock.due(1.0));
  EXPECT_FALSE(clock.due(1.05));
  EXPECT_TRUE(clock.due(1.35));  // frames at 1.1, 1.2, 1.3 collapse into one
  EXPECT_FALSE(clock.due(1.39));
  EXPECT_TRUE(clock.due(1.4));
  EXPECT_EQ(clock.frames(), 3);
}

TEST(FrameClock, RejectsBadRates) {
  EXPECT_THROW(FrameClock(0), std::invalid_argument);
  EXPECT_THROW(FrameClock(-5), std::invalid_argument);
}

TEST(VideoWriter, WritesAnH264FileWithTheExpectedFramesAndSize) {
  TempDir tmp;
  const fs::path out = tmp.path / "sub" / "clip.mp4";  // the folder is created
  VideoWriter v(out.string(), 160, 120, {.fps = 25});
  for (int i = 0; i < 12; ++i) v.write(solid(160, 120, std::uint8_t(20 * i), 100, 200));
  v.finish();
  EXPECT_EQ(v.frames(), 12);
  EXPECT_EQ(probe(out), "160,120,yuv420p,12");
}

TEST(VideoWriter, OddSizesArePaddedNotRefused) {
  TempDir tmp;
  const fs::path out = tmp.path / "odd.mp4";
  VideoWriter v(out.string(), 101, 75);
  for (int i = 0; i < 3; ++i) v.write(solid(101, 75, 0, 0, 0));
  v.finish();
  EXPECT_EQ(probe(out), "102,76,yuv420p,3");
}

TEST(VideoWriter, MissingFfmpegSaysWhatToInstall) {
  TempDir tmp;
  try {
    VideoWriter v((tmp.path / "x.mp4").string(), 64, 48, {.ffmpeg = "ffmpeg-not-installed-here"});
    FAIL() << "expected a throw";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("ffmpeg-not-installed-here"), std::string::npos) << msg;
    EXPECT_NE(msg.find("not found"), std::string::npos) << msg;
    EXPECT_NE(msg.find("--frames"), std::string::npos) << msg;
  }
}

TEST(VideoWriter, FfmpegFailureCarriesItsErrorOutput) {
  TempDir tmp;
  // No muxer for this extension: ffmpeg refuses and exits non-zero.
  const fs::path out = tmp.path / "clip.not-a-format";
  std::string msg;
  try {
    VideoWriter v(out.string(), 64, 48);
    for (int i = 0; i < 50; ++i) v.write(solid(64, 48, 0, 0, 0));
    v.finish();
  } catch (const std::runtime_error& e) {
    msg = e.what();
  }
  EXPECT_NE(msg.find("cannot write video"), std::string::npos) << msg;
  EXPECT_NE(msg.find("format"), std::string::npos) << "ffmpeg's own message: " << msg;
}

TEST(VideoWriter, RejectsFramesOfTheWrongSize) {
  TempDir tmp;
  VideoWriter v((tmp.path / "x.mp4").string(), 64, 48);
  EXPECT_THROW(v.write(solid(32, 48, 0, 0, 0)), std::invalid_argument);
}

TEST(PngSequenceWriter, WritesNumberedFrames) {
  TempDir tmp;
  PngSequenceWriter w((tmp.path / "frames").string());
  for (int i = 0; i < 3; ++i) w.write(solid(8, 8, 255, 0, 0));
  w.finish();
  EXPECT_EQ(w.frames(), 3);
  EXPECT_TRUE(fs::exists(tmp.path / "frames" / "frame_000000.png"));
  EXPECT_TRUE(fs::exists(tmp.path / "frames" / "frame_000002.png"));
  EXPECT_FALSE(fs::exists(tmp.path / "frames" / "frame_000003.png"));
}

constexpr char kSlider[] = R"(
<mujoco>
  <option timestep="0.002"/>
  <worldbody>
    <light pos="0 0 10" dir="0 0 -1" directional="true"/>
    <geom type="plane" size="3 3 0.1" rgba="0.5 0.5 0.5 1"/>
    <body name="robot" pos="0 0 0.2">
      <joint name="robot_x" type="slide" axis="1 0 0"/>
      <joint name="robot_y" type="slide" axis="0 1 0"/>
      <geom type="box" size="0.2 0.2 0.2" rgba="1 0 0 1"/>
    </body>
  </worldbody>
  <actuator><position name="robot_x" joint="robot_x" kp="50"/></actuator>
</mujoco>)";

TEST(Recorder, TakesFramesFromSubStepsAtTheFrameRate) {
  TempDir tmp;
  auto m = load_inline(kSlider);
  DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  RecordOptions o;
  o.width = 96;
  o.height = 64;
  o.fps = 20;
  o.video = (tmp.path / "ep.mp4").string();
  Recorder rec(m.get(), d.get(), o);
  d->ctrl[0] = 1.0;
  OverlayData overlay;
  int captured = 0;
  for (int i = 0; i < 249; ++i) {  // to t = 0.498: frames for t = 0, 0.05, …, 0.45
    mj_step(m.get(), d.get());
    overlay.step = int(d->time / 0.1);
    captured += rec.on_substep(m.get(), d.get(), overlay);
  }
  rec.finish();
  EXPECT_EQ(captured, 10);
  EXPECT_EQ(rec.frames(), 10);
  EXPECT_EQ(probe(o.video), "96,64,yuv420p,10");
}

TEST(Recorder, NeedsAnOutput) {
  auto m = load_inline(kSlider);
  DataPtr d(mj_makeData(m.get()));
  EXPECT_THROW(Recorder(m.get(), d.get(), RecordOptions{}), std::invalid_argument);
}

}  // namespace
}  // namespace ropras3::sim::render
