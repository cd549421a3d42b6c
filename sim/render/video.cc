#include "sim/render/video.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <thread>
#include <vector>

extern char** environ;

namespace ropras3::sim::render {
namespace {

void make_parent_dirs(const std::string& path) {
  const auto parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  if (ec)
    throw std::runtime_error("cannot create folder '" + parent.string() + "': " + ec.message());
}

}  // namespace

VideoWriter::VideoWriter(std::string path, int width, int height, VideoOptions o)
    : path_(std::move(path)), width_(width), height_(height), stall_seconds_(o.stall_seconds) {
  if (width <= 0 || height <= 0)
    throw std::invalid_argument(
        fmt::format("video '{}': bad frame size {}x{}", path_, width, height));
  if (!(o.fps > 0 && o.fps <= 1000))
    throw std::invalid_argument(fmt::format("video '{}': bad frame rate {}", path_, o.fps));
  if (!(o.stall_seconds > 0 && o.stall_seconds <= 86400))
    throw std::invalid_argument(
        fmt::format("video '{}': bad stall timeout {} s", path_, o.stall_seconds));
  make_parent_dirs(path_);

  // A socket rather than a pipe for ffmpeg's stdin: send(MSG_NOSIGNAL) turns a dead encoder
  // into an error return instead of a SIGPIPE that would kill the whole run.
  int sv[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0)
    throw std::runtime_error(std::string("video: socketpair failed: ") + std::strerror(errno));
  err_fd_ = memfd_create("ffmpeg-stderr", MFD_CLOEXEC);
  if (err_fd_ < 0) {
    close(sv[0]);
    close(sv[1]);
    throw std::runtime_error(std::string("video: memfd_create failed: ") + std::strerror(errno));
  }

  const std::vector<std::string> args = {
      o.ffmpeg, "-hide_banner", "-loglevel", "error", "-nostdin", "-y", "-f", "rawvideo",
      "-pix_fmt", "rgb24", "-video_size", fmt::format("{}x{}", width, height), "-framerate",
      fmt::format("{}", o.fps), "-i", "pipe:0", "-an",
      // yuv420p needs even sizes: pad odd ones by a pixel rather than refuse them.
      "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-preset", o.preset, "-crf",
      std::to_string(o.crf), "-pix_fmt", "yuv420p", "-movflags", "+faststart", path_};
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);

  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, sv[1], 0);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&fa, err_fd_, 2);
  const int rc = posix_spawnp(&pid_, o.ffmpeg.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  close(sv[1]);
  fd_ = sv[0];
  if (rc != 0) {
    pid_ = -1;
    close(fd_);
    fd_ = -1;
    close(err_fd_);
    err_fd_ = -1;
    if (rc == ENOENT)
      throw std::runtime_error(fmt::format(
          "cannot write video '{}': '{}' was not found on PATH; install ffmpeg (apt-get install "
          "ffmpeg, or bash tools/setup.sh) or write PNG frames with --frames DIR",
          path_, o.ffmpeg));
    throw std::runtime_error(fmt::format("cannot write video '{}': starting '{}' failed: {}", path_,
                                         o.ffmpeg, std::strerror(rc)));
  }
}

VideoWriter::~VideoWriter() {
  if (fd_ >= 0) close(fd_);
  if (pid_ > 0) wait_child(stall_seconds_);
  if (err_fd_ >= 0) close(err_fd_);
}

void VideoWriter::write(const Image& frame) {
  if (pid_ <= 0) throw std::logic_error("video '" + path_ + "': write after finish");
  if (frame.width != width_ || frame.height != height_ ||
      frame.rgb.size() != std::size_t(width_) * height_ * 3)
    throw std::invalid_argument(fmt::format("video '{}': frame is {}x{}, the video is {}x{}", path_,
                                            frame.width, frame.height, width_, height_));
  const std::uint8_t* p = frame.rgb.data();
  std::size_t left = frame.rgb.size();
  // Non-blocking sends, each wait for room bounded: an ffmpeg alive but no longer reading
  // would otherwise block the episode forever.
  const int stall_ms = int(stall_seconds_ * 1000);
  while (left > 0) {
    const ssize_t n = send(fd_, p, left, MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n < 0) {
      if (errno == EINTR) continue;
      if (errno == EAGAIN || errno == EWOULDBLOCK) {
        pollfd room{fd_, POLLOUT, 0};
        const int ready = poll(&room, 1, stall_ms);
        if (ready == 0)
          fail(fmt::format("ffmpeg stopped reading after {} frames (no input taken for {:g} s)",
                           frames_, stall_seconds_));
        if (ready < 0 && errno != EINTR)
          fail(fmt::format("waiting for ffmpeg failed: {}", std::strerror(errno)));
        continue;
      }
      fail(fmt::format("ffmpeg stopped reading after {} frames ({})", frames_,
                       std::strerror(errno)));
    }
    p += n;
    left -= std::size_t(n);
  }
  ++frames_;
}

void VideoWriter::finish() {
  if (pid_ <= 0) return;
  close(fd_);
  fd_ = -1;
  const int status = wait_child(stall_seconds_);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
  const std::string how = WIFEXITED(status)
                              ? fmt::format("ffmpeg exited with status {}", WEXITSTATUS(status))
                              : fmt::format("ffmpeg was killed by signal {}", WTERMSIG(status));
  throw std::runtime_error(
      fmt::format("cannot write video '{}': {}: {}", path_, how, child_stderr()));
}

void VideoWriter::fail(const std::string& what) {
  if (fd_ >= 0) close(fd_);
  fd_ = -1;
  if (pid_ > 0) wait_child(stall_seconds_);
  throw std::runtime_error(
      fmt::format("cannot write video '{}': {}: {}", path_, what, child_stderr()));
}

int VideoWriter::wait_child(double seconds) {
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  for (;;) {
    const pid_t r = waitpid(pid_, &status, WNOHANG);
    if (r == pid_ || (r < 0 && errno != EINTR)) break;
    if (std::chrono::steady_clock::now() >= deadline) {
      kill(pid_, SIGKILL);  // stuck: its input is closed and it has had its time
      while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
      }
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  pid_ = -1;
  return status;
}

std::string VideoWriter::child_stderr() const {
  if (err_fd_ < 0) return "(no error output)";
  std::string out;
  char buf[4096];
  off_t at = 0;
  for (ssize_t n; (n = pread(err_fd_, buf, sizeof buf, at)) > 0 && out.size() < 16384; at += n)
    out.append(buf, std::size_t(n));
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out.empty() ? "(no error output)" : out;
}

PngSequenceWriter::PngSequenceWriter(std::string dir) : dir_(std::move(dir)) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec || !std::filesystem::is_directory(dir_))
    throw std::runtime_error("cannot create frames folder '" + dir_ +
                             "': " + (ec ? ec.message() : "not a folder"));
}

void PngSequenceWriter::write(const Image& frame) {
  write_png(frame, fmt::format("{}/frame_{:06d}.png", dir_, frames_));
  ++frames_;
}

}  // namespace ropras3::sim::render
