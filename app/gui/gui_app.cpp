#include "app/gui/gui_app.hpp"

#include <chrono>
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
#include "app/gui/panels.hpp"
#include "app/gui/view_framebuffer.hpp"
#include "app/scene/presets.hpp"
#include "app/scene/scene_file.hpp"
#include "render/embedded_font.hpp"
#include "render/gl_context.hpp"
#include "render/image.hpp"
#include "render/snapshot_renderer.hpp"

namespace sievelab {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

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

// The whole window as it is on screen now (the back buffer, before the swap).
bool write_window_png(int width, int height, const std::string& path, std::string* error) {
  std::vector<std::uint8_t> raw(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  gl::BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  gl::ReadBuffer(GL_BACK);
  gl::PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl::ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, raw.data());
  RgbaImage image;
  image.width = width;
  image.height = height;
  image.pixels.resize(raw.size());
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  for (int y = 0; y < height; ++y)  // GL rows go up from the bottom
    std::copy_n(raw.data() + static_cast<std::size_t>(height - 1 - y) * row, row, image.pixels.data() + static_cast<std::size_t>(y) * row);
  for (std::size_t i = 3; i < image.pixels.size(); i += 4) image.pixels[i] = 255;
  return write_png(image, path, error);
}

// The 3D view's window: no background (the bed is copied in underneath), the mouse camera,
// and a line of text over the picture.
void draw_view_window(const WindowLayout& layout, ViewSettings& view, const SimFrame& frame) {
  const PixelRect& r = layout.view3d;
  ImGui::SetNextWindowPos(ImVec2(r.x0, r.y0), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(r.width(), r.height()), ImGuiCond_Always);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0);
  ImGui::Begin("##view", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoMove |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus);
  ImGui::SetCursorScreenPos(ImVec2(r.x0, r.y0));
  ImGui::InvisibleButton("##bed", ImVec2(r.width(), r.height()),
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                             ImGuiButtonFlags_MouseButtonMiddle);
  const ImGuiIO& io = ImGui::GetIO();
  const SceneExtent extent = scene_extent(frame.snapshot);
  if (ImGui::IsItemActive() && (io.MouseDelta.x != 0 || io.MouseDelta.y != 0)) {
    if (io.MouseDown[0]) {
      view.mode = ViewMode::orbit;
      view.orbit.orbit(io.MouseDelta.x, io.MouseDelta.y);
    } else if (io.MouseDown[1] || io.MouseDown[2]) {
      view.orbit.pan(io.MouseDelta.x, io.MouseDelta.y, r.height(), extent);
    }
  }
  if (ImGui::IsItemHovered() && io.MouseWheel != 0) view.orbit.zoom_by(io.MouseWheel);

  const SimStatus& st = frame.status;
  const Snapshot& s = frame.snapshot;
  int countable = static_cast<int>(s.apertures.size()), blocked = 0;
  for (const ApertureState& a : s.apertures) blocked += a.blocked;
  char line[200];
  std::snprintf(line, sizeof line, "%s   t = %.3f s   %s   blocked %d of %d apertures", to_string(st.phase), s.t_s,
                to_string(st.scene.mesh.kind), blocked, countable);
  ImDrawList* list = ImGui::GetWindowDrawList();
  list->AddText(ImVec2(r.x0 + 10, r.y0 + 8), IM_COL32(30, 30, 40, 255), line);
  if (st.phase == RunPhase::settling || st.phase == RunPhase::building)
    list->AddText(ImVec2(r.x0 + 10, r.y0 + 28), IM_COL32(160, 60, 0, 255),
                  "settling the bed on the closed shutter (t = 0 when it opens)...");
  ImGui::End();
  ImGui::PopStyleVar(2);
}

RenderOptions render_options(const ViewSettings& view, const Snapshot& snapshot, int width, int height) {
  RenderOptions o;
  o.colour_by = view.colour_by;
  o.show_column = view.show_column;
  o.samples = view.samples;
  switch (view.mode) {
    case ViewMode::orbit:
      o.view = ViewPreset::oblique;
      o.camera = view.orbit.camera(scene_extent(snapshot), static_cast<float>(width) / static_cast<float>(height));
      break;
    case ViewMode::top: o.view = ViewPreset::top; break;
    case ViewMode::side: o.view = ViewPreset::side; break;
  }
  return o;
}

// Scripted mode: the run is where it was asked to be (or can go no further).
bool scripted_run_done(const SimFrame& frame, double run_for_s) {
  if (frame.sequence == 0) return false;
  const RunPhase phase = frame.status.phase;
  if (phase == RunPhase::stopped || phase == RunPhase::failed) return true;
  if (run_for_s <= 0) return phase == RunPhase::running || phase == RunPhase::paused;
  return phase == RunPhase::paused && frame.snapshot.t_s + 0.5 * frame.status.time_step.dt_s >= run_for_s;
}

void print_summary(const SimFrame& frame, double ui_fps) {
  const SimStatus& st = frame.status;
  const double rtf = st.run_wall_s > 0 ? st.run_sim_s / st.run_wall_s : 0;
  const double sps = st.run_wall_s > 0 ? static_cast<double>(st.run_steps) / st.run_wall_s : 0;
  std::printf("sievelab-gui: scene %s, run %llu, %s: t = %.4f s simulated in %.2f s of stepping (%llu steps, %.0f steps/s, "
              "real-time factor %.4f); settling %.1f s; window %.1f frames/s\n",
              st.scene.name.c_str(), static_cast<unsigned long long>(st.run_id), to_string(st.phase), st.run_sim_s,
              st.run_wall_s, static_cast<unsigned long long>(st.run_steps), sps, rtf, st.settle_wall_s, ui_fps);
  if (!st.error.empty()) std::printf("sievelab-gui: %s\n", st.error.c_str());
  std::fflush(stdout);
}

}  // namespace

int run_gui(const GuiOptions& o) {
  LoadedScene loaded;
  try {
    loaded = load_scene_file(resolve_scene_argument(o.scene), o.sets);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sievelab-gui: %s\n", e.what());
    return 2;
  }
  ViewSettings view;
  ViewPreset preset = ViewPreset::oblique;
  parse_view_preset(o.view, preset);
  parse_colour_by(o.colour, view.colour_by);
  view.mode = preset == ViewPreset::top ? ViewMode::top : preset == ViewPreset::side ? ViewMode::side : ViewMode::orbit;
  view.samples = o.samples;

  // Mesa's software renderer takes every core by default; the simulation needs one of them.
  // (An environment that sets LP_NUM_THREADS keeps its own value.)
  setenv("LP_NUM_THREADS", "1", 0);
  glfwSetErrorCallback([](int code, const char* text) { std::fprintf(stderr, "sievelab-gui: GLFW %d: %s\n", code, text); });
  if (!glfwInit()) {
    std::fprintf(stderr, "sievelab-gui: no window system (no DISPLAY? headless: xvfb-run -a sievelab-gui ...)\n");
    return 1;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(o.width_px, o.height_px, "sievelab", nullptr, nullptr);
  if (!window) {
    std::fprintf(stderr, "sievelab-gui: could not open a %dx%d window with OpenGL 3.3 core\n", o.width_px, o.height_px);
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(0);  // paced by the frame cap below, not by the display
  GlfwContext context(window);
  std::string error;
  if (!activate_gl_context(context, &error)) {
    std::fprintf(stderr, "sievelab-gui: %s\n", error.c_str());
    glfwDestroyWindow(window);
    glfwTerminate();
    return 1;
  }

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // the layout is fixed; nothing to remember
  set_style();
  PlotFonts fonts;
  load_fonts(fonts);
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");

  auto renderer = SnapshotRenderer::create(&error);
  auto view_fb = std::make_unique<ViewFramebuffer>();
  int status = 0;
  if (!renderer) {
    std::fprintf(stderr, "sievelab-gui: renderer: %s\n", error.c_str());
    status = 1;
    glfwSetWindowShouldClose(window, GLFW_TRUE);
  }

  LoopOptions loop_options;
  loop_options.simulation.threads = o.threads;
  if (!o.no_bed_cache) loop_options.bed_cache_dir = default_bed_cache_dir().string();
  SimulationThread sim(loaded.scene, loop_options, o.paused);
  if (o.speed_limit > 0) sim.push(SetSpeedLimit{o.speed_limit});
  if (o.run_for_s > 0) sim.push(RunTo{o.run_for_s});
  sim.start();

  const bool scripted = o.run_for_s > 0 || !o.screenshot.empty() || o.quit;
  PanelState panels;
  RunHistory history;
  ViewSettings drawn_view;
  std::uint64_t drawn_sequence = 0;
  int drawn_w = 0, drawn_h = 0, frames_since_done = -1;
  bool shot_taken = false;
  double ui_fps = 0;
  const auto start = Clock::now();
  auto last_frame = start;

  while (!glfwWindowShouldClose(window)) {
    const auto frame_start = Clock::now();
    glfwPollEvents();
    if (sim.acquire()) {
      history.update(sim.latest());
      sync_panel_state(panels, sim.latest());
    }
    const SimFrame& frame = sim.latest();
    int fb_w = 0, fb_h = 0;
    glfwGetFramebufferSize(window, &fb_w, &fb_h);
    if (fb_w <= 0 || fb_h <= 0) {  // minimised
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      continue;
    }
    const WindowLayout layout = compute_window_layout(fb_w, fb_h);

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    PanelContext panel_context{sim, frame, history, view, fonts, layout, ui_fps};
    draw_controls_panel(panels, panel_context);
    draw_toolbar(panels, panel_context);
    draw_plot_panels(panel_context);
    draw_view_window(layout, view, frame);
    ImGui::Render();

    // The bed, drawn again only for a new snapshot, a new camera or a new size.
    const int view_w = static_cast<int>(layout.view3d.width()), view_h = static_cast<int>(layout.view3d.height());
    if (renderer && frame.sequence > 0 &&
        (frame.sequence != drawn_sequence || !(view == drawn_view) || view_w != drawn_w || view_h != drawn_h)) {
      if (view_fb->ensure(view_w, view_h, view.samples, &error)) {
        view_fb->bind_for_drawing();
        renderer->draw(frame.snapshot, render_options(view, frame.snapshot, view_w, view_h), view_w, view_h);
        view_fb->resolve();
        drawn_sequence = frame.sequence;
        drawn_view = view;
        drawn_w = view_w;
        drawn_h = view_h;
      }
    }
    gl::BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl::Viewport(0, 0, fb_w, fb_h);
    gl::Disable(GL_SCISSOR_TEST);
    gl::ClearColor(kPanelBackgroundRgb[0] / 255.0f, kPanelBackgroundRgb[1] / 255.0f, kPanelBackgroundRgb[2] / 255.0f, 1);
    gl::Clear(GL_COLOR_BUFFER_BIT);
    if (drawn_sequence > 0)
      view_fb->present(static_cast<int>(layout.view3d.x0), static_cast<int>(layout.view3d.y0), fb_h);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

    if (panels.screenshot_requested) {
      panels.screenshot_requested = false;
      if (write_window_png(fb_w, fb_h, panels.screenshot_path, &error)) panels.message = "wrote " + panels.screenshot_path;
      else panels.message = "screenshot: " + error;
      panels.message_is_error = !error.empty();
    }
    if (scripted) {
      // A few frames after the run is there, so that the panels and the bed show its end.
      if (frames_since_done < 0 && scripted_run_done(frame, o.run_for_s)) frames_since_done = 0;
      if (frames_since_done >= 0 && ++frames_since_done >= 4 && drawn_sequence == frame.sequence) {
        if (!o.screenshot.empty() && !shot_taken) {
          shot_taken = true;
          if (write_window_png(fb_w, fb_h, o.screenshot, &error)) std::printf("sievelab-gui: wrote %s (%dx%d)\n", o.screenshot.c_str(), fb_w, fb_h);
          else {
            std::fprintf(stderr, "sievelab-gui: screenshot: %s\n", error.c_str());
            status = 1;
          }
        }
        if (frame.status.phase == RunPhase::stopped && status == 0) status = 3;
        if (frame.status.phase == RunPhase::failed && status == 0) status = 2;
        if (o.quit) glfwSetWindowShouldClose(window, GLFW_TRUE);
      }
      if (o.timeout_s > 0 && seconds_since(start) > o.timeout_s && !glfwWindowShouldClose(window)) {
        std::fprintf(stderr, "sievelab-gui: scripted run timed out after %.0f s (phase %s, t = %.4f s)\n", o.timeout_s,
                     to_string(frame.status.phase), frame.snapshot.t_s);
        if (!o.screenshot.empty() && !shot_taken) write_window_png(fb_w, fb_h, o.screenshot, &error);
        status = 1;
        glfwSetWindowShouldClose(window, GLFW_TRUE);
      }
    }
    glfwSwapBuffers(window);

    // Frame cap: the physics shares the cores with llvmpipe.
    const double frame_s = 1.0 / o.fps, spent_s = seconds_since(frame_start);
    if (spent_s < frame_s) std::this_thread::sleep_for(std::chrono::duration<double>(frame_s - spent_s));
    const double since_last = seconds_since(last_frame);
    last_frame = Clock::now();
    if (since_last > 0) ui_fps = ui_fps == 0 ? 1 / since_last : 0.9 * ui_fps + 0.1 / since_last;
  }

  // Simulation::settle cannot be interrupted: hide the window rather than leave it frozen
  // while the thread finishes one.
  glfwHideWindow(window);
  if (sim.latest().status.phase == RunPhase::settling || sim.latest().status.phase == RunPhase::building)
    std::fprintf(stderr, "sievelab-gui: waiting for the bed to finish settling...\n");
  sim.stop();
  sim.acquire();
  print_summary(sim.latest(), ui_fps);
  view_fb.reset();  // GL objects go with the context still current
  renderer.reset();
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return status;
}

}  // namespace sievelab
