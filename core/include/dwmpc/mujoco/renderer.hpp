#pragma once
// Headless pictures of a simulation: MuJoCo's renderer in an off-screen OpenGL context
// made with EGL on Mesa's surfaceless platform (no display, no window; software rendering
// when there is no GPU), a camera that follows the trunk, PNG snapshots, and MP4 video
// through an ffmpeg process.

#include <cstdio>
#include <dwmpc/mujoco/simulator.hpp>
#include <memory>
#include <string>
#include <vector>

namespace dwmpc {

struct CameraView {
  double distance = 1.6;     // [m] from the trunk, at least 2.5 times its height above the floor
  double azimuth = 135.0;    // [deg] around the vertical
  double elevation = -20.0;  // [deg]
};

class OffscreenRenderer {
 public:
  /// Throws std::runtime_error naming what failed (EGL display, context, MuJoCo's
  /// buffers) when no headless OpenGL context can be made.
  OffscreenRenderer(const Simulator& sim, int width, int height, CameraView view = {});
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  /// Renders the simulator's current state; rgb() holds it, top row first.
  void render(const Simulator& sim);
  const std::vector<unsigned char>& rgb() const { return rgb_; }
  /// Writes the last render; throws std::runtime_error naming the file on failure.
  void savePng(const std::string& path) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_, height_;
  double view_distance_ = 1.6;
  std::vector<unsigned char> rgb_;
};

/// Frames in, H.264 MP4 out, through `ffmpeg` on the PATH.
class VideoWriter {
 public:
  /// Throws std::runtime_error when ffmpeg cannot be started.
  VideoWriter(const std::string& path, int width, int height, double fps);
  ~VideoWriter();
  void add(const std::vector<unsigned char>& rgb);
  /// Waits for ffmpeg; throws std::runtime_error naming the file when it failed.
  void close();

 private:
  std::string path_;
  FILE* pipe_ = nullptr;
  std::size_t frame_bytes_;
};

}  // namespace dwmpc
