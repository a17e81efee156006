// The stamp and the key drawn over a frame of the bed, so that a picture taken out of its
// report still says what it shows. The stamp (top left): t, F, A and the mesh. The key (bottom
// left): the size classes with their diameters (or the colour bar of speed or height, with
// units), the blocked-aperture colour with the count, and in the top view's dwell map the
// colour bar of plug dwell time. Laid out as plot primitives (plot_layout.hpp), drawn by the
// plot back end on a transparent layer and laid over the frame.
//
//   FrameAnnotation note;  note.labels = {28, 1.5e-3, "woven"};
//   RgbaImage frame;
//   render_annotated_frame(bed, plots, snapshot, options, note, 1280, 720, frame, &error);
#pragma once
#include <cmath>
#include <string>

#include "render/image.hpp"
#include "render/plot_layout.hpp"
#include "render/snapshot_renderer.hpp"

namespace sievelab {

class PlotRenderer;

// What the stamp says besides the snapshot's own time (a snapshot carries no F or A).
struct FrameLabels {
  double frequency_hz = NAN, amplitude_m = NAN;  // NaN: left out
  std::string mesh;                              // "woven", "plate", ...; empty: the snapshot's kind
};

struct FrameAnnotation {
  bool stamp = true;
  bool key = true;
  FrameLabels labels;
  bool any() const { return stamp || key; }
};

// The primitives of the stamp and key for a width x height frame (transparent background).
PlotPrimitives layout_frame_annotation(const Snapshot& snapshot, const RenderOptions& options,
                                       const FrameAnnotation& annotation, int width_px, int height_px,
                                       const TextWidth& text_width = {});

// "t = 0.500 s   F = 28 Hz   A = 1.5 mm   woven mesh"
std::string frame_stamp_text(const Snapshot& snapshot, const FrameLabels& labels);

// Lays `layer` (premultiplied RGBA, as the plot back end draws on a transparent clear) over
// `frame` (opaque); both the same size.
void composite_over(RgbaImage& frame, const RgbaImage& layer);

// The frame (SnapshotRenderer::render) with its stamp and key (when asked) laid over it. Both
// renderers live in the context current now.
bool render_annotated_frame(SnapshotRenderer& bed, PlotRenderer& plots, const Snapshot& snapshot,
                            const RenderOptions& options, const FrameAnnotation& annotation, int width_px,
                            int height_px, RgbaImage& out, std::string* error = nullptr);

}  // namespace sievelab
