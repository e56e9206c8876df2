#pragma once
// Pictures of a closed-loop run, rendered headless (dwmpc/mujoco/renderer.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <dwmpc/mujoco/renderer.hpp>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace dwmpc::app {

/// Pictures of a run, rendered headless: PNG snapshots at the asked times (in order),
/// video frames at the video's rate. Nothing is rendered when none are asked for.
class ScenePictures {
 public:
  /// Snapshots at `snapshot_times` [s] into `picture_dir`; a video when `video_path` is set.
  ScenePictures(const Simulator& sim, std::vector<double> snapshot_times, std::string picture_dir,
                const std::string& video_path, int width, int height, double video_fps)
      : times_(std::move(snapshot_times)), dir_(std::move(picture_dir)), h_(sim.timestep()) {
    std::sort(times_.begin(), times_.end());
    if (!times_.empty() || !video_path.empty())
      renderer_ = std::make_unique<OffscreenRenderer>(sim, width, height);
    if (!video_path.empty()) video_ = std::make_unique<VideoWriter>(video_path, width, height, video_fps);
    steps_per_frame_ = std::max(1, static_cast<int>(std::round(1.0 / (video_fps * h_))));
  }
  /// At physics step `step` (time t): the frame and the snapshots due; written files go to `written`.
  void at(const Simulator& sim, int step, double t, std::vector<std::string>& written) {
    bool rendered = false;  // one render serves a video frame and a snapshot of the same step
    if (video_ && step % steps_per_frame_ == 0) {
      renderer_->render(sim);
      rendered = true;
      video_->add(renderer_->rgb());
    }
    for (; next_ < times_.size() && t + 0.5 * h_ >= times_[next_]; ++next_) {
      char name[64];
      std::snprintf(name, sizeof(name), "snapshot_%.2fs.png", times_[next_]);
      const std::string path = (std::filesystem::path(dir_) / name).string();
      if (!rendered) renderer_->render(sim);
      rendered = true;
      renderer_->savePng(path);
      written.push_back(path);
    }
  }
  void close() {
    if (video_) video_->close();
  }

 private:
  std::vector<double> times_;
  std::string dir_;
  double h_;
  std::size_t next_ = 0;
  int steps_per_frame_ = 1;
  std::unique_ptr<OffscreenRenderer> renderer_;
  std::unique_ptr<VideoWriter> video_;
};

}  // namespace dwmpc::app
