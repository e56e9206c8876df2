// Headless pictures: the off-screen renderer draws the simulated robot (EGL, no display),
// follows it, writes PNGs, and the video writer makes an MP4 through ffmpeg.
#include <gtest/gtest.h>

#include <cstdio>
#include <dwmpc/model/urdf_loader.hpp>
#include <dwmpc/mujoco/renderer.hpp>
#include <filesystem>
#include <fstream>

#include "test_helpers.hpp"

using namespace dwmpc;

namespace {

struct Standing {
  Standing() : model(loadUrdf(test::robotPath("quadruped"))), sim(model, mjcf(), feet()) {
    q = test::crouchedPose(model);
    sim.setState(q, VecX::Zero(model.nv));
  }
  static std::string mjcf() { return std::string(DWMPC_CONFIG_DIR) + "/robots/quadruped.xml"; }
  static std::vector<std::string> feet() { return {"FL_foot", "FR_foot", "RL_foot", "RR_foot"}; }
  RobotModel model;
  Simulator sim;
  VecX q;
};

/// Mean absolute difference of two images' pixels in a window (x0, y0, w, h).
double difference(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b, int width, int x0,
                  int y0, int w, int h) {
  double sum = 0.0;
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x)
      for (int c = 0; c < 3; ++c) {
        const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3 + c;
        sum += std::abs(static_cast<int>(a[i]) - static_cast<int>(b[i]));
      }
  return sum / (3.0 * w * h);
}

/// The share of dark pixels (the robot's links and shadow; floor and sky are light) in a window.
double darkShare(const std::vector<unsigned char>& a, int width, int x0, int y0, int w, int h) {
  int dark = 0;
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x) {
      const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
      dark += (a[i] + a[i + 1] + a[i + 2]) / 3 < 80;
    }
  return static_cast<double>(dark) / (w * h);
}

}  // namespace

TEST(OffscreenRenderer, DrawsTheRobotWhereTheCameraLooks) {
  Standing s;
  OffscreenRenderer r(s.sim, 320, 240);
  r.render(s.sim);
  const std::vector<unsigned char> standing = r.rgb();
  ASSERT_EQ(standing.size(), 320u * 240u * 3u);
  // The robot (dark links) stands in the middle of the picture, over a light floor and sky.
  EXPECT_GT(darkShare(standing, 320, 80, 40, 160, 140), 0.05);
  EXPECT_EQ(darkShare(standing, 320, 0, 0, 40, 20), 0.0);
  EXPECT_EQ(darkShare(standing, 320, 0, 200, 40, 40), 0.0);
  // Raising a leg changes the picture around the robot far more than the sky's corner.
  VecX q = s.q;
  q[7 + 1] = -0.5;  // FL thigh forward
  q[7 + 2] = -2.5;
  s.sim.setState(q, VecX::Zero(s.model.nv));
  r.render(s.sim);
  const double centre = difference(standing, r.rgb(), 320, 80, 60, 160, 120);
  EXPECT_GT(centre, 5.0 * difference(standing, r.rgb(), 320, 0, 0, 40, 20));
  // The camera follows the trunk: three metres on, the robot is still in the centre.
  VecX moved = s.q;
  moved[0] += 3.0;
  s.sim.setState(moved, VecX::Zero(s.model.nv));
  r.render(s.sim);
  EXPECT_GT(darkShare(r.rgb(), 320, 80, 40, 160, 140), 0.05);
}

TEST(OffscreenRenderer, WritesAPngWithTheImageSize) {
  Standing s;
  OffscreenRenderer r(s.sim, 200, 120);
  r.render(s.sim);
  const auto path = std::filesystem::temp_directory_path() / "dwmpc_test_snapshot.png";
  r.savePng(path.string());
  std::ifstream f(path, std::ios::binary);
  std::vector<unsigned char> head(24);
  f.read(reinterpret_cast<char*>(head.data()), 24);
  ASSERT_TRUE(f.good());
  const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  EXPECT_TRUE(std::equal(signature, signature + 8, head.begin()));
  auto be32 = [&](int at) {
    return (head[at] << 24) | (head[at + 1] << 16) | (head[at + 2] << 8) | head[at + 3];
  };
  EXPECT_EQ(be32(16), 200);  // IHDR width, height
  EXPECT_EQ(be32(20), 120);
  EXPECT_THROW(r.savePng("/no/such/dir/x.png"), std::runtime_error);
  std::filesystem::remove(path);
}

TEST(VideoWriter, MakesAnMp4ThroughFfmpeg) {
  Standing s;
  OffscreenRenderer r(s.sim, 160, 120);
  const auto path = std::filesystem::temp_directory_path() / "dwmpc_test_video.mp4";
  std::filesystem::remove(path);
  VideoWriter video(path.string(), 160, 120, 30.0);
  for (int i = 0; i < 10; ++i) {
    VecX q = s.q;
    q[7 + 1] = 0.8 - 0.1 * i;
    s.sim.setState(q, VecX::Zero(s.model.nv));
    r.render(s.sim);
    video.add(r.rgb());
  }
  EXPECT_THROW(video.add(std::vector<unsigned char>(10)), std::runtime_error);  // wrong frame size
  video.close();
  ASSERT_TRUE(std::filesystem::exists(path));
  std::ifstream f(path, std::ios::binary);
  char box[8];
  f.read(box, 8);
  EXPECT_EQ(std::string(box + 4, 4), "ftyp");  // an ISO media file
  std::filesystem::remove(path);
}
