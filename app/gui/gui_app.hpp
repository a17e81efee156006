// The window: GLFW + ImGui + the shared renderer over a SimulationThread. Returns the exit
// status: 0 done, 1 no window could be opened (no display, no GL 3.3) or the scripted run
// timed out, 2 bad input (scene, flags), 3 the run was stopped by a stability guard (scripted).
#pragma once
#include "app/gui/gui_options.hpp"

namespace sievelab {

int run_gui(const GuiOptions& options);

}  // namespace sievelab
