// Helpers shared by the rendering tests: load inline MJCF, compare colours.
#pragma once

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/render/offscreen.h"
#include "sim/render/video.h"
#include "sim/world/mujoco_errors.h"

namespace ropras3::sim::testing {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

inline ModelPtr load_inline(const std::string& xml) {
  world::install_mujoco_handlers();
  std::array<char, 1024> err{};
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  if (mj_makeEmptyFileVFS(&vfs, "inline.xml", int(xml.size() + 1)) != 0)
    throw std::runtime_error("VFS full");
  std::memcpy(vfs.filedata[vfs.nfile - 1], xml.c_str(), xml.size() + 1);
  mjModel* m = mj_loadXML("inline.xml", &vfs, err.data(), int(err.size()));
  mj_deleteVFS(&vfs);
  if (!m) throw std::runtime_error(std::string("inline MJCF: ") + err.data());
  return ModelPtr(m);
}

inline ModelPtr load_file(const std::string& path) {
  world::install_mujoco_handlers();
  std::array<char, 1024> err{};
  mjModel* m = mj_loadXML(path.c_str(), nullptr, err.data(), int(err.size()));
  if (!m) throw std::runtime_error(path + ": " + err.data());
  return ModelPtr(m);
}

// Chromaticity: colour with brightness divided out, so lighting matters less.
inline Eigen::Vector3d chroma(double r, double g, double b) {
  const double s = r + g + b + 1e-9;
  return Eigen::Vector3d(r / s, g / s, b / s);
}
inline Eigen::Vector3d chroma_at(const render::Image& img, int x, int y) {
  const auto* p = img.at(x, y);
  return chroma(p[0], p[1], p[2]);
}
inline Eigen::Vector3d chroma_of(const float* rgba) {
  return chroma(rgba[0], rgba[1], rgba[2]);
}

// Mean absolute channel difference of two images in a (2r+1)² window.
inline double window_diff(const render::Image& a, const render::Image& b, int x, int y, int r) {
  double sum = 0;
  int n = 0;
  for (int yy = std::max(0, y - r); yy <= std::min(a.height - 1, y + r); ++yy)
    for (int xx = std::max(0, x - r); xx <= std::min(a.width - 1, x + r); ++xx) {
      for (int c = 0; c < 3; ++c) sum += std::abs(int(a.at(xx, yy)[c]) - int(b.at(xx, yy)[c]));
      n += 3;
    }
  return n ? sum / n : 0;
}

// A frame sink that keeps every frame in memory.
class MemorySink final : public render::FrameSink {
 public:
  void write(const render::Image& frame) override { images.push_back(frame); }
  void finish() override { finished = true; }
  int frames() const override { return int(images.size()); }
  std::string describe() const override { return "memory"; }
  std::vector<render::Image> images;
  bool finished = false;
};

// A width × height image with every byte `value`.
inline render::Image blank_image(int width, int height, std::uint8_t value = 0) {
  render::Image img;
  img.width = width;
  img.height = height;
  img.rgb.assign(std::size_t(width) * height * 3, value);
  return img;
}

}  // namespace ropras3::sim::testing
