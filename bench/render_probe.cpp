// sievelab_render_probe: what one frame of the bed costs the renderer, without a window.
//
// The bench's settled bed (bench/bench_scene.hpp) on the chosen sieve, stepped for --steps
// steps so that it lies as in a run, drawn off-screen (OSMesa or EGL: under Debian without a
// GPU, Mesa's llvmpipe, the window's renderer too) at the size of the window's 3D view in its
// default 1600 x 1000 window, --frames times, each frame finished (glFinish) before the next.
// It prints the median milliseconds of a frame for the whole bed and for the bed with one part
// left out (the particles, the column, the blocked-aperture overlay): each part's cost reads as
// a difference.
//   sievelab_render_probe [--mesh woven] [--width 1160] [--height 524] [--frames 40] [--samples 0]
//                         [--steps 2000] [--cache-dir DIR]
// LP_NUM_THREADS is set to 1 unless the environment sets it, as in sievelab-gui. Wall times on
// a shared host vary by a third from run to run; instructions do not: under
//   LP_NUM_THREADS=0 valgrind --tool=callgrind --smc-check=all sievelab_render_probe --steps 0
// each row's timed frames are dumped to a file of their own (callgrind.out.PID.K, K = 2, 4, 6, 8
// for the four rows; the odd ones hold the set-up and each row's two warm-up frames, in which the
// renderer compiles its shader variants).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "bench/bench_scene.hpp"
#include "render/gl_api.hpp"
#include "render/gl_context.hpp"
#include "render/offscreen_target.hpp"
#include "render/sieve_model.hpp"

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#else
#define CALLGRIND_DUMP_STATS_AT(name)
#endif
#include "render/snapshot_renderer.hpp"

using namespace sievelab;

namespace {

struct Variant {
  const char* name;
  void (*apply)(RenderOptions&);
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  std::string mesh = "woven", cache_dir = ".";
  int width = 1160, height = 524, frames = 40, samples = 0, steps = 2000;
  CLI::App app("sievelab_render_probe: one frame of the bed off-screen, whole and by part");
  app.add_option("--mesh", mesh, "floor, woven, plate, bead or none")->capture_default_str();
  app.add_option("--width", width, "pixels")->check(CLI::Range(1, 16384))->capture_default_str();
  app.add_option("--height", height, "pixels")->check(CLI::Range(1, 16384))->capture_default_str();
  app.add_option("--frames", frames, "timed frames per row")->check(CLI::Range(1, 100000))->capture_default_str();
  app.add_option("--samples", samples, "multisampling (0: none, as the window while a run steps)")
      ->check(CLI::Range(0, 16))
      ->capture_default_str();
  app.add_option("--steps", steps, "steps of the settled bed before drawing")->check(CLI::NonNegativeNumber)->capture_default_str();
  app.add_option("--cache-dir", cache_dir, "where the settled bed is cached")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  MeshKind kind;
  if (!parse_mesh_kind(mesh, kind)) { std::fprintf(stderr, "unknown mesh kind '%s'\n", mesh.c_str()); return 2; }
  setenv("LP_NUM_THREADS", "1", 0);
  Scene scene = bench::bench_scene(kind, 1);
  scene.particle = bench::settled_bed(kind, 1, cache_dir, 2);
  Simulation sim(scene, SimulationOptions{2, false});
  for (int k = 0; k < steps; ++k) sim.step();
  const Snapshot snapshot = sim.snapshot();

  std::string error;
  std::unique_ptr<GlContext> context = create_offscreen_context(OffscreenBackend::automatic, &error);
  std::unique_ptr<SnapshotRenderer> renderer = context ? SnapshotRenderer::create(&error) : nullptr;
  OffscreenTarget target;
  if (!renderer || !target.ensure(width, height, samples, &error)) {
    std::fprintf(stderr, "no off-screen GL: %s\n", error.c_str());
    return 1;
  }
  const Variant variants[] = {
      {"whole bed", [](RenderOptions&) {}},
      {"without particles", [](RenderOptions& o) { o.show_particles = false; }},
      {"without column", [](RenderOptions& o) { o.show_column = false; }},
      {"without overlay", [](RenderOptions& o) { o.blocked_overlay_in_bed_views = false; }},
  };
  const Camera camera = SnapshotRenderer::camera_for(snapshot, RenderOptions{}, width, height);
  const SieveModel sieve = build_sieve_model(snapshot.mesh, SnapshotRenderer::sieve_clip_radius_m(snapshot),
                                             SnapshotRenderer::wire_detail(snapshot, camera, width, height));
  std::printf("render probe: mesh %s (%zu triangles, %zu beads), %d particles, %d x %d px, %d samples, %d frames each (%s)\n",
              mesh.c_str(), sieve.surface.indices.size() / 3, sieve.beads.size(), sim.particle_count(), width, height,
              samples, frames, reinterpret_cast<const char*>(gl::GetString(GL_RENDERER)));
  for (const Variant& v : variants) {
    RenderOptions o;
    o.samples = samples;
    v.apply(o);
    std::vector<double> ms;
    for (int f = 0; f < frames + 2; ++f) {  // two frames to warm up (shader variants compiled on first use)
      if (f == 2) CALLGRIND_DUMP_STATS_AT("warm-up");
      const auto t0 = std::chrono::steady_clock::now();
      target.bind_for_drawing();
      renderer->draw(snapshot, o, width, height);
      gl::Finish();
      const double t = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      if (f >= 2) ms.push_back(t);
    }
    CALLGRIND_DUMP_STATS_AT(v.name);
    std::printf("  %-18s %7.2f ms (min %.2f, max %.2f)\n", v.name, median(ms), *std::min_element(ms.begin(), ms.end()),
                *std::max_element(ms.begin(), ms.end()));
  }
  return 0;
}
