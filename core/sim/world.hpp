// Everything one simulation is made of, split the MuJoCo way:
//   Model — constants derived once from the scene (never written by the step),
//   State — what the step advances (particles, contact history, vibration, time, tallies),
//   the work space (thread pool, neighbour list scratch) lives beside them.
#pragma once
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/contact/contact_law.hpp"
#include "core/mesh/mesh.hpp"
#include "core/model/scene.hpp"
#include "core/neighbor/verlet_list.hpp"
#include "core/sim/cycle_blocking.hpp"
#include "core/sim/pair_kernel.hpp"
#include "core/sim/particles.hpp"
#include "core/sim/simulation.hpp"
#include "core/sim/vibration.hpp"
#include "core/util/thread_pool.hpp"

namespace sievelab {

struct Plane {
  Vec3 point{0, 0, 0};
  Vec3 normal{0, 0, 1};  // unit, towards the particles
};

// Keys of the wall-contact history slots (particles.hpp WallHistory::key).
inline constexpr std::uint64_t kKeyColumn = 1;
inline constexpr std::uint64_t kKeyShutter = 2;
inline constexpr std::uint64_t kKeyPlane0 = 16;                // + plane index
inline constexpr std::uint64_t kKeyMeshBit = 1ull << 63;       // | mesh feature id

struct Model {
  Scene scene;
  double dt_s = 1e-5;
  double g_mps2 = 9.81;
  ContactLaw particle_law;           // particle-particle
  ContactLaw wall_law;               // particle-wall, -mesh, -floor, -shutter
  MeshGeometry mesh;
  double passing_diameter_m = 0;     // largest sphere that passes an aperture
  bool column = true;
  double column_radius_m = 0.1;
  std::vector<Plane> planes;
  double shutter_gap_m = 1e-3;       // shutter top above the mesh top while settling
  double shutter_z_m = 0;            // shutter top surface (mesh frame)
  double overlap_limit = 0.2;        // guard: overlap / smaller radius
  double domain_top_m = 10;          // guard: particles above this have left the domain
  double domain_bottom_m = -10;      // guard: or below this (no mesh under them)
  double large_diameter_m = 0;       // for small-at-bottom
  TimeStepReport time_step;
  int threads = 1;
};

struct State {
  Particles particles;
  std::vector<std::uint8_t> alive;   // scratch for the neighbour list rebuild
  VerletList neighbours;
  Vibration vibration;
  bool shutter_closed = false;
  double t_s = 0;
  std::uint64_t step = 0;
  std::uint64_t settle_steps = 0;
  bool settled = false;
  // tallies
  int small_initial = 0;
  int small_sieved = 0;
  int large_leaked = 0;              // large particles that passed the mesh (should stay 0)
  double removed_energy_j = 0;       // kinetic + potential carried away by sieved particles
  double removed_work_j = 0, removed_dissipated_j = 0;
  double initial_energy_j = 0;
  // blocking map (countable apertures in fixed order)
  std::vector<ApertureState> apertures;
  std::vector<int> aperture_lookup;  // dense (i, j) -> index into apertures, -1 when not countable
  int lookup_half = 0;               // lookup grid is (2 half + 1)^2 around (0, 0)
  std::vector<std::vector<std::uint32_t>> pluggers;  // per aperture: ids that plugged it, sorted
  std::uint64_t plug_starts = 0;     // plugs begun so far, all apertures
  std::vector<std::uint8_t> small_reached;  // by id: kReachedBottom | kTouchedMesh (bed_bottom.hpp)
  CycleBlocking cycle_blocking;      // per-period blocking (cycle_blocking.hpp)
  std::vector<Sample> curve;
  std::vector<std::string> warnings;
};

// Per-thread results of a parallel pass, combined in a fixed order.
struct Guard {
  double worst_overlap = 0;          // overlap / smaller radius
  long worst_overlap_id = -1;
  long nan_id = -1;
  double max_disp2 = 0;              // largest squared displacement since the list was built
  bool sieve_flag = false;           // some particle may have passed the mesh or left the domain
};

inline constexpr int kMaxThreads = 64;  // threads the step uses at most (more are idle)

class World {
 public:
  World(const Scene& scene, const SimulationOptions& options);
  Model model;
  State state;
  std::unique_ptr<ThreadPool> pool;
  // results of the pairs that cross blocks (core/sim/step.cpp), (cross pairs x 8): force on the
  // owner (3), n x F_t (3), half the dissipated and half the elastic energy
  std::vector<double> cross_out;
  SpacedArray<double> elastic;        // (n) elastic energy in the particle's contacts (pairs halved)
  std::array<Guard, kMaxThreads> thread_guards{};  // per-block results of a pass (blocks <= 64)
  // Pair constants of the list build constants_build, pair k's at base[pair_kind[k]]: when the
  // particles come in at most kMaxSpecies kinds (radius and mass, bit for bit), base is
  // species_pairs, one entry per kind of pair (species_count^2, particle i's kind species[i]),
  // and pair_constants is empty; else base is pair_constants, one per pair, species_count 0.
  std::vector<PairConstants> pair_constants;
  std::vector<std::uint32_t> pair_kind;         // (pairs)
  std::vector<std::uint8_t> species;            // (n) scratch of the build
  std::vector<PairConstants> species_pairs;     // (species_count x species_count)
  int species_count = 0;
  static constexpr int kMaxSpecies = 8;
  std::uint64_t constants_build = ~std::uint64_t{0};
  // Run the generic force pass (every scene feature tested at run time) instead of the one
  // specialised for this scene: the same numbers, for benchmarks of what specialising saves.
  bool generic_step = false;
};

// The stages of one step (core/sim/step.cpp), in the paper's order (Fig. 3).
void compute_forces(World& w, Guard& guard);
void step_world(World& w);
void rebuild_neighbours(World& w);

}  // namespace sievelab
