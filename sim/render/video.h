// Where rendered frames go: an MP4 encoded by an `ffmpeg` child process (rawvideo rgb24 on
// its stdin → H.264, yuv420p), or a folder of numbered PNGs.
#pragma once

#include <sys/types.h>

#include <memory>
#include <string>

#include "sim/render/offscreen.h"

namespace ropras3::sim::render {

// A destination for a stream of same-sized frames. finish() flushes and reports failure by
// exception; a sink destroyed without finish() cleans up without throwing.
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual void write(const Image& frame) = 0;
  virtual void finish() = 0;
  virtual int frames() const = 0;
  virtual std::string describe() const = 0;  // "video renders/ep.mp4", "frames renders/ep/"
};

struct VideoOptions {
  double fps = 30;
  int crf = 23;  // x264 quality: lower is better and bigger
  std::string preset = "veryfast";
  std::string ffmpeg = "ffmpeg";  // program name or path, looked up on PATH
  // An ffmpeg that takes no bytes of a frame for this long (or, once its input is closed,
  // does not exit within it) has stopped: it is killed and the video fails with a message,
  // instead of the run hanging.
  double stall_seconds = 30;
};

// Streams frames to ffmpeg. The process is started without a shell (posix_spawnp), its stderr
// kept in a temporary file for the error message; a missing ffmpeg is reported at
// construction with what to install.
class VideoWriter final : public FrameSink {
 public:
  VideoWriter(std::string path, int width, int height, VideoOptions options = {});
  ~VideoWriter() override;
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  void write(const Image& frame) override;
  // Closes ffmpeg's input, waits for it and throws std::runtime_error with its stderr when
  // it did not exit with status 0.
  void finish() override;
  int frames() const override { return frames_; }
  std::string describe() const override { return "video " + path_; }

 private:
  [[noreturn]] void fail(const std::string& what);
  // Waits for ffmpeg to exit, killing it when it has not after `seconds`; its wait status.
  int wait_child(double seconds);
  std::string child_stderr() const;

  std::string path_;
  int width_, height_;
  int fd_ = -1;      // our end of ffmpeg's stdin
  int err_fd_ = -1;  // ffmpeg's stderr (an unlinked temporary file)
  pid_t pid_ = -1;
  int frames_ = 0;
  double stall_seconds_ = 30;
};

// Writes DIR/frame_000000.png, frame_000001.png, … (DIR is created).
class PngSequenceWriter final : public FrameSink {
 public:
  explicit PngSequenceWriter(std::string dir);
  void write(const Image& frame) override;
  void finish() override {}
  int frames() const override { return frames_; }
  std::string describe() const override { return "frames " + dir_ + "/"; }

 private:
  std::string dir_;
  int frames_ = 0;
};

}  // namespace ropras3::sim::render
