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

// The window's contents under the panels: their background, the bed, then ImGui's draw lists.
// The bed is drawn straight into the window for a stepping run under a software renderer;
// otherwise into the view's framebuffer (again only for a new snapshot, camera, size or
// multisampling) and copied. The seconds the bed's drawing took (0: only copied).
double present(GuiSession& session, const WindowLayout& layout, int fb_w, int fb_h);

}  // namespace sievelab
