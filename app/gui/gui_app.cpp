#include "app/gui/gui_app.hpp"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <thread>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include "app/cache/bed_cache.hpp"
#include "app/gui/bed_view.hpp"
#include "app/gui/frame_pacing.hpp"
#include "app/gui/gui_session.hpp"
#include "app/gui/numbered_file.hpp"
#include "app/gui/running_mean.hpp"
#include "app/scene/presets.hpp"
#include "app/scene/scene_file.hpp"
#include "render/embedded_font.hpp"
#include "render/gl_context.hpp"
#include "render/gl_api.hpp"

namespace sievelab {
namespace {

// The window's GL context, for the renderer (render/gl_context.hpp).
class GlfwContext final : public GlContext {
 public:
  explicit GlfwContext(GLFWwindow* window) : window_(window) {}
  bool make_current() override {
    glfwMakeContextCurrent(window_);
    return true;
  }
  GlGetProcAddress proc_address_function() const override {
    return [](const char* name) { return reinterpret_cast<GlProc>(glfwGetProcAddress(name)); };
  }
  std::string kind() const override { return "GLFW"; }

 private:
  GLFWwindow* window_;
};

void load_fonts(PlotFonts& fonts) {
  ImGuiIO& io = ImGui::GetIO();
  const FontBytes font = embedded_font();  // DejaVu Sans, as the PNG plots use
  const PlotStyle style;
  if (font.data) {
    ImFontConfig config;
    config.FontDataOwnedByAtlas = false;  // the bytes live in the binary
    auto* bytes = const_cast<unsigned char*>(font.data);
    const int size = static_cast<int>(font.size);
    fonts.regular = io.Fonts->AddFontFromMemoryTTF(bytes, size, style.font_px, &config);
    fonts.title = io.Fonts->AddFontFromMemoryTTF(bytes, size, style.title_font_px, &config);
  }
  if (!fonts.regular) {
    fonts.regular = io.Fonts->AddFontDefault();
    fonts.title = fonts.regular;
  }
}

void set_style() {
  ImGui::StyleColorsLight();
  ImGuiStyle& style = ImGui::GetStyle();
  style.Colors[ImGuiCol_WindowBg] = ImVec4(kPanelBackgroundRgb[0] / 255.0f, kPanelBackgroundRgb[1] / 255.0f,
                                           kPanelBackgroundRgb[2] / 255.0f, 1);
  style.WindowRounding = 0;
  style.FrameRounding = 2;
  style.WindowBorderSize = 1;
}

double mean_us(double wall_s, std::uint64_t steps) { return steps > 0 ? 1e6 * wall_s / static_cast<double>(steps) : 0.0; }

void print_summary(const SimFrame& frame, const SteppingFrames& frames) {
  const SimStatus& st = frame.status;
  const double rtf = st.run_wall_s > 0 ? st.run_sim_s / st.run_wall_s : 0;
  const double sps = st.run_wall_s > 0 ? static_cast<double>(st.run_steps) / st.run_wall_s : 0;
  std::printf("sievelab-gui: scene %s, run %llu, %s: t = %.4f s simulated in %.2f s of stepping (%llu steps, %.0f steps/s, "
              "real-time factor %.4f); settling %.1f s; window %.1f frames/s while the run stepped, %.1f ms each (events to swap; the bed %.1f ms of it); "
              "%.0f %% of the steps on the simulation thread alone (%.1f us each there, %.1f us on all threads)\n",
              st.scene.name.c_str(), static_cast<unsigned long long>(st.run_id), to_string(st.phase), st.run_sim_s,
              st.run_wall_s, static_cast<unsigned long long>(st.run_steps), sps, rtf, st.settle_wall_s,
              frames.frames_per_s(), frames.mean_draw_s() * 1e3, frames.mean_bed_s() * 1e3,
              st.run_steps > 0 ? 100.0 * static_cast<double>(st.run_solo_steps) / static_cast<double>(st.run_steps) : 0.0,
              mean_us(st.run_solo_wall_s, st.run_solo_steps), mean_us(st.run_pooled_wall_s, st.run_pooled_steps));
  if (!st.error.empty()) std::printf("sievelab-gui: %s\n", st.error.c_str());
  std::fflush(stdout);
}




GLFWwindow* open_window(const GuiOptions& o) {
  // Mesa's software renderer takes every core by default; the simulation needs one of them.
  // (An environment that sets LP_NUM_THREADS keeps its own value.)
  setenv("LP_NUM_THREADS", "1", 0);
  glfwSetErrorCallback([](int code, const char* text) { std::fprintf(stderr, "sievelab-gui: GLFW %d: %s\n", code, text); });
  if (!glfwInit()) {
    std::fprintf(stderr, "sievelab-gui: no window system (no DISPLAY? headless: xvfb-run -a sievelab-gui ...)\n");
    return nullptr;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_DEPTH_BITS, 24);  // a stepping run's bed is drawn into the window (present)
  GLFWwindow* window = glfwCreateWindow(o.width_px, o.height_px, "sievelab", nullptr, nullptr);
  if (!window) {
    std::fprintf(stderr, "sievelab-gui: could not open a %dx%d window with OpenGL 3.3 core\n", o.width_px, o.height_px);
    glfwTerminate();
    return nullptr;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(0);  // paced by the frame cap, not by the display
  return window;
}

void start_imgui(GuiSession& g) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // the layout is fixed; nothing to remember
  set_style();
  load_fonts(g.fonts);
  install_input_callbacks(g);  // first: ImGui's callbacks chain to these
  ImGui_ImplGlfw_InitForOpenGL(g.window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
}

void stop_imgui() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

// The newest frame of the run, into the plots' history and the replay ring.
void take_new_frame(GuiSession& g) {
  if (!g.sim.acquire()) return;
  const SimFrame& frame = g.sim.latest();
  g.history.update(frame);
  sync_panel_state(g.panels, frame);
  if (frame.status.phase == RunPhase::running || frame.status.phase == RunPhase::paused)
    g.ring.record(frame.snapshot, frame.status.run_id);
  if (g.ring.empty()) g.ui.replaying = false;
  g.ui.replay_index = std::min(g.ui.replay_index, g.ring.empty() ? 0 : g.ring.size() - 1);
}

void build_ui(GuiSession& g, const WindowLayout& layout) {
  const SimFrame& frame = g.sim.latest();
  const Snapshot& shown = shown_snapshot(g);
  const std::uint64_t shown_key = g.ui.replaying ? ~static_cast<std::uint64_t>(g.ui.replay_index) : frame.sequence;
  if (shown_key != g.contacts_of) {
    g.contacts = count_contacts(shown);
    g.contacts_of = shown_key;
  }
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  PanelContext c{g.sim, frame, g.history, g.view, g.ui, g.ring, g.recent, g.fonts, layout, g.ui_fps};
  if (g.ui.visible.controls) draw_controls_panel(g.panels, c);
  draw_toolbar(g.panels, c);
  draw_plot_panels(c);
  draw_view_window(layout, g.view, frame, shown);
  draw_replay_bar(c);
  const int view_w = std::max(1, static_cast<int>(layout.view3d.width()));
  const int view_h = std::max(1, static_cast<int>(layout.view3d.height()));
  draw_colour_key(c, SnapshotRenderer::scales_for(shown, render_options(g.view, shown, view_w, view_h)));
  draw_info_overlay(c, ShownSnapshot{shown, g.contacts, g.ui.replaying}, g.times);
  draw_help_overlay(g.ui, layout);
  ImGui::Render();
}

void note(GuiSession& g, std::string text, bool error) {
  (error ? std::fprintf(stderr, "sievelab-gui: %s\n", text.c_str()) : std::printf("sievelab-gui: %s\n", text.c_str()));
  std::fflush(stdout);
  g.panels.message = std::move(text);
  g.panels.message_is_error = error;
}

// Ctrl+S and the recording: the window as drawn this frame.
void write_pictures(GuiSession& g, int fb_w, int fb_h) {
  std::string error;
  if (g.ui.screenshot_requested) {
    g.ui.screenshot_requested = false;
    const std::string path = next_numbered_path(g.options.output_dir, "sievelab-gui", ".png").string();
    if (write_window_png(fb_w, fb_h, path, &error)) note(g, "wrote " + path, false);
    else note(g, "screenshot: " + error, true);
  }
  if (g.ui.record_toggle_requested) {
    g.ui.record_toggle_requested = false;
    if (g.recorder.recording()) {
      const long frames = g.recorder.stop();
      note(g, "recorded " + std::to_string(frames) + " frames to " + g.recorder.target(), false);
    } else if (!g.recorder.start(g.options.output_dir, fb_w, fb_h, &error).empty()) {
      note(g, "recording to " + g.recorder.target(), false);
    } else {
      note(g, "recording: " + error, true);
    }
  }
  if (g.recorder.recording() && !g.recorder.add_frame(fb_w, fb_h, &error)) note(g, "recording: " + error, true);
  g.ui.recording = g.recorder.recording();
  g.ui.recording_target = g.recorder.target();
}

// Frame cap and, while the run steps, the frames' spacing (--draw-cost, app/gui/frame_pacing.hpp):
// the physics shares the cores with a software renderer.
void pace(GuiSession& g, Clock::time_point frame_start) {
  const SimFrame& frame = g.sim.latest();
  const SimStatus& st = frame.status;
  const double frame_s = frame_period_s({g.options.fps, g.options.draw_cost, g.options.min_fps}, stepping(frame),
                                        g.times.draw_s, st.solo_step_wall_s, st.pooled_step_wall_s, st.pool_remeasure);
  const double spent_s = seconds_since(frame_start);
  if (spent_s < frame_s) std::this_thread::sleep_for(std::chrono::duration<double>(frame_s - spent_s));
  const double since_last = seconds_since(g.last_frame);
  g.last_frame = Clock::now();
  if (since_last > 0) g.ui_fps = g.ui_fps == 0 ? 1 / since_last : 0.9 * g.ui_fps + 0.1 / since_last;
}

// One frame of the window; false when it is minimised (nothing drawn).
bool run_frame(GuiSession& g) {
  const auto frame_start = Clock::now();
  // the steps use one core until the swap is done: the frame's whole CPU work (events, the
  // panels' layout, the draw) takes the other
  g.sim.set_frame_drawing(true);
  glfwPollEvents();
  take_new_frame(g);
  handle_pending_input(g);
  int fb_w = 0, fb_h = 0;
  glfwGetFramebufferSize(g.window, &fb_w, &fb_h);
  if (fb_w <= 0 || fb_h <= 0) {
    g.sim.set_frame_drawing(false);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    return false;
  }
  const WindowLayout layout = compute_window_layout(fb_w, fb_h, g.ui.visible);
  build_ui(g, layout);
  const double bed_s = present(g, layout, fb_w, fb_h);
  write_pictures(g, fb_w, fb_h);
  scripted_frame(g, fb_w, fb_h);
  smooth(g.times.frame_s, seconds_since(frame_start));
  glfwSwapBuffers(g.window);
  g.sim.set_frame_drawing(false);
  // draw_s, the time the steps ran on one thread, paces the frames (pace): a faster mean, which
  // follows the bed's MSAA going off as the run starts within a few frames
  const double drawn_s = seconds_since(frame_start);
  smooth(g.times.draw_s, drawn_s, 1.0 / 4);
  if (g.sim.latest().status.phase == RunPhase::running) g.stepping_frames.add(Clock::now(), drawn_s, bed_s);
  pace(g, frame_start);
  return true;
}


// The run's end: the simulation thread joined, its summary printed, GL objects and ImGui gone
// (with the context still current).
void shut_down(GuiSession& g) {
  // Simulation::settle cannot be interrupted: hide the window rather than leave it frozen
  // while the thread finishes one.
  glfwHideWindow(g.window);
  const RunPhase phase = g.sim.latest().status.phase;
  if (phase == RunPhase::settling || phase == RunPhase::building)
    std::fprintf(stderr, "sievelab-gui: waiting for the bed to finish settling...\n");
  if (g.recorder.recording()) note(g, "recorded " + std::to_string(g.recorder.stop()) + " frames to " + g.recorder.target(), false);
  g.sim.stop();
  g.sim.acquire();
  print_summary(g.sim.latest(), g.stepping_frames);
  g.view_fb.reset();
  g.renderer.reset();
  stop_imgui();
}

}  // namespace

const Snapshot& shown_snapshot(const GuiSession& g) {
  return g.ui.replaying && !g.ring.empty() ? g.ring.at(g.ui.replay_index) : g.sim.latest().snapshot;
}

int run_gui(const GuiOptions& o) {
  LoadedScene loaded;
  try {
    loaded = load_scene_file(resolve_scene_argument(o.scene), o.sets);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sievelab-gui: %s\n", e.what());
    return 2;
  }
  std::signal(SIGPIPE, SIG_IGN);  // a recording's ffmpeg that exits is an error to report, not a kill
  GLFWwindow* window = open_window(o);
  if (!window) return 1;
  GlfwContext context(window);
  std::string error;
  if (!activate_gl_context(context, &error)) {
    std::fprintf(stderr, "sievelab-gui: %s\n", error.c_str());
    glfwDestroyWindow(window);
    glfwTerminate();
    return 1;
  }
  const bool software_gl = software_renderer();

  LoopOptions loop_options;
  loop_options.simulation.threads = o.threads;
  if (!o.no_bed_cache) loop_options.bed_cache_dir = default_bed_cache_dir().string();
  // Scripted runs wait, paused, for their "run to" (gui_script.cpp), a dropped scene's too.
  SimulationThread sim(loaded.scene, loop_options, o.paused || o.run_for_s > 0);
  GuiSession g(o, window, sim);
  g.software_gl = software_gl;
  parse_colour_by(o.colour, g.view.colour_by);
  ViewPreset preset = ViewPreset::oblique;
  parse_view_preset(o.view, preset);
  g.view.mode = preset == ViewPreset::top ? ViewMode::top : preset == ViewPreset::side ? ViewMode::side : ViewMode::orbit;
  g.view.samples = o.samples;
  start_imgui(g);
  g.renderer = SnapshotRenderer::create(&error);
  g.view_fb = std::make_unique<ViewFramebuffer>();
  if (!g.renderer) {
    std::fprintf(stderr, "sievelab-gui: renderer: %s\n", error.c_str());
    g.status = 1;
    glfwSetWindowShouldClose(window, GLFW_TRUE);
  }
  if (o.speed_limit > 0) sim.push(SetSpeedLimit{o.speed_limit});
  if (o.run_for_s > 0) sim.push(RunTo{o.live_t_s > 0 ? o.live_t_s : o.run_for_s});
  sim.start();
  g.script.targeted_run = 1;  // the first run's "run to" is queued already

  while (!glfwWindowShouldClose(window)) run_frame(g);

  shut_down(g);
  glfwDestroyWindow(window);
  glfwTerminate();
  return g.status;
}

}  // namespace sievelab
