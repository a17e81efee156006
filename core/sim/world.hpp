// Everything one simulation is made of, split the MuJoCo way:
//   Model — constants derived once from the scene (never written by the step),
//   State — what the step advances (particles, contact history, vibration, time, tallies),
//   the work space (thread pool, neighbour list scratch) lives beside them.
#pragma once
#include <array>
#include <atomic>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/contact/contact_law.hpp"
#include "core/mesh/mesh.hpp"
#include "core/model/scene.hpp"
#include "core/neighbor/verlet_list.hpp"
#include "core/sim/block_balance.hpp"
#include "core/sim/cycle_blocking.hpp"
#include "core/sim/pair_kernel.hpp"
#include "core/sim/particles.hpp"
#include "core/sim/simulation.hpp"
#include "core/sim/stage_times.hpp"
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

// What a pair that crosses from one block into a later one gives its two particles, kept from
// pass B for pass C (core/sim/contact_pass.cpp): 64 bytes, one cache line.
struct CrossResult {
  double force_n[3];          // on the owner (the partner takes its opposite)
  double nt[3];               // n x F_t: the torque on each is -(its radius) nt
  double half_dissipated_j;   // each particle's half of the energy the contact dissipated
  double half_elastic_j;      // each particle's half of the energy stored in the contact
};

// The pair constants of one neighbour list, pair k's at base[kind[k]]: when the particles come
// in at most kMaxSpecies kinds (radius and mass, bit for bit), base is species_pairs, one entry
// per kind of pair (species_count^2, particle i's kind species[i]) and per_pair is empty; else
// base is per_pair, one per pair, species_count 0 (core/sim/pair_table.cpp).
struct PairTable {
  static constexpr int kMaxSpecies = 8;
  std::vector<PairConstants> per_pair;        // (pairs) or empty
  std::vector<std::uint32_t> kind;            // (pairs)
  std::vector<std::uint8_t> species;          // (n) scratch of the build
  std::vector<PairConstants> species_pairs;   // (species_count x species_count)
  int species_count = 0;
};

class World {
 public:
  World(const Scene& scene, const SimulationOptions& options, const BedProgressCallback& on_bed_progress = {});
  Model model;
  State state;
  std::unique_ptr<ThreadPool> pool;
  // results of the pairs that cross blocks (core/sim/contact_pass.cpp), (cross pairs)
  std::vector<CrossResult> cross_results;
  SpacedArray<double> elastic;        // (n) elastic energy in the particle's contacts (pairs halved)
  std::array<Guard, kMaxThreads> thread_guards{};  // per-block results of a pass (blocks <= 64)
  // Passes B and C run as one job (step_passes.cpp): per block, the number of the last contact
  // pass whose B the block has finished, each on a cache line of its own.
  struct alignas(64) CrossReady {
    std::atomic<std::uint64_t> pass{0};
  };
  std::array<CrossReady, kMaxThreads> cross_ready{};
  std::uint64_t contact_passes = 0;
  BlockBalance balance;               // where the next list build cuts the blocks (block_balance.hpp)
  PairTable pair_table;               // of the current list, built with it (rebuild_neighbours)
  // Run the generic force pass (every scene feature tested at run time) instead of the one
  // specialised for this scene: the same numbers, for benchmarks of what specialising saves.
  bool generic_step = false;
  // Wall-clock time per stage of the step, summed while time_stages (stage_times.hpp); never
  // part of the state (its hash, its file).
  bool time_stages = false;
  StageTimes stage_times;

 private:
  // The work space (thread pool, neighbour list), the first forces and, for a bed that needs
  // no settling, the vibration's start.
  void start(const SimulationOptions& options);
};

// One step (core/sim/step.cpp), in the paper's order (Fig. 3).
void step_world(World& w);
// Its stages that others call: the forces alone (no kick, no sieve), and a rebuild of the
// neighbour list with the pair constants that go with it.
void compute_forces(World& w, Guard& guard);
void rebuild_neighbours(World& w);
// The next steps on the calling thread alone, the other threads asleep (ThreadPool::set_solo),
// in one block, until it is turned off: never changes a result.
void set_solo_stepping(World& w, bool on);

}  // namespace sievelab
