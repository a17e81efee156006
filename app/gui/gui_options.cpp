#include "app/gui/gui_options.hpp"

#include <cstdio>
#include <cstdlib>

#include <CLI/CLI.hpp>

#include "app/commands/finite_number.hpp"
#include "app/gui/gui_keys.hpp"
#include "render/camera.hpp"
#include "render/colour_map.hpp"
#include "render/frame_writer.hpp"

namespace sievelab {

int parse_gui_options(int argc, char** argv, GuiOptions& out) {
  CLI::App app{"sievelab-gui: the vibrating sieve live - change frequency, amplitude or mesh and watch the bed, "
               "the blocked apertures and the residue curve answer"};
  app.set_version_flag("--version", std::string("sievelab-gui ") + SIEVELAB_VERSION);
  std::string size = std::to_string(out.width_px) + "x" + std::to_string(out.height_px);
  app.add_option("--scene", out.scene, "a scene file (TOML) or a preset name")->default_val(out.scene);
  app.add_option("--set", out.sets, "override a scene key: --set section.key=value (repeatable)")
      ->type_name("KEY=VALUE")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--size", size, "window size WIDTHxHEIGHT in pixels")->default_val(size);
  app.add_option("--threads", out.threads, "threads of the simulation (0: all cores, the default; while a frame is "
                                           "drawn the steps use one)")->check(CLI::NonNegativeNumber);
  app.add_flag("--paused", out.paused, "open with the run paused");
  app.add_flag("--no-bed-cache", out.no_bed_cache, "settle every bed, even one the settled-bed cache holds (see "
                                                   "sievelab run --help)");
  app.add_option("--speed-limit", out.speed_limit, "largest real-time factor (0: as fast as it goes)")
      ->check(kFiniteNumber)
      ->check(CLI::NonNegativeNumber);
  app.add_option("--view", out.view, "camera: oblique (mouse orbit), top (blocking map) or side")->default_val(out.view);
  app.add_option("--colour,--color", out.colour, "particle colour: size, speed or height")->default_val(out.colour);
  app.add_option("--samples", out.samples, "multisampling of the 3D view (0: none; under a software renderer the bed "
                                           "is drawn without it while the run steps)")
      ->check(CLI::Range(0, 16));
  app.add_option("--fps", out.fps, "frame cap of the window")->check(kFiniteNumber)->check(CLI::Range(1.0, 240.0));
  app.add_option("--draw-cost", out.draw_cost, "while the run steps, the largest fraction of its speed that drawing "
                                               "may cost it: frames are spaced out to keep it, down to --min-fps (1: "
                                               "only --fps caps them)")
      ->check(kFiniteNumber)
      ->check(CLI::Range(0.01, 1.0));
  app.add_option("--min-fps", out.min_fps, "the fewest frames per second while the run steps, whatever --draw-cost")
      ->check(kFiniteNumber)
      ->check(CLI::Range(1.0, 240.0));
  app.add_option("--run-for", out.run_for_s, "scripted: run to this simulated time (s), then pause")
      ->check(kFiniteNumber)
      ->check(CLI::PositiveNumber);
  app.add_option("--screenshot", out.screenshot, "scripted: write the window as a PNG when the run is there");
  app.add_flag("--quit", out.quit, "scripted: close after the run (and the screenshot)");
  app.add_option("--output-dir", out.output_dir, "folder of the numbered screenshots (Ctrl+S) and recordings (Ctrl+R)")
      ->default_val(out.output_dir);
  app.add_option("--press", out.press, "scripted: keys to press at the run's end, one a frame (e.g. F1,ctrl+s)")
      ->delimiter(',')
      ->type_name("KEYS");
  app.add_option("--drop", out.drop, "scripted: drop this scene file on the window at the first frame");
  std::string live;
  app.add_option("--live-change", live, "scripted: T,F,A - at t = T s set F Hz and A mm live, then run to --run-for")
      ->type_name("T,F,A");
  std::string replay_check;
  app.add_option("--replay-check", replay_check, "scripted: T,FILE - write the snapshot shown at t >= T, the one the "
                                                 "replay bar scrubs back to at the end, and the live one after End, "
                                                 "to FILE")
      ->type_name("T,FILE");
  app.add_option("--timeout", out.timeout_s, "scripted: give up after this many wall seconds (exit 1)")
      ->check(kFiniteNumber)
      ->check(CLI::NonNegativeNumber);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  std::string problem;
  ViewPreset view;
  ColourBy colour;
  if (!parse_frame_size(size, out.width_px, out.height_px)) problem = "--size " + size + ": expected WIDTHxHEIGHT";
  else if (!parse_view_preset(out.view, view)) problem = "--view " + out.view + ": expected oblique, top or side";
  else if (!parse_colour_by(out.colour, colour)) problem = "--colour " + out.colour + ": expected size, speed or height";
  for (const std::string& chord : out.press) {
    int key = 0, mods = 0;
    if (problem.empty() && (!parse_key_chord(chord, key, mods) || !action_for(key, mods)))
      problem = "--press " + chord + ": not a key of the window (see the F1 help)";
  }
  if (problem.empty() && !live.empty()) {
    char tail = 0;
    if (std::sscanf(live.c_str(), "%lf,%lf,%lf%c", &out.live_t_s, &out.live_frequency_hz, &out.live_amplitude_mm,
                    &tail) != 3 || !(out.live_t_s > 0) || !(out.live_frequency_hz > 0) || !(out.live_amplitude_mm >= 0))
      problem = "--live-change " + live + ": expected T,F,A with T > 0 s, F > 0 Hz, A >= 0 mm";
    else if (!(out.run_for_s > out.live_t_s))
      problem = "--live-change " + live + ": needs --run-for later than its time";
  }
  if (problem.empty() && !replay_check.empty()) {
    const std::size_t comma = replay_check.find(',');
    char* end = nullptr;
    const std::string t = replay_check.substr(0, comma);
    out.replay_check_t_s = std::strtod(t.c_str(), &end);
    out.replay_check_file = comma == std::string::npos ? "" : replay_check.substr(comma + 1);
    if (t.empty() || *end != 0 || !(out.replay_check_t_s > 0) || out.replay_check_file.empty())
      problem = "--replay-check " + replay_check + ": expected T,FILE with T > 0 s";
    else if (!(out.run_for_s > out.replay_check_t_s))
      problem = "--replay-check " + replay_check + ": needs --run-for later than its time";
  }
  if (!problem.empty()) {
    std::fprintf(stderr, "sievelab-gui: %s\n", problem.c_str());
    return 2;
  }
  return -1;
}

}  // namespace sievelab
