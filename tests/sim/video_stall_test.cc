// An ffmpeg that stops reading fails the video with a message within its stall timeout, instead
// of blocking the run forever (issue 18), and one that will not exit is not waited for forever.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "sim/render/video.h"

namespace ropras3::sim::render {
namespace {
namespace fs = std::filesystem;

// A stand-in "ffmpeg" that lives but never reads its input.
fs::path sleeping_ffmpeg() {
  const fs::path dir = fs::temp_directory_path() / ("ropras3_stall_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path script = dir / "sleeping-ffmpeg";
  std::ofstream(script) << "#!/bin/sh\nexec sleep 120\n";
  ::chmod(script.c_str(), 0755);
  return script;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

TEST(VideoStall, AnEncoderThatStopsReadingFailsTheWrite) {
  VideoOptions o;
  o.ffmpeg = sleeping_ffmpeg().string();
  o.stall_seconds = 0.3;
  const auto t0 = std::chrono::steady_clock::now();
  VideoWriter w((fs::temp_directory_path() / "ropras3-stall.mp4").string(), 160, 120, o);
  const Image frame{160, 120, std::vector<std::uint8_t>(160 * 120 * 3, 128)};
  std::string error;
  try {
    // 57 KB a frame: the socket's buffer (a few hundred KB) is full long before 2000 frames.
    for (int i = 0; i < 2000; ++i) w.write(frame);
  } catch (const std::runtime_error& e) {
    error = e.what();
  }
  EXPECT_NE(error.find("stopped reading"), std::string::npos) << error;
  EXPECT_NE(error.find("ropras3-stall.mp4"), std::string::npos) << error;
  EXPECT_LT(seconds_since(t0), 5.0) << "the stall timeout bounds the wait, the kill the exit";
}

TEST(VideoStall, AnEncoderThatWillNotExitIsKilledAtFinish) {
  VideoOptions o;
  o.ffmpeg = sleeping_ffmpeg().string();
  o.stall_seconds = 0.3;
  const auto t0 = std::chrono::steady_clock::now();
  VideoWriter w((fs::temp_directory_path() / "ropras3-stall2.mp4").string(), 16, 16, o);
  EXPECT_THROW(w.finish(), std::runtime_error) << "killed, so not a success";
  EXPECT_LT(seconds_since(t0), 5.0);
}

TEST(VideoStall, RefusesABadTimeout) {
  VideoOptions o;
  o.stall_seconds = 0;
  EXPECT_THROW(VideoWriter("x.mp4", 16, 16, o), std::invalid_argument);
}

}  // namespace
}  // namespace ropras3::sim::render
