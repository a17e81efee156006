// The 3D view's bed in the window: drawn into the view's own framebuffer (view_framebuffer.hpp)
// and copied into the window on every frame, or, while a run steps under a software renderer,
// drawn straight into the window at the view's place.
#pragma once
#include <chrono>

#include "app/gui/gui_session.hpp"
#include "app/gui/window_layout.hpp"
#include "render/snapshot_renderer.hpp"

namespace sievelab {

using Clock = std::chrono::steady_clock;
inline double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Whether the simulation thread is stepping (running, or settling the bed).
bool stepping(const SimFrame& frame);

// The renderer's options for the window's view settings.
RenderOptions render_options(const ViewSettings& view, const Snapshot& snapshot, int width, int height);

// The bed into the view's framebuffer, drawn again only for a new snapshot, a new camera, a new
// size or new multisampling; the seconds its drawing took (0: not drawn here).
double draw_bed(GuiSession& session, const WindowLayout& layout);

// The window's contents under the panels: their background, the bed (drawn here for a stepping
// run under a software renderer, else copied from the view's framebuffer), then ImGui's draw
// lists. The seconds the bed's drawing took here (0: copied).
double present(GuiSession& session, const WindowLayout& layout, int fb_w, int fb_h);

}  // namespace sievelab
