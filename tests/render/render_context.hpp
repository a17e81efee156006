// One off-screen context and renderers shared by the render tests (made current again for
// every use, since some tests make contexts of their own), and pixel helpers.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "render/gl_context.hpp"
#include "render/image.hpp"
#include "render/plot_renderer.hpp"
#include "render/snapshot_renderer.hpp"

namespace sievelab::test {

struct SharedGl {
  std::unique_ptr<GlContext> context;
  std::unique_ptr<SnapshotRenderer> scene;
  std::unique_ptr<PlotRenderer> plots;
  std::string error;
};

// nullptr (with the reason in the test log) when this machine has no off-screen GL.
inline SharedGl* shared_gl() {
  static SharedGl gl = [] {
    SharedGl g;
    g.context = create_offscreen_context(OffscreenBackend::automatic, &g.error);
    if (g.context) g.scene = SnapshotRenderer::create(&g.error);
    if (g.scene) g.plots = PlotRenderer::create(&g.error);
    return g;
  }();
  if (!gl.plots || !activate_gl_context(*gl.context, &gl.error)) {
    ADD_FAILURE() << "no off-screen GL: " << gl.error;
    return nullptr;
  }
  return &gl;
}

// Colour of a pixel in [0, 1].
inline Eigen::Vector3f rgb(const RgbaImage& image, int x, int y) {
  const auto p = image.at(x, y);
  return Eigen::Vector3f(p[0], p[1], p[2]) / 255.0f;
}
inline Eigen::Vector3f rgb(const RgbaImage& image, const Eigen::Vector2f& pixel) {
  return rgb(image, static_cast<int>(std::floor(pixel.x())), static_cast<int>(std::floor(pixel.y())));
}

// Largest difference of one channel.
inline float channel_distance(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

}  // namespace sievelab::test
