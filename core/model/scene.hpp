// The scene: every number a run is made of, as plain data (no behaviour).
// Mirrors the TOML contract of DESIGN.md key for key; units are in the names.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace sievelab {

enum class MeshKind { woven, plate, bead, floor, none };
enum class Arrangement { random, small_top, small_bottom };
// What mesh.aperture_m measures for the bead mesh (bead_mesh.hpp): the clear opening between two
// parallel chains, or the largest sphere that passes an aperture's centre.
enum class BeadAperture { between_chains, passing };

const char* to_string(MeshKind kind);
const char* to_string(Arrangement arrangement);
bool parse_mesh_kind(const std::string& text, MeshKind& out);
bool parse_arrangement(const std::string& text, Arrangement& out);
const char* to_string(BeadAperture aperture);
bool parse_bead_aperture(const std::string& text, BeadAperture& out);

struct TimeSection {
  double dt_s = 1e-5;
  bool dt_auto = false;       // time.dt_s = "auto": measured on the scene's impacts (core/contact/resolved_step.hpp)
  double duration_s = 2.0;    // of vibration, after settling
};

struct OutputSection {
  double every_s = 0.01;      // sampling of timeseries.csv (and particles.csv)
  bool particles = false;     // write particles.csv
  bool phase_locked = false;  // sample at phase_deg after each every_s grid time (core/sim/sample_clock.hpp)
  double phase_deg = 0;       // vibration phase of the phase-locked samples, [0, 360)
};

struct MaterialSection {
  double density_kgpm3 = 2550.0;
  double youngs_modulus_pa = 6.68e7;
  double poisson_ratio = 0.3;
};

struct WallSection {
  double youngs_modulus_pa = 6.68e7;
  double poisson_ratio = 0.3;
  bool rigid = false;         // walls, floor and mesh infinitely stiff
};

struct ContactSection {
  double friction_particle = 0.5;
  double friction_wall = 0.4663;
  double restitution_particle = 0.9;
  double restitution_wall = 0.9;
};

struct GravitySection {
  double g_mps2 = 9.81;       // along -z
};

struct ColumnSection {
  double diameter_m = 0.20;
  double height_m = 0.15;
  bool enabled = true;
};

struct MeshSection {
  MeshKind kind = MeshKind::woven;
  double aperture_m = 8.5e-3;     // clear opening w between wires / bars / bead chains
  double wire_m = 2.125e-3;       // wire gauge d_m (woven), bar width and thickness (plate)
  double bead_diameter_m = 4.25e-3;  // bead mesh only (Shimosaka et al.)
  BeadAperture bead_aperture = BeadAperture::between_chains;  // bead mesh only
};

struct VibrationSection {
  double frequency_hz = 28.0;
  double amplitude_m = 1.5e-3;
};

struct ParticlesSection {
  std::uint64_t seed = 1;
  Arrangement arrangement = Arrangement::random;
  double small_diameter_m = 7.0e-3;
  double large_diameter_m = 10.5e-3;
  int small_count = 281;
  int large_count = 563;
  bool settle = true;             // settle on a closed shutter; it opens at t = 0
  // 0: the counts as given. > 0: both counts scaled by one factor (their ratio kept) so that the
  // spheres' total volume is this, e.g. the same bed volume for every size pair (bed.hpp).
  double bed_volume_m3 = 0;
};

// An explicit particle; any of them replaces the generated bed (no settling, t = 0 is this state).
struct ExplicitParticle {
  std::array<double, 3> position_m{0, 0, 0.05};
  std::array<double, 3> velocity_mps{0, 0, 0};
  std::array<double, 3> angular_velocity_rps{0, 0, 0};
  double diameter_m = 0.02;
};

// An extra static plane wall (tests, inclines): particles live on the side the normal points to.
struct PlaneWall {
  std::array<double, 3> point_m{0, 0, 0};
  std::array<double, 3> normal{0, 0, 1};
};

struct Scene {
  std::string name = "default";
  TimeSection time;
  OutputSection output;
  MaterialSection material;
  WallSection wall;
  ContactSection contact;
  GravitySection gravity;
  ColumnSection column;
  MeshSection mesh;
  VibrationSection vibration;
  ParticlesSection particles;
  std::vector<ExplicitParticle> particle;  // [[particle]]
  std::vector<PlaneWall> plane;            // [[plane]]
};

}  // namespace sievelab
