// The LIGGGHTS 3.8 deck writer (see liggghts_deck.hpp for what is and is not the same model).
// Commands used are those the peer decks (bench/peers/liggghts/*.liggghts) run in Debian's
// LIGGGHTS-PUBLIC 3.8.0: atom_style granular, property/global materials, pair gran model hertz
// tangential history, mesh/surface + wall/gran mesh, move/mesh wiggle, boundary f.
#include "app/export/liggghts_deck.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>

#include "app/export/stl_mesh.hpp"
#include "app/outputs/atomic_write.hpp"
#include "app/outputs/output_folder.hpp"
#include "app/sweep/sweep_grid.hpp"
#include "app/scene/presets.hpp"
#include "app/commands/run_command.hpp"
#include "app/scene/scene_file.hpp"
#include "core/mesh/mesh.hpp"
#include "core/sim/simulation.hpp"

namespace sievelab {
namespace {

constexpr double kBoxMargin_m = 5e-3;
constexpr double kSieveDrop_m = 1e-3;  // box bottom below the mesh's lowest position

struct Box {
  double half_m, z_lo_m, z_hi_m;
};

double mesh_half_extent_m(const MeshGeometry& g, double cover_radius_m) {
  const TriangleMesh m = sieve_triangle_mesh(g, cover_radius_m, 1.0);  // extent only
  double h = 0;
  for (const StlTriangle& t : m.triangles)
    for (const Vec3* v : {&t.a, &t.b, &t.c}) h = std::max({h, std::abs(v->x()), std::abs(v->y())});
  return h;
}

Box simulation_box(const Scene& scene, const MeshGeometry& g, const std::vector<ExportParticle>& particles) {
  const double r_col = 0.5 * scene.column.diameter_m;
  Box b{};
  b.half_m = std::max(r_col, mesh_half_extent_m(g, r_col)) + kBoxMargin_m;
  double top = scene.column.height_m;
  for (const ExportParticle& p : particles) top = std::max(top, p.z_m + p.radius_m);
  b.z_hi_m = top + scene.vibration.amplitude_m + 0.05;
  const double mesh_low = std::isfinite(g.bottom_z_m) ? g.bottom_z_m : 0.0;
  b.z_lo_m = mesh_low - scene.vibration.amplitude_m - kSieveDrop_m;
  return b;
}

}  // namespace

std::string deck_text(std::string_view user_text) {
  std::string out;
  for (const char c : user_text) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u > 0x7e) out += '?';        // a newline would start a command of its own
    else if (c == '"') out += '\'';              // the name is quoted in the deck's first line
    else out += c;
  }
  if (!out.empty() && out.back() == '&') out += '?';  // '&' at a line's end joins the next line
  return out;
}

const std::vector<std::string>& liggghts_deck_commands() {
  static const std::vector<std::string> commands{
      "atom_style", "atom_modify", "boundary",  "newton",       "communicate", "units",  "processors",
      "read_data",  "neighbor",    "neigh_modify", "fix",       "pair_style",  "pair_coeff", "timestep",
      "group",      "variable",    "thermo_style", "thermo_modify", "thermo", "run"};
  return commands;
}

std::string liggghts_run_hint(const std::filesystem::path& out_dir) {
  return "cd " + shell_quote(out_dir.string()) + " && mpirun -np N liggghts -in in.sievelab";
}

namespace {

std::string number(double v) {
  std::ostringstream os;
  os << std::setprecision(10) << v;
  return os.str();
}

std::string data_file_text(const Scene& scene, const Box& box, const std::vector<ExportParticle>& particles) {
  std::ostringstream out;
  out << std::setprecision(12);
  // read_data skips the first line (a title): the scene's name is made one printable line
  out << "sievelab export of scene " << deck_text(scene.name) << ": " << particles.size()
      << " spheres (type 1 small, 2 large; type 3 = wall material)\n\n";
  out << particles.size() << " atoms\n3 atom types\n\n";
  out << -box.half_m << ' ' << box.half_m << " xlo xhi\n" << -box.half_m << ' ' << box.half_m << " ylo yhi\n"
      << box.z_lo_m << ' ' << box.z_hi_m << " zlo zhi\n\nAtoms\n\n";
  // atom_style granular (= sphere): id type diameter density x y z
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const ExportParticle& p = particles[i];
    out << i + 1 << ' ' << (p.small ? 1 : 2) << ' ' << 2 * p.radius_m << ' ' << scene.material.density_kgpm3 << ' '
        << p.x_m << ' ' << p.y_m << ' ' << p.z_m << "\n";
  }
  out << "\nVelocities\n\n";  // id vx vy vz wx wy wz
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const ExportParticle& p = particles[i];
    out << i + 1 << ' ' << p.vx_mps << ' ' << p.vy_mps << ' ' << p.vz_mps << ' ' << p.wx_rps << ' ' << p.wy_rps << ' '
        << p.wz_rps << "\n";
  }
  return out.str();
}

// time.dt_s = "auto": the dt the run measures and takes (core/sim/auto_step.hpp).
double export_dt_s(const Scene& scene) {
  if (!scene.time.dt_auto) return scene.time.dt_s;
  SimulationOptions options;
  options.allow_unstable = true;
  return Simulation(scene, options).time_step().dt_s;
}

}  // namespace

std::vector<ExportParticle> export_particles(const Scene& scene, int threads) {
  SimulationOptions options;
  options.threads = threads;
  Simulation sim(scene, options);
  sim.settle();  // no-op for explicit particles
  const Snapshot snap = sim.snapshot();
  std::map<std::uint32_t, bool> small_of;
  for (std::size_t i = 0; i < snap.id.size(); ++i) small_of[snap.id[i]] = snap.size_class[i] == SizeClass::small;
  std::vector<ExportParticle> out;
  for (const Simulation::ParticleRow& r : sim.particle_rows())
    out.push_back({r.x_m, r.y_m, r.z_m, r.vx_mps, r.vy_mps, r.vz_mps, r.wx_rps, r.wy_rps, r.wz_rps, r.radius_m,
                   small_of.at(r.id)});
  return out;
}

std::string liggghts_data_text(const Scene& scene, const std::vector<ExportParticle>& particles) {
  const MeshGeometry g = make_mesh_geometry(scene.mesh, 0.5 * scene.column.diameter_m);
  return data_file_text(scene, simulation_box(scene, g, particles), particles);
}

std::string liggghts_deck_text(const Scene& scene, const std::vector<ExportParticle>& particles,
                               const LiggghtsExportOptions& options, double dt_s) {
  const MeshGeometry g = make_mesh_geometry(scene.mesh, 0.5 * scene.column.diameter_m);
  const Box box = simulation_box(scene, g, particles);
  const long small0 = std::count_if(particles.begin(), particles.end(), [](const ExportParticle& p) { return p.small; });
  const long steps = std::lround(scene.time.duration_s / dt_s);
  const long every = std::max(1L, std::lround(scene.output.every_s / dt_s));
  const bool has_sieve = g.kind != MeshKind::none;
  const bool moving = scene.vibration.amplitude_m > 0 && scene.vibration.frequency_hz > 0;
  const MaterialSection& m = scene.material;
  const WallSection& w = scene.wall;
  const ContactSection& c = scene.contact;
  std::ostringstream d;
  d << "# LIGGGHTS 3.8 deck written by `sievelab export liggghts` from scene \"" << deck_text(scene.name) << "\".\n"
    << "# Run: liggghts -in in.sievelab   or   mpirun -np N liggghts -in in.sievelab (from this folder).\n"
    << "# Particles: " << particles.size() << " (" << small0 << " small, type 1; type 2 large; type 3 = walls),\n"
    << "# " << (scene.particle.empty() ? "the generated bed as settled by sievelab (Simulation::settle)"
                                        : "the scene's explicit [[particle]] entries") << ", t = 0 state.\n"
    << "# Meshes: sieve.stl (" << to_string(g.kind) << "), column.stl; curved surfaces faceted at chord error "
    << options.chord_error_m << " m.\n"
    << "# Sieved: a particle whose centre falls below the box bottom z = " << box.z_lo_m
    << " m (mesh bottom - A - 1 mm) is lost (boundary f) and leaves the residue.\n"
    << "# Damping: LIGGGHTS' closed-form beta(e) (gran_model_hertz), not sievelab's Tsuji alpha(e).\n"
    << "# Output: timeseries.csv with sievelab's columns; only t_s and residue are filled.\n\n";
  d << "atom_style      granular\natom_modify     map array\nboundary        f f f\nnewton          off\n"
    << "communicate     single vel yes\nunits           si\nprocessors      * * 1\n"
    << "read_data       bed.data\n\n"
    << "neighbor        " << number(std::max(1e-4, 0.2 * 2 * [&] {
         double r = 1e300;
         for (const ExportParticle& p : particles) r = std::min(r, p.radius_m);
         return particles.empty() ? 1e-3 : r;
       }())) << " bin\nneigh_modify    delay 0\n\n";
  d << "fix m1 all property/global youngsModulus peratomtype " << number(m.youngs_modulus_pa) << ' '
    << number(m.youngs_modulus_pa) << ' ' << number(w.youngs_modulus_pa) << "\n"
    << "fix m2 all property/global poissonsRatio peratomtype " << number(m.poisson_ratio) << ' '
    << number(m.poisson_ratio) << ' ' << number(w.poisson_ratio) << "\n";
  auto pair_matrix = [&](double pp, double pw) {
    std::ostringstream os;
    os << "3 " << number(pp) << ' ' << number(pp) << ' ' << number(pw) << ' ' << number(pp) << ' ' << number(pp) << ' '
       << number(pw) << ' ' << number(pw) << ' ' << number(pw) << ' ' << number(pw);
    return os.str();
  };
  d << "fix m3 all property/global coefficientRestitution peratomtypepair "
    << pair_matrix(c.restitution_particle, c.restitution_wall) << "\n"
    << "fix m4 all property/global coefficientFriction peratomtypepair "
    << pair_matrix(c.friction_particle, c.friction_wall) << "\n\n"
    << "pair_style      gran model hertz tangential history\npair_coeff      * *\n\n"
    << "timestep        " << number(dt_s) << "\n"
    << "fix             gravi all gravity " << number(scene.gravity.g_mps2) << " vector 0.0 0.0 -1.0\n"
    << "fix             integr all nve/sphere\n\n";
  std::vector<std::string> meshes;
  if (has_sieve) {
    d << "fix             sieve all mesh/surface file sieve.stl type 3\n";
    meshes.push_back("sieve");
  }
  if (scene.column.enabled) {
    d << "fix             column all mesh/surface file column.stl type 3\n";
    meshes.push_back("column");
  }
  if (!meshes.empty()) {
    d << "fix             walls all wall/gran model hertz tangential history mesh n_meshes " << meshes.size()
      << " meshes";
    for (const auto& name : meshes) d << ' ' << name;
    d << "\n";
  }
  if (moving)
    for (const auto& name : meshes)
      d << "fix             shake_" << name << " all move/mesh mesh " << name << " wiggle amplitude 0.0 0.0 "
        << number(scene.vibration.amplitude_m) << " period " << number(1.0 / scene.vibration.frequency_hz) << "\n";
  d << "\n# residue R(t) = small particles still in the box / small particles at t = 0\n"
    << "group           small type 1\n"
    << "variable        t_s equal time\n"
    << "variable        residue equal count(small)/" << std::max(1L, small0) << "\n"
    << "fix             curve all print " << every
    << " \"${t_s},${residue},,,\" file timeseries.csv screen no title "
       "\"t_s,residue,blocked_fraction,rel_velocity_mps,small_bottom_fraction\"\n"
    << "thermo_style    custom step time atoms ke\nthermo_modify   lost ignore norm no\nthermo          "
    << every * 10 << "\n"
    << "run             " << steps << "\n";
  return d.str();
}

void export_liggghts(const Scene& scene, const std::filesystem::path& out_dir, const LiggghtsExportOptions& options) {
  // LIGGGHTS 3.8's primitive walls are axis-aligned planes only and every wall has a finite E:
  // refuse what the deck could not represent rather than export a different scene.
  if (!scene.plane.empty()) throw std::runtime_error("[[plane]] walls are not exported to LIGGGHTS (remove them)");
  if (scene.wall.rigid)
    throw std::runtime_error("wall.rigid = true has no LIGGGHTS equivalent (set wall.youngs_modulus_pa instead)");
  std::filesystem::create_directories(out_dir);
  const std::vector<ExportParticle> particles = export_particles(scene, options.threads);
  const double dt_s = export_dt_s(scene);
  const double r_col = 0.5 * scene.column.diameter_m;
  const MeshGeometry g = make_mesh_geometry(scene.mesh, r_col);
  record_outputs(out_dir, liggghts_export_files());
  write_file_atomically(out_dir / "bed.data", data_file_text(scene, simulation_box(scene, g, particles), particles));
  if (g.kind != MeshKind::none) write_ascii_stl(sieve_triangle_mesh(g, r_col, options.chord_error_m), out_dir / "sieve.stl");
  if (scene.column.enabled) {
    const double z0 = std::isfinite(g.bottom_z_m) ? g.bottom_z_m : 0.0;
    write_ascii_stl(column_triangle_mesh(r_col, z0, scene.column.height_m, options.chord_error_m), out_dir / "column.stl");
  }
  write_file_atomically(out_dir / "in.sievelab", liggghts_deck_text(scene, particles, options, dt_s));
}

const std::vector<std::string>& liggghts_export_files() {
  static const std::vector<std::string> files{"in.sievelab", "bed.data", "sieve.stl", "column.stl"};
  return files;
}

int export_liggghts_command(const std::string& scene, const std::vector<std::string>& sets, const std::string& out_dir,
                            double chord_error_m, bool force) {
  try {
    const LoadedScene loaded = load_scene_file(resolve_scene_argument(scene), sets);
    const std::string hint = liggghts_run_hint(out_dir);  // refuses a path that is no shell word
    const FileLock lock = claim_output_folder(out_dir, force, "export", [](const std::filesystem::path& dir) {
      return std::filesystem::exists(dir / "in.sievelab");
    });
    if (force) remove_recorded_outputs(out_dir, liggghts_export_files());
    LiggghtsExportOptions options;
    options.chord_error_m = chord_error_m;
    export_liggghts(loaded.scene, out_dir, options);
    std::printf("wrote %s/in.sievelab (run: %s)\n", deck_text(out_dir).c_str(), hint.c_str());
    return kExitOk;
  } catch (const SceneFileError& e) {
    std::fprintf(stderr, "sievelab export: %s\n", e.what());
    return kExitBadInput;
  } catch (const SceneError& e) {
    std::fprintf(stderr, "sievelab export: %s (%s)\n", e.what(), e.key().c_str());
    return kExitBadInput;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "sievelab export: %s\n", e.what());
    return kExitBadInput;
  } catch (const WriteError& e) {
    std::fprintf(stderr, "sievelab export: %s\n", e.what());
    return kExitWriteFailed;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sievelab export: %s\n", e.what());
    return kExitBadInput;
  }
}

}  // namespace sievelab
