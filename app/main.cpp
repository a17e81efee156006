// sievelab: the command line. Flags are parsed here; the work is in run_command.cpp and
// info_commands.cpp. Any flag error exits with status 2 (DESIGN.md: bad input).
#include <CLI/CLI.hpp>

#include <csignal>

#include "app/cache/bed_cache.hpp"
#include "app/commands/converge_command.hpp"
#include "app/commands/finite_number.hpp"
#include "app/export/liggghts_deck.hpp"
#include "app/commands/info_commands.hpp"
#include "app/report/report_command.hpp"
#include "app/reproduce/reproduce_command.hpp"
#include "app/commands/run_command.hpp"
#include "app/sweep/sweep_command.hpp"

namespace {

void add_scene_arguments(CLI::App& command, std::string& scene, std::vector<std::string>& sets) {
  command.add_option("scene", scene, "a scene file (TOML) or a preset name (see `sievelab presets`)")->required();
  command.add_option("--set", sets, "override a scene key: --set section.key=value (value in TOML; repeatable)")
      ->type_name("KEY=VALUE")
      ->expected(1)
      ->allow_extra_args(false)  // one value per --set, so the scene may come after the flags
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace sievelab;
  // a write past the file size limit (ulimit -f) fails with EFBIG and is reported with the
  // file's name (app/outputs/atomic_write.hpp) instead of killing the process mid-file
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"sievelab: DEM simulation of vertical vibratory screening (glass spheres on a woven, plate or "
               "bead sieve)"};
  app.set_version_flag("--version", std::string("sievelab ") + SIEVELAB_VERSION);
  app.require_subcommand(1);

  RunOptions run;
  CLI::App* run_cmd = app.add_subcommand("run", "run a scene: settle the bed, vibrate, write the outputs to --out");
  add_scene_arguments(*run_cmd, run.scene, run.sets);
  run_cmd->add_option("--out", run.out_dir, "output folder (timeseries.csv, blocking.csv, apertures.csv, "
                                            "particles.csv, summary.json)")
      ->required();
  run_cmd->add_option("--threads", run.threads, "threads of the force loop (0: all cores)")
      ->check(CLI::NonNegativeNumber)
      ->default_val(0);
  run_cmd->add_flag("--allow-unstable", run.allow_unstable, "run a dt above the critical time step (warns)");
  run_cmd->add_flag("--force", run.force, "write into a non-empty --out folder (replaces a previous run's outputs)");
  run_cmd->add_flag("-q,--quiet", run.quiet, "no progress output");
  run_cmd->add_flag("--stage-times", run.stage_times, "time each stage of the step (neighbour list, contacts, "
                                                      "integration, ...) into summary.json's stage_times");
  auto* pictures = run_cmd->add_option_group("pictures", "frames and video (need the off-screen renderer)");
  pictures->add_option("--frames", run.frames.frames_dir, "write PNG frames of the bed into this folder");
  pictures->add_option("--frame-every", run.frames.frame_every_s, "simulated seconds between frames "
                                                                  "(default: output.every_s)")
      ->check(kFiniteNumber);
  pictures->add_option("--size", run.frames.size, "frame size WIDTHxHEIGHT in pixels")->default_val("1280x720");
  pictures->add_option("--view", run.frames.view, "camera: oblique, top or side")->default_val("oblique");
  pictures->add_option("--colour,--color", run.frames.colour, "particle colours: size, speed or height")
      ->default_val("size");
  pictures->add_flag("!--no-stamp", run.frames.stamp, "frames without the stamp (t, F, A, mesh)");
  pictures->add_flag("!--no-key", run.frames.key, "frames without the key of their colours");
  pictures->add_option("--video", run.frames.video_file, "also encode the frames into this mp4 (needs ffmpeg; "
                                                         "frames default to OUT/frames)");
  auto* stop_go = run_cmd->add_option_group("resume", "stop and continue a run (OUT/state.bin, written at the end, "
                                                     "on Ctrl-C and at each checkpoint)");
  stop_go->add_flag("--resume", run.resume, "continue the run in --out from its state.bin to time.duration_s, "
                                            "appending to its files; give the same scene and --set as before");
  stop_go->add_option("--checkpoint-every", run.checkpoint_every_s, "also write OUT/state.bin every S simulated "
                                                                     "seconds")
      ->check(kFiniteNumber)
      ->check(CLI::PositiveNumber);
  bool no_bed_cache = false;
  run_cmd->add_flag("--no-bed-cache", no_bed_cache, "settle the bed even if the settled-bed cache holds it, and do not "
                                                    "store it (the cache: $SIEVELAB_BED_CACHE, else "
                                                    "$XDG_CACHE_HOME/sievelab/beds or ~/.cache/sievelab/beds)");
  auto* paraview = run_cmd->add_option_group("paraview", "VTK dumps for ParaView");
  paraview->add_option("--vtk", run.vtk_dir, "write particles_*.vtu, sieve_*.vtu (the moving mesh) and "
                                             "sievelab.pvd (open it, press play) into this folder");
  paraview->add_option("--vtk-every", run.vtk_every_s, "simulated seconds between VTK dumps (default: output.every_s)")
      ->check(kFiniteNumber)
      ->check(CLI::PositiveNumber);

  std::string check_scene;
  std::vector<std::string> check_sets;
  bool check_print = false;
  CLI::App* check_cmd = app.add_subcommand("check", "validate a scene and its overrides without running it");
  add_scene_arguments(*check_cmd, check_scene, check_sets);
  check_cmd->add_flag("--print", check_print, "print the resolved scene (every key) as TOML");

  ConvergeOptions converge;  // app/commands/converge_command.hpp
  CLI::App* converge_cmd = app.add_subcommand("converge", "run a scene on a ladder of time steps: error against "
                                                          "wall time (converge.csv, converge.png) in --out");
  add_scene_arguments(*converge_cmd, converge.scene, converge.sets);
  converge_cmd->add_option("--dt", converge.dts_s, "time steps, s (default: critical x 1, 1/2, 1/4, 1/8)")
      ->delimiter(',')
      ->check(kFiniteNumber);
  converge_cmd->add_option("--seeds", converge.seeds, "seeds per time step (screening scenes)")
      ->default_val(kDefaultSeeds);
  converge_cmd->add_option("--skin", converge.skins, "neighbour skins / smallest radius (default: the engine's)")
      ->delimiter(',')
      ->check(kFiniteNumber);
  converge_cmd->add_option("--threads", converge.threads, "threads of the force loop (0: all cores)")->default_val(0);
  converge_cmd->add_option("--out", converge.out_dir, "output folder")->required();
  converge_cmd->add_flag("--allow-unstable", converge.allow_unstable, "run steps above the critical one (they warn)");
  converge_cmd->add_flag("--force", converge.force, "write into a non-empty --out folder");
  converge_cmd->add_flag("-q,--quiet", converge.quiet, "no progress output");
  converge_cmd->add_flag("--cpu-time", converge.plot_cpu_time, "plot CPU rather than wall time (a shared machine)");

  SweepOptions sweep;  // app/sweep/sweep_command.hpp
  CLI::App* sweep_cmd = app.add_subcommand("sweep", "run a grid of --vary values x --seeds as child runs into "
                                                    "--out DIR/<point>/seed-<n>, then DIR/aggregate.csv");
  sweep_cmd->add_option("scene", sweep.scene, "a scene file (TOML) or a preset name");
  sweep_cmd->add_option("--vary", sweep.vary, "a grid axis: --vary section.key=V1,V2,... (repeatable)")
      ->type_name("KEY=V1,V2")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  sweep_cmd->add_option("--set", sweep.sets, "override a scene key at every point (repeatable)")
      ->type_name("KEY=VALUE")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  sweep_cmd->add_option("--seeds", sweep.seeds, "seeds per point: particles.seed, +1, ...")->default_val(kDefaultSeeds);
  sweep_cmd->add_option("-j,--jobs", sweep.parallel, "runs at once (each on one thread)")->default_val(1);
  sweep_cmd->add_option("--out", sweep.out_dir, "the sweep's folder");
  sweep_cmd->add_option("--aggregate", sweep.aggregate_dir, "only (re)write DIR/aggregate.csv of a sweep whose runs "
                                                            "ran elsewhere (after --emit-jobs)");
  sweep_cmd->add_flag("--emit-jobs", sweep.emit_jobs, "write DIR/jobs.txt (GNU parallel) and DIR/slurm.sh instead of "
                                                      "running");
  sweep_cmd->add_flag("--force", sweep.force, "run every point again, also into a folder that is not a sweep's");
  sweep_cmd->add_flag("-q,--quiet", sweep.quiet, "no progress output");

  ReportOptions report;  // app/report/report_command.hpp
  CLI::App* report_cmd = app.add_subcommand("report", "an HTML report (index.html + PNGs) of a sweep folder, a "
                                                      "figure (fig6: its presets) or a preset");
  report_cmd->add_option("source", report.source, "a sweep folder, a figure (fig6, fig7, ...) or a preset/scene")
      ->required();
  report_cmd->add_option("--out", report.out_dir, "the report's folder")->required();
  report_cmd->add_option("--seeds", report.seeds, "seeds per preset (figure or preset)")->default_val(kDefaultSeeds);
  report_cmd->add_flag("!--no-stamp", report.stamp, "frames without the stamp (t, F, A, mesh)");
  report_cmd->add_flag("!--no-key", report.key, "frames without the key of their colours");
  report_cmd->add_option("-j,--jobs", report.parallel, "runs at once")->default_val(1);
  report_cmd->add_option("--set", report.sets, "override a scene key of every run (figure or preset)")
      ->type_name("KEY=VALUE")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  report_cmd->add_flag("--force", report.force, "run the presets again");
  report_cmd->add_flag("-q,--quiet", report.quiet, "no progress output");

  ReproduceOptions reproduce;  // app/reproduce/reproduce_command.hpp
  CLI::App* reproduce_cmd = app.add_subcommand("reproduce", "run the presets behind the paper's findings over --seeds "
                                                            "and judge each finding: DIR/findings.md, .html, .json");
  reproduce_cmd->add_option("finding", reproduce.findings, "findings to test (default: all; --list shows them)");
  reproduce_cmd->add_option("--seeds", reproduce.seeds, "seeds per preset: particles.seed, +1, ...")->default_val(5);
  reproduce_cmd->add_option("-j,--jobs", reproduce.parallel, "runs at once (each on one thread)")->default_val(1);
  reproduce_cmd->add_option("--out", reproduce.out_dir, "the folder of the runs and the findings tables");
  reproduce_cmd->add_option("--set", reproduce.sets, "override a scene key of every run: the choice under test "
                                                     "(repeatable)")
      ->type_name("KEY=VALUE")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  reproduce_cmd->add_flag("--list", reproduce.list, "list the findings and the presets behind each; run nothing");
  reproduce_cmd->add_flag("--judge-only", reproduce.judge_only, "run nothing: the tables from the runs finished so "
                                                                "far (DIR/jobs.txt lists them all)");
  reproduce_cmd->add_flag("--force", reproduce.force, "run every preset again");
  reproduce_cmd->add_flag("-q,--quiet", reproduce.quiet, "no progress output");

  CLI::App* presets_cmd = app.add_subcommand("presets", "list the preset scenes");
  CLI::App* keys_cmd = app.add_subcommand("keys", "list every scene key with its allowed range and default");

  std::string export_scene, export_out;
  std::vector<std::string> export_sets;
  double export_chord_m = 0.05e-3;
  bool export_force = false;
  CLI::App* export_cmd = app.add_subcommand("export", "write a scene for another DEM code");
  export_cmd->require_subcommand(1);
  CLI::App* liggghts_cmd = export_cmd->add_subcommand("liggghts", "a LIGGGHTS 3.8 deck with STL meshes "
                                                                  "(run it with mpirun -np N liggghts -in in.sievelab)");
  add_scene_arguments(*liggghts_cmd, export_scene, export_sets);
  liggghts_cmd->add_option("--out", export_out, "output folder (in.sievelab, bed.data, sieve.stl, column.stl)")->required();
  liggghts_cmd->add_flag("--force", export_force, "write into a non-empty --out folder that holds no earlier export "
                                                 "(replaces only the files an export wrote)");
  liggghts_cmd->add_option("--chord-error", export_chord_m, "faceting error of wires, beads and column (m)")
      ->check(kFiniteNumber)
      ->check(CLI::PositiveNumber)
      ->default_val(0.05e-3);

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  }

  if (run_cmd->parsed()) {
    for (const char* flag : {"--frame-every", "--size", "--view", "--colour", "--no-stamp", "--no-key"})
      if (run_cmd->count(flag) > 0) run.frames.flags_given.push_back(flag);
    if (!no_bed_cache) run.bed_cache_dir = default_bed_cache_dir().string();
    return run_command(run);
  }
  if (check_cmd->parsed()) return check_command(check_scene, check_sets, check_print);
  if (converge_cmd->parsed()) return converge_command(converge);
  if (sweep_cmd->parsed()) return sweep_command(sweep);
  if (report_cmd->parsed()) return report_command(report);
  if (reproduce_cmd->parsed()) return reproduce_command(reproduce);
  if (presets_cmd->parsed()) return presets_command();
  if (keys_cmd->parsed()) return keys_command();
  if (liggghts_cmd->parsed())
    return export_liggghts_command(export_scene, export_sets, export_out, export_chord_m, export_force);
  return kExitBadInput;
}
