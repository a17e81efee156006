// The simulation: a scene turned into a model (constants) and a state (structure of arrays),
// stepped with a fixed dt. The only object the faces (CLI, window, benchmarks) talk to.
#pragma once
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string_view>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/io/binary_stream.hpp"
#include "core/model/scene.hpp"
#include "core/sim/bed.hpp"
#include "core/sim/cycle_blocking.hpp"
#include "core/sim/snapshot.hpp"
#include "core/sim/stage_times.hpp"

namespace sievelab {

// The critical time step and what it was derived from (see core/contact/time_step.hpp).
struct TimeStepReport {
  double rayleigh_s = 0;         // Rayleigh wave step of the smallest particle
  double hertz_contact_s = 0;    // shortest Hertz contact duration at the impact speed
  double dashpot_s = 0;          // shortest dashpot step kDashpotFraction m*/c at that impact (inf: no damping)
  double impact_speed_mps = 0;   // the scene's largest expected impact speed
  double critical_s = 0;         // the largest dt we call safe: min(f_R * rayleigh, hertz / n_c, dashpot)
  double dt_s = 0;               // the dt the run uses
  bool dt_auto = false;
  // time.dt_s = "auto" (core/contact/resolved_step.hpp): what the pick measured, worst over
  // the scene's kinds of contact; zero and empty for a fixed dt
  struct Auto {
    double cap_s = 0;                 // the stability cap, kRayleighFraction rayleigh_s
    double restitution_error = 0;     // |e - e_ref|
    double duration_error = 0;        // |t_c / t_ref - 1|
    double tangential_error = 0;      // |u - u_ref| / u_in
    double margin_energy_error = 0;   // the impacts' energy error at kMarginFactor dt_s
    std::string binding;              // why not the next larger candidate
    std::string worst_kind;           // the kind of contact nearest its tolerance at the pick
    int kinds = 0;                    // kinds of contact measured
    long probe_steps = 0;             // impact steps integrated (the rule's cost)
  } auto_step;
};

// A run stopped by a stability guard (exit status 3).
class StabilityError : public std::runtime_error {
 public:
  StabilityError(const std::string& what, std::uint64_t step, long particle_id)
      : std::runtime_error(what), step_(step), particle_id_(particle_id) {}
  std::uint64_t step() const { return step_; }
  long particle_id() const { return particle_id_; }  // -1 when no particle is to blame
 private:
  std::uint64_t step_;
  long particle_id_;
};

// A scene the physics cannot run as given (exit status 2): e.g. the bed does not fit.
class SceneError : public std::runtime_error {
 public:
  SceneError(const std::string& key, const std::string& what)
      : std::runtime_error(what), key_(key) {}
  const std::string& key() const { return key_; }
 private:
  std::string key_;
};

// Energy bookkeeping (J), kept during the step.
struct EnergyLedger {
  double kinetic_j = 0;      // translational + rotational
  double potential_j = 0;    // gravity, relative to z = 0
  double elastic_j = 0;      // stored in normal and tangential springs
  double work_in_j = 0;      // done on the particles by moving walls and mesh since t = 0
  double dissipated_j = 0;   // by damping and friction since t = 0
  double initial_j = 0;      // kinetic + potential + elastic at t = 0
  // (now - initial) - work_in + dissipated; 0 for an exact integration
  double residual_j() const { return kinetic_j + potential_j + elastic_j - initial_j - work_in_j + dissipated_j; }
};

// Settling (Simulation::settle): at rest when no particle moves faster than kSettleRestSpeedMps,
// checked every kSettleCheckSteps; never longer than kSettleMaxS of simulated settling.
inline constexpr double kSettleRestSpeedMps = 0.01;
inline constexpr int kSettleCheckSteps = 200;
inline constexpr double kSettleMaxS = 5.0;

// How far settling has come (Simulation::settle). Settling ends at the first check (every
// check_steps steps, from min_steps on) at which no particle moves faster than rest_speed_mps,
// and at max_steps (max_s of simulated settling) in any case.
struct SettleProgress {
  std::uint64_t steps = 0;          // settling steps so far
  std::uint64_t min_steps = 0;      // the fall from the top of the bed onto the shutter: rest is not checked before
  std::uint64_t max_steps = 0;      // the cap
  std::uint64_t check_steps = 0;    // the fastest speed is measured every this many steps
  double dt_s = 0;
  double max_s = 0;                 // the cap in simulated seconds (max_steps dt)
  double fastest_mps = -1;          // fastest particle at the last check; < 0 before the first
  double rest_speed_mps = 0;        // at rest below this
};
using SettleCallback = std::function<bool(const SettleProgress&)>;

struct SimulationOptions {
  int threads = 0;               // 0: all cores
  bool allow_unstable = false;   // run a dt above the critical step anyway (with a warning)
  // Neighbour-list skin in smallest radii; 0: the engine's (0.4). The list is exact whatever
  // the skin: it sets only how often the list is rebuilt (a cost knob, for `converge --skin`).
  double neighbour_skin_radii = 0;
};
// Called while a generated bed is placed (every kBedProgressEvery particles and at the end).
using BedProgressCallback = std::function<void(const BedProgress&)>;

class World;  // the model, the state and the work space (core/sim/world.hpp)

class Simulation {
 public:
  // Builds the bed and checks dt against the critical step. Throws SceneError for a scene
  // the physics cannot run, StabilityError for a dt above the critical step (unless allowed).
  // on_bed_progress (may be empty): progress of placing a generated bed, which takes seconds
  // for millions of particles (building cannot be cancelled from it).
  Simulation(const Scene& scene, const SimulationOptions& options, const BedProgressCallback& on_bed_progress = {});
  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;

  const Scene& scene() const;
  const TimeStepReport& time_step() const;
  double neighbour_skin_radii() const;  // the skin in use, in smallest radii
  std::vector<std::string> warnings() const;  // e.g. an allowed unstable dt

  // Generated bed with particles.settle: fall onto the closed shutter until at rest, then
  // open it. Simulated time stays at 0 (settling happens before t = 0). No-op otherwise.
  // Bounded: at most SettleProgress::max_steps (5 s of simulated settling) for any gravity (a
  // scene whose bed cannot fall onto the shutter within that is refused when it is built).
  // on_progress (may be empty) is called before every settling step; when it returns false,
  // settling stops there and settle returns false: the bed stays unsettled, and a later
  // settle() goes on from where it stopped (the same bits as one uninterrupted settle).
  // Returns true when the bed is settled.
  bool settle(const SettleCallback& on_progress = {});
  bool settled() const;
  // A settled bed at t = 0 (settled, no step since) starts over with another vibration:
  // exactly what settle() would have ended with for it, since settling never moves the mesh.
  // For a bed loaded from the settled-bed cache (app/cache/bed_cache.hpp) that was saved with other
  // vibration settings. Throws std::logic_error for a bed that is not settled or has stepped.
  void restart_vibration(double frequency_hz, double amplitude_m);

  // One fixed step of dt. Throws StabilityError when a guard trips (NaN, energy growth
  // with no source, overlap beyond the limit, a particle outside the domain).
  void step();
  // Wall-clock time per stage of the steps from now on (core/sim/stage_times.hpp), summed into
  // stage_times() until reset; off by default (then a branch per stage). Never changes a result.
  void time_stages(bool on);
  const StageTimes& stage_times() const;
  void reset_stage_times();
  // Steps until time() >= t_s (rounded to whole steps).
  void run_until(double t_s);

  double time_s() const;
  std::uint64_t step_count() const;
  int particle_count() const;       // particles still in the simulation
  int threads() const;
  // Solo stepping: the next steps run on the calling thread alone, as one block, and the other
  // threads sleep (ThreadPool::set_solo), until it is turned off. Never changes a result.
  void set_solo_stepping(bool on);

  // Live vibration change (window sliders): takes effect at the next step, the mesh's
  // position and velocity stay continuous (see core/sim/vibration.hpp).
  void set_vibration(double frequency_hz, double amplitude_m);
  double mesh_z_m() const;
  double mesh_vz_mps() const;

  // Takes a sample of the diagnostics now: updates the blocking map (with its "since when")
  // and appends the sample to the curve that snapshots carry.
  Sample sample();
  const std::vector<ApertureState>& apertures() const;  // blocking map now

  // Cycle-resolved blocking (core/sim/cycle_blocking.hpp): from now on each step checks the
  // vibration phase and observes the blocking map kCycleSubsamples times per period; cycles()
  // are the completed periods. Off until asked for (it costs a scan of the particles per
  // observation); settles first when needed; a state file carries it on.
  void track_cycles();
  bool tracking_cycles() const;
  const std::vector<CycleSample>& cycles() const;
  double vibration_phase_rad() const;  // phi mod 2 pi, [0, 2 pi)
  // summary.json's "blocking": the periods, the last window_s of them, and the plug history
  BlockingSummary blocking_summary(double window_s) const;
  const std::vector<Sample>& curve() const;  // the samples so far
  EnergyLedger energy() const;
  Snapshot snapshot() const;                        // a copy for viewers
  std::uint64_t state_hash() const;                 // FNV-1a over the full state's bits

  // The whole state to bytes and back (core/io/state_file.hpp; app/outputs/state_io.hpp keeps
  // them in files): a loaded state steps on bit for bit as if the run had never stopped.
  // scene_text names the scene (the CLI passes the resolved scene as TOML); a state saved for
  // another text is refused. load_state_bytes needs a Simulation built from the same scene and
  // throws StateFileError (state unchanged then); where names the bytes' origin in messages.
  std::string save_state_bytes(const std::string& scene_text) const;
  void save_state(const std::string& scene_text, const ByteSink& sink) const;  // the same, in pieces
  void load_state_bytes(std::string_view bytes, const std::string& scene_text, const std::string& where = "state");

  // Per-particle state (ids, positions, velocities, angular velocities), for particles.csv
  // and the VTK dumps, ordered by id (memory order is the list rebuild's cell order)
  struct ParticleRow {
    std::uint32_t id;
    double x_m, y_m, z_m, vx_mps, vy_mps, vz_mps, wx_rps, wy_rps, wz_rps, radius_m;
    SizeClass size_class = SizeClass::small;
  };
  std::vector<ParticleRow> particle_rows() const;

  // The guards a run applies, on the state as it is (for a state from elsewhere, such as the
  // settled-bed cache, before its first step): every position and velocity finite, every
  // particle inside the domain and the column, no overlap beyond the guard, no particle faster
  // than the scene's largest expected impact speed, the energy ledger finite. Empty when it
  // passes, else what failed (naming the particle by id).
  std::string state_fault() const;

  World& world();  // for tests and benchmarks of the core only
  const World& world() const;

 private:
  std::unique_ptr<World> world_;
};

}  // namespace sievelab
