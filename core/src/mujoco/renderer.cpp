#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <png.h>

#include <algorithm>
#include <csignal>
#include <dwmpc/mujoco/renderer.hpp>
#include <stdexcept>

#include "simulator_impl.hpp"

namespace dwmpc {

namespace {

/// The shell's single-quoted form of s.
std::string shellQuoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string eglError(const std::string& what) {
  char code[16];
  std::snprintf(code, sizeof(code), "0x%04x", eglGetError());
  return "off-screen rendering: " + what + " failed (EGL error " + code +
         "); headless rendering needs Mesa's EGL (Debian: libegl-mesa0, libgl1-mesa-dri)";
}

}  // namespace

struct OffscreenRenderer::Impl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  mjvScene scene;
  mjvCamera camera;
  mjvOption option;
  mjrContext gl;
  std::vector<unsigned char> flipped;  // the pixels as OpenGL reads them (bottom row first)
  bool scene_made = false, gl_made = false;
  ~Impl() {
    if (gl_made) mjr_freeContext(&gl);
    if (scene_made) mjv_freeScene(&scene);
    if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
    if (display != EGL_NO_DISPLAY) eglTerminate(display);
  }
};

OffscreenRenderer::OffscreenRenderer(const Simulator& sim, int width, int height, CameraView view)
    : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  if (width <= 0 || height <= 0)
    throw std::runtime_error("off-screen rendering: the image size must be positive");
  Impl& r = *impl_;
  auto platformDisplay =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (platformDisplay)
    r.display = platformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (r.display == EGL_NO_DISPLAY) throw std::runtime_error(eglError("opening a surfaceless EGL display"));
  EGLint major = 0, minor = 0;
  if (!eglInitialize(r.display, &major, &minor)) throw std::runtime_error(eglError("eglInitialize"));
  const EGLint attributes[] = {EGL_SURFACE_TYPE,
                               EGL_PBUFFER_BIT,
                               EGL_RED_SIZE,
                               8,
                               EGL_GREEN_SIZE,
                               8,
                               EGL_BLUE_SIZE,
                               8,
                               EGL_DEPTH_SIZE,
                               24,
                               EGL_RENDERABLE_TYPE,
                               EGL_OPENGL_BIT,
                               EGL_NONE};
  EGLConfig config;
  EGLint configs = 0;
  if (!eglChooseConfig(r.display, attributes, &config, 1, &configs) || configs < 1)
    throw std::runtime_error(eglError("choosing an OpenGL configuration"));
  if (!eglBindAPI(EGL_OPENGL_API)) throw std::runtime_error(eglError("binding desktop OpenGL"));
  r.context = eglCreateContext(r.display, config, EGL_NO_CONTEXT, nullptr);
  if (r.context == EGL_NO_CONTEXT) throw std::runtime_error(eglError("creating an OpenGL context"));
  if (!eglMakeCurrent(r.display, EGL_NO_SURFACE, EGL_NO_SURFACE, r.context))
    throw std::runtime_error(eglError("making the context current"));

  mjModel* m = sim.impl_->m;
  m->vis.global.offwidth = std::max(m->vis.global.offwidth, width);
  m->vis.global.offheight = std::max(m->vis.global.offheight, height);
  mjv_defaultScene(&r.scene);
  mjv_defaultCamera(&r.camera);
  mjv_defaultOption(&r.option);
  mjr_defaultContext(&r.gl);
  mjv_makeScene(m, &r.scene, 2000);
  r.scene_made = true;
  mjr_makeContext(m, &r.gl, mjFONTSCALE_100);
  r.gl_made = true;
  mjr_setBuffer(mjFB_OFFSCREEN, &r.gl);
  if (r.gl.currentBuffer != mjFB_OFFSCREEN || r.gl.offWidth < width || r.gl.offHeight < height)
    throw std::runtime_error("off-screen rendering: MuJoCo could not make a " + std::to_string(width) +
                             " x " + std::to_string(height) + " off-screen buffer");
  // A free camera aimed at the trunk at every render: MuJoCo's tracking camera filters its
  // motion, so sparse snapshots would lag behind the robot.
  r.camera.type = mjCAMERA_FREE;
  view_distance_ = view.distance;
  r.camera.azimuth = view.azimuth;
  r.camera.elevation = view.elevation;
  rgb_.resize(static_cast<std::size_t>(width) * height * 3);
}

OffscreenRenderer::~OffscreenRenderer() = default;

void OffscreenRenderer::render(const Simulator& sim) {
  Impl& r = *impl_;
  eglMakeCurrent(r.display, EGL_NO_SURFACE, EGL_NO_SURFACE, r.context);
  mjModel* m = sim.impl_->m;
  mjData* d = sim.impl_->d;
  mj_forward(m, d);  // positions of the current state (a step leaves them one step behind)
  for (int k = 0; k < 3; ++k) r.camera.lookat[k] = d->xpos[3 * sim.impl_->trunk + k];
  // A tall robot (a humanoid's trunk a metre up) seen whole, feet included: farther away.
  const double trunk_height = d->xpos[3 * sim.impl_->trunk + 2] - d->geom_xpos[3 * sim.impl_->floor + 2];
  r.camera.distance = std::max(view_distance_, 2.5 * trunk_height);
  mjv_updateScene(m, d, &r.option, nullptr, &r.camera, mjCAT_ALL, &r.scene);
  const mjrRect viewport = {0, 0, width_, height_};
  mjr_render(viewport, &r.scene, &r.gl);
  r.flipped.resize(rgb_.size());  // allocated once: a video renders every frame
  mjr_readPixels(r.flipped.data(), nullptr, viewport, &r.gl);
  const std::size_t row = static_cast<std::size_t>(width_) * 3;
  for (int y = 0; y < height_; ++y)  // OpenGL's first row is the bottom one
    std::copy_n(&r.flipped[(height_ - 1 - y) * row], row, &rgb_[y * row]);
}

void OffscreenRenderer::savePng(const std::string& path) const {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw std::runtime_error(path + ": cannot write the snapshot");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    throw std::runtime_error(path + ": writing the PNG failed");
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, width_, height_, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  const std::size_t row = static_cast<std::size_t>(width_) * 3;
  for (int y = 0; y < height_; ++y) png_write_row(png, const_cast<png_bytep>(&rgb_[y * row]));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(f) != 0) throw std::runtime_error(path + ": writing the PNG failed");
}

VideoWriter::VideoWriter(const std::string& path, int width, int height, double fps)
    : path_(path), frame_bytes_(static_cast<std::size_t>(width) * height * 3) {
  const std::string cmd = "ffmpeg -loglevel error -y -f rawvideo -pix_fmt rgb24 -s " + std::to_string(width) +
                          "x" + std::to_string(height) + " -r " + std::to_string(fps) +
                          " -i - -c:v libx264 -pix_fmt yuv420p -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' " +
                          shellQuoted(path);
  // A dead ffmpeg must make fwrite fail with an error, not kill this process.
  std::signal(SIGPIPE, SIG_IGN);
  pipe_ = popen(cmd.c_str(), "w");
  if (!pipe_) throw std::runtime_error(path + ": cannot start ffmpeg (Debian: apt-get install ffmpeg)");
}

VideoWriter::~VideoWriter() {
  if (pipe_) pclose(pipe_);
}

void VideoWriter::add(const std::vector<unsigned char>& rgb) {
  if (!pipe_ || rgb.size() != frame_bytes_) throw std::runtime_error(path_ + ": a frame of the wrong size");
  if (std::fwrite(rgb.data(), 1, rgb.size(), pipe_) != rgb.size())
    throw std::runtime_error(path_ + ": ffmpeg stopped taking frames (is ffmpeg installed?)");
}

void VideoWriter::close() {
  if (!pipe_) return;
  const int status = pclose(pipe_);
  pipe_ = nullptr;
  if (status != 0)
    throw std::runtime_error(path_ + ": ffmpeg failed (exit status " + std::to_string(status) +
                             "; Debian: apt-get install ffmpeg)");
}

}  // namespace dwmpc
