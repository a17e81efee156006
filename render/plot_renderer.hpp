// The OpenGL back end of the plots: draws PlotPrimitives (plot_layout.hpp) off-screen with
// lines as quads and text from a stb_truetype font atlas, and writes PNGs.
//
//   write_plot_png(residue_time_plot(runs), 900, 560, "out/residue.png", &error);
//
// or, with a context already current (e.g. next to a SnapshotRenderer):
//   auto plots = PlotRenderer::create(&error);
//   plots->render(spec, 900, 560, image);
#pragma once
#include <memory>
#include <string>

#include "render/image.hpp"
#include "render/plot_layout.hpp"

namespace sievelab {

class PlotRenderer {
 public:
  // Needs a current context with the GL entry points loaded.
  static std::unique_ptr<PlotRenderer> create(std::string* error = nullptr);
  ~PlotRenderer();
  PlotRenderer(const PlotRenderer&) = delete;
  PlotRenderer& operator=(const PlotRenderer&) = delete;

  // Text widths of this back end's font, for layout_plot.
  TextWidth text_measure();

  // Clears to the background and draws into the framebuffer bound now (viewport 0, 0, w, h).
  void draw(const PlotPrimitives& primitives);
  // Off-screen with `samples`x multisampling (0: none, for layers of axis-aligned boxes and
  // text, which the font's coverage already smooths); RGBA rows from the top.
  bool render(const PlotPrimitives& primitives, RgbaImage& out, std::string* error = nullptr, int samples = 4);
  // layout_plot with this font, then render.
  bool render(const PlotSpec& spec, int width_px, int height_px, RgbaImage& out, const PlotStyle& style = {},
              std::string* error = nullptr);

 private:
  PlotRenderer();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Makes an off-screen context of its own, lays out, renders and writes the PNG. The context
// is gone afterwards: a caller with its own context makes it current again before drawing.
bool write_plot_png(const PlotSpec& spec, int width_px, int height_px, const std::string& path,
                    std::string* error = nullptr, const PlotStyle& style = {});

// Several plots of one size through one context (made for them and gone afterwards), in order;
// stops at the first that fails.
struct PlotFile {
  PlotSpec spec;
  std::string path;
};
bool write_plot_pngs(const std::vector<PlotFile>& plots, int width_px, int height_px, std::string* error = nullptr,
                     const PlotStyle& style = {});

}  // namespace sievelab
