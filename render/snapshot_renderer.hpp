// Draws one sievelab::Snapshot (never the simulation's live state): the particles as ray-cast
// sphere impostors, the sieve as it is (woven tubes / plate bars / beads / floor) displaced by
// the vibration, the column as a translucent wall cut away towards the camera, and the blocked apertures as red squares
// filling their openings (the paper's Figs. 11-12).
//
//   auto context = create_offscreen_context();               // or the window's own context
//   auto renderer = SnapshotRenderer::create(&error);        // needs a current context
//   RgbaImage image;
//   renderer->render(snapshot, options, 1280, 720, image);   // off-screen, rows from the top
//   write_snapshot_png(*renderer, snapshot, options, 1280, 720, "frame.png");
//
// A window draws straight into its own framebuffer with draw(). Make and destroy the renderer
// with its context current (it owns GL objects of that context).
#pragma once
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "render/camera.hpp"
#include "render/colour_map.hpp"
#include "render/image.hpp"
#include "render/sieve_model.hpp"

namespace sievelab {

struct Snapshot;

// The colour scales a frame uses, for its key (render/frame_annotation.hpp).
struct FrameScales {
  float particle_max = 0;  // speed (m/s) or height above the mesh (m) at the top of the scale
  bool dwell_map = false;  // blocked apertures coloured by dwell (else the palette's red)
  float dwell_max_s = 0;
};

struct RenderOptions {
  ViewPreset view = ViewPreset::oblique;
  std::optional<Camera> camera;        // overrides the preset (a window's orbit camera)
  ColourBy colour_by = ColourBy::size_class;
  float speed_max_mps = 0;             // top of the speed scale; 0: the snapshot's fastest
  float height_max_m = 0;              // top of the height scale above the mesh; 0: the highest
  bool show_column = true;             // when the snapshot has one
  // In the top view, paint the blocked apertures again over the bed (translucent), so that
  // the blocking map reads even where the blocking particle hides its aperture.
  bool blocked_overlay_in_top_view = true;
  // The same in the oblique and side views, where the bed lies over the mesh (fainter).
  bool blocked_overlay_in_bed_views = true;
  // In the top view, colour each blocked aperture by the dwell of its plug (viridis, 0 to
  // dwell_max_s) instead of red, when some plug has a dwell (ApertureState::dwell_s).
  bool dwell_colours_in_top_view = true;
  float dwell_max_s = 0;               // top of the dwell scale; 0: the snapshot's longest
  int samples = 4;                     // multisampling of render() (0: none)
  Palette palette;
  // Which spheres are drawn (a window's filters; all of them by default): none (the top view
  // as a bare blocking map), one size class, or those on the near side of a vertical cut
  // plane y <= cut_y_max_m through the bed.
  bool show_particles = true;
  bool show_small = true, show_large = true;
  float cut_y_max_m = std::numeric_limits<float>::infinity();
  // Spheres that plug an aperture (ApertureState::particle_id of a blocked one) drawn in the
  // blocked-aperture colour, whatever colour_by says.
  bool highlight_plugging = false;
};

class SnapshotRenderer {
 public:
  // Builds the shaders and buffers in the current context (entry points loaded, e.g. by
  // create_offscreen_context). Returns nullptr with the reason in *error.
  static std::unique_ptr<SnapshotRenderer> create(std::string* error = nullptr);
  ~SnapshotRenderer();
  SnapshotRenderer(const SnapshotRenderer&) = delete;
  SnapshotRenderer& operator=(const SnapshotRenderer&) = delete;

  // The camera a frame of this size uses (options.camera, or the preset over the snapshot).
  static Camera camera_for(const Snapshot& snapshot, const RenderOptions& options, int width_px, int height_px);

  // The scales draw() uses for this snapshot and these options.
  static FrameScales scales_for(const Snapshot& snapshot, const RenderOptions& options);
  // The woven wires' tessellation draw() uses for this frame: finer the thicker they look
  // (render/sieve_model.hpp, wire_detail_for).
  static WireDetail wire_detail(const Snapshot& snapshot, const Camera& camera, int width_px, int height_px);
  // How far from the axis the sieve is drawn: out to the column's wall, or to the mesh's
  // countable circle without a column size.
  static double sieve_clip_radius_m(const Snapshot& snapshot);

  // Clears and draws into the framebuffer bound now, in the viewport (x0, y0, width, height)
  // (x0, y0 from its bottom-left corner); the clear is limited to that rectangle, so a window
  // can take the bed at its view's place among its other contents.
  void draw(const Snapshot& snapshot, const RenderOptions& options, int width_px, int height_px, int x0_px = 0,
            int y0_px = 0);

  // Draws off-screen and reads the frame back (RGBA, rows from the top, opaque).
  bool render(const Snapshot& snapshot, const RenderOptions& options, int width_px, int height_px,
              RgbaImage& out, std::string* error = nullptr);

 private:
  SnapshotRenderer();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// render() then write_png().
bool write_snapshot_png(SnapshotRenderer& renderer, const Snapshot& snapshot, const RenderOptions& options,
                        int width_px, int height_px, const std::string& path, std::string* error = nullptr);

}  // namespace sievelab
