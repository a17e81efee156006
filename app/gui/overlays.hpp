// What the window draws over its 3D view: the F1 help (every key and mouse action, from the
// key table), the F2 info overlay (MuJoCo simulate's, for a sieve: time, rates, contacts,
// energy, dt against the critical step, and where the time goes) and the colour key of the
// particles and apertures.
#pragma once
#include <cstdint>

#include "app/gui/panels.hpp"
#include "render/snapshot_renderer.hpp"

namespace sievelab {

// Timing of the UI thread, smoothed like the simulation's (sim_loop.hpp SimStatus).
struct UiTimes {
  double frame_s = 0;     // one UI frame's work (panels, overlays, bed, present), no pacing sleep
  double draw_bed_s = 0;  // drawing the bed into the 3D view's framebuffer (when it is redrawn)
  double draw_s = 0;      // a frame from its events to the end of its swap (the steps use one core)
};

// What the overlays show of the snapshot on screen.
struct ShownSnapshot {
  const Snapshot& snapshot;
  int contacts = 0;       // particle pairs that overlap in it (count_contacts)
  bool replay = false;
};

// Particle-particle contacts of a snapshot: pairs closer than the sum of their radii (a sweep
// along x, O(n log n + n k)).
int count_contacts(const Snapshot& snapshot);

// The 3D view's own ImGui window: no background (the bed is copied in underneath), the mouse
// camera, and a line of text over the picture (phase, t, mesh, blocked apertures).
void draw_view_window(const WindowLayout& layout, ViewSettings& view, const SimFrame& frame, const Snapshot& shown);
void draw_help_overlay(WindowState& window, const WindowLayout& layout);
void draw_info_overlay(const PanelContext& context, const ShownSnapshot& shown, const UiTimes& times);
// The key of the colours the 3D view draws with: `scales` are the renderer's for the shown
// snapshot and the view's options (SnapshotRenderer::scales_for).
void draw_colour_key(const PanelContext& context, const FrameScales& scales);

}  // namespace sievelab
