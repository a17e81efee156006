// `sievelab export liggghts SCENE --out DIR`: the scene as a LIGGGHTS 3.8 input deck, for
// beds that outgrow one machine (run it with `mpirun -np N liggghts -in DIR/in.sievelab`).
//
// DIR gets: in.sievelab (the deck), bed.data (read_data: the particles), sieve.stl and
// column.stl (the meshes, stl_mesh.hpp), and when run: timeseries.csv, log.liggghts.
//
// What is the same as in sievelab: the particles (explicit [[particle]] entries as given, or the
// generated bed settled by sievelab's own core - Simulation::settle - so both codes vibrate
// the same bed), Hertz normal + Mindlin tangential with history and Coulomb limit, E, nu,
// friction, restitution (particle/particle and particle/wall), density, gravity, dt, the sieve
// and the column moving together as z = A sin(2 pi F t) (fix move/mesh wiggle), the duration.
// What differs (documented model differences):
//  - damping: LIGGGHTS' closed form gamma_n = 2 sqrt(5/6) |beta| sqrt(S_n m*), beta = ln e /
//    sqrt(ln^2 e + pi^2), vs sievelab's Tsuji form with alpha(e) solved exactly
//    (core/contact/contact_law.hpp); both give a restitution near e, not identical ones;
//  - the meshes are faceted (chord error stated in the deck's header);
//  - a particle is sieved (deleted, boundary f) when its centre falls below the mesh's lowest
//    position minus 1 mm, sievelab removes it when its top passes the moving mesh's bottom:
//    LIGGGHTS counts the same particle a few milliseconds later;
//  - only t_s and residue are written; blocked_fraction, rel_velocity_mps and
//    small_bottom_fraction are left empty (they need sievelab's aperture lattice).
#pragma once
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/model/scene.hpp"

namespace sievelab {

struct ExportParticle {
  double x_m, y_m, z_m, vx_mps, vy_mps, vz_mps, wx_rps, wy_rps, wz_rps, radius_m;
  bool small;  // counts in the residue (the size class that should pass)
};

struct LiggghtsExportOptions {
  double chord_error_m = 0.05e-3;  // faceting of wires, beads and the column
  int threads = 0;                 // sievelab's threads while it settles the bed
};

// The particles at t = 0: explicit ones as given, or the generated bed after sievelab settles it.
std::vector<ExportParticle> export_particles(const Scene& scene, int threads);

// User text (the scene's name) as it may appear in a deck's comment or the data file's title:
// printable ASCII on one line (a control byte or a non-ASCII byte becomes '?', a double quote
// a single one, a trailing '&', which would join the next line, is followed by '?'). No text
// from the user reaches a deck or data file another way: every other line is a number or
// one of the exporter's own words.
std::string deck_text(std::string_view user_text);

// The LIGGGHTS commands the deck is written with (every non-comment line starts with one).
const std::vector<std::string>& liggghts_deck_commands();

// The files export_liggghts writes (a --force export removes the recorded ones first).
const std::vector<std::string>& liggghts_export_files();

// The shell line that runs the deck from out_dir (the path shell-quoted; a path with a
// control character is refused: UsageError).
std::string liggghts_run_hint(const std::filesystem::path& out_dir);

// bed.data's text (pure: no I/O) for the given particles.
std::string liggghts_data_text(const Scene& scene, const std::vector<ExportParticle>& particles);

// The deck text (pure: no I/O), for the given particles (their count and small count).
std::string liggghts_deck_text(const Scene& scene, const std::vector<ExportParticle>& particles,
                               const LiggghtsExportOptions& options, double dt_s);

// Writes DIR/{in.sievelab, bed.data, sieve.stl, column.stl}, each atomically. Throws
// std::runtime_error (WriteError: a file could not be written).
void export_liggghts(const Scene& scene, const std::filesystem::path& out_dir, const LiggghtsExportOptions& options);

// The CLI subcommand (exit status as DESIGN.md: 0 ok, 2 bad input, 1 a file not written). DIR
// is locked and must be new, empty or hold an earlier export (in.sievelab) unless force
// (app/outputs/output_folder.hpp).
int export_liggghts_command(const std::string& scene, const std::vector<std::string>& sets, const std::string& out_dir,
                            double chord_error_m, bool force);

}  // namespace sievelab
