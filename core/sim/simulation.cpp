#include "core/sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "core/io/state_file.hpp"
#include "core/sim/diagnostics.hpp"
#include "core/sim/energy.hpp"
#include "core/sim/preflight.hpp"
#include "core/sim/world.hpp"
#include "core/util/fnv.hpp"

namespace sievelab {

namespace {
double fastest_speed2(const Particles& p) {  // m^2/s^2
  double v2max = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    v2max = std::max(v2max, p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]);
  return v2max;
}

// The step bounds of settling. The cap is a number of steps of simulated time, whatever the
// gravity; the minimum (the free fall from the top of the bed, z = g t^2 / 2) never exceeds it
// and is computed in floating point first (for a tiny g it is beyond any integer).
SettleProgress settle_limits(const World& w) {
  SettleProgress l;
  const double dt = w.model.dt_s;
  l.dt_s = dt;
  l.max_s = kSettleMaxS;
  l.max_steps = static_cast<std::uint64_t>(kSettleMaxS / dt);
  l.check_steps = kSettleCheckSteps;
  l.rest_speed_mps = kSettleRestSpeedMps;
  double z_top = 0;
  for (double z : w.state.particles.z) z_top = std::max(z_top, z);
  const double g = w.model.g_mps2;
  const double fall_steps = g > 0 ? std::sqrt(2 * z_top / g) / dt : INFINITY;
  l.min_steps = fall_steps < static_cast<double>(l.max_steps) ? static_cast<std::uint64_t>(fall_steps) : l.max_steps;
  return l;
}

// The end of settling: the vibration starts at t = 0, from a state whose forces and energy
// ledger are those of t = 0 (the mesh's velocity there enters the wall dashpots).
void start_vibration(World& w) {
  const VibrationSection& v = w.model.scene.vibration;
  w.state.vibration = Vibration::start(v.frequency_hz, v.amplitude_m);
  reset_energy_ledger(w);
}

}  // namespace

namespace {

double smallest_radius_m(const World& w) {
  double r_min = 1e300;
  for (double radius : w.state.particles.radius) r_min = std::min(r_min, radius);
  return r_min;
}

}  // namespace

Simulation::Simulation(const Scene& scene, const SimulationOptions& options, const BedProgressCallback& on_bed_progress)
    : world_(std::make_unique<World>(scene, options, on_bed_progress)) {
  if (options.neighbour_skin_radii > 0 && world_->state.particles.size() > 0) {
    world_->state.neighbours.skin_m = options.neighbour_skin_radii * smallest_radius_m(*world_);
    rebuild_neighbours(*world_);
  }
}

double Simulation::neighbour_skin_radii() const {
  return world_->state.particles.size() > 0 ? world_->state.neighbours.skin_m / smallest_radius_m(*world_) : 0;
}
Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

const Scene& Simulation::scene() const { return world_->model.scene; }
const TimeStepReport& Simulation::time_step() const { return world_->model.time_step; }
std::vector<std::string> Simulation::warnings() const { return world_->state.warnings; }
World& Simulation::world() { return *world_; }
const World& Simulation::world() const { return *world_; }

bool Simulation::settle(const SettleCallback& on_progress) {
  World& w = *world_;
  State& s = w.state;
  if (s.settled) return true;
  SettleProgress progress = settle_limits(w);
  for (;;) {
    progress.steps = s.settle_steps;
    if (on_progress && !on_progress(progress)) return false;
    step_world(w);
    if (s.settle_steps % kSettleCheckSteps) continue;
    const double v2max = fastest_speed2(s.particles);
    progress.fastest_mps = std::sqrt(v2max);
    if (s.settle_steps < progress.min_steps) continue;
    if (v2max < kSettleRestSpeedMps * kSettleRestSpeedMps) break;
    if (s.settle_steps >= progress.max_steps) {
      s.warnings.push_back("settling did not come to rest within " + std::to_string(kSettleMaxS) +
                           " s (fastest particle " + std::to_string(progress.fastest_mps) + " m/s); started anyway");
      break;
    }
  }
  // open the shutter: t = 0, vibration starts
  s.shutter_closed = false;
  for (WallHistory& h : s.particles.wall)
    if (h.key == kKeyShutter) h = WallHistory{};
  s.settled = true;
  s.t_s = 0;
  s.step = 0;
  start_vibration(w);
  return true;
}

std::string Simulation::state_fault() const { return sievelab::state_fault(*world_); }

bool Simulation::settled() const { return world_->state.settled; }

void Simulation::restart_vibration(double frequency_hz, double amplitude_m) {
  World& w = *world_;
  if (!w.state.settled || w.state.step != 0 || w.state.t_s != 0)
    throw std::logic_error("restart_vibration: the bed is not a settled bed at t = 0");
  w.model.scene.vibration.frequency_hz = frequency_hz;
  w.model.scene.vibration.amplitude_m = amplitude_m;
  start_vibration(w);
}

void Simulation::step() {
  World& w = *world_;
  if (!w.state.settled) settle();
  step_world(w);
  if (w.state.cycle_blocking.enabled) {
    StageClock clock(w.time_stages ? &w.stage_times : nullptr);
    advance_cycle_blocking(w);
    clock.lap(Stage::diagnostics);
  }
}

void Simulation::time_stages(bool on) { world_->time_stages = on; }
const StageTimes& Simulation::stage_times() const { return world_->stage_times; }
void Simulation::reset_stage_times() { world_->stage_times = StageTimes{}; }

void Simulation::track_cycles() {
  if (!world_->state.settled) settle();
  start_cycle_blocking(*world_);
}
bool Simulation::tracking_cycles() const { return world_->state.cycle_blocking.enabled; }
const std::vector<CycleSample>& Simulation::cycles() const { return world_->state.cycle_blocking.completed; }
BlockingSummary Simulation::blocking_summary(double window_s) const {
  const State& s = world_->state;
  return summarise_blocking(s.cycle_blocking.completed, s.apertures, s.plug_starts, window_s);
}
const std::vector<Sample>& Simulation::curve() const { return world_->state.curve; }
double Simulation::vibration_phase_rad() const { return std::fmod(world_->state.vibration.phase_rad, 2 * M_PI); }

void Simulation::run_until(double t_s) {
  const double dt = world_->model.dt_s;
  while (world_->state.t_s + 0.5 * dt < t_s) step();
}

double Simulation::time_s() const { return world_->state.t_s; }
std::uint64_t Simulation::step_count() const { return world_->state.step; }
int Simulation::particle_count() const { return static_cast<int>(world_->state.particles.size()); }
int Simulation::threads() const { return world_->model.threads; }

void Simulation::set_solo_stepping(bool on) { sievelab::set_solo_stepping(*world_, on); }

void Simulation::set_vibration(double frequency_hz, double amplitude_m) {
  World& w = *world_;
  w.model.scene.vibration.frequency_hz = frequency_hz;
  w.model.scene.vibration.amplitude_m = amplitude_m;
  if (w.state.vibration.running) w.state.vibration.retarget(frequency_hz, amplitude_m);
}
double Simulation::mesh_z_m() const { return world_->state.vibration.z_m(); }
double Simulation::mesh_vz_mps() const { return world_->state.vibration.vz_mps(); }

Sample Simulation::sample() {
  const Sample s = take_sample(*world_);
  world_->state.curve.push_back(s);
  return s;
}
const std::vector<ApertureState>& Simulation::apertures() const { return world_->state.apertures; }
EnergyLedger Simulation::energy() const { return energy_ledger(*world_); }

Snapshot Simulation::snapshot() const {
  const World& w = *world_;
  const Particles& p = w.state.particles;
  Snapshot s;
  s.step = w.state.step;
  s.t_s = w.state.t_s;
  const std::size_t n = p.size();
  s.x_m.resize(n); s.y_m.resize(n); s.z_m.resize(n); s.radius_m.resize(n); s.speed_mps.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    s.x_m[i] = static_cast<float>(p.x[i]);
    s.y_m[i] = static_cast<float>(p.y[i]);
    s.z_m[i] = static_cast<float>(p.z[i]);
    s.radius_m[i] = static_cast<float>(p.radius[i]);
    s.speed_mps[i] = static_cast<float>(std::sqrt(p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]));
  }
  s.size_class.assign(p.size_class.begin(), p.size_class.end());
  s.id.assign(p.id.begin(), p.id.end());
  s.mesh = w.model.mesh;
  s.mesh_z_m = w.state.vibration.z_m();
  s.column_enabled = w.model.column;
  s.column_diameter_m = w.model.scene.column.diameter_m;
  s.column_height_m = w.model.scene.column.height_m;
  s.apertures = w.state.apertures;
  s.curve = w.state.curve;
  s.cycles = w.state.cycle_blocking.completed;
  if (!s.curve.empty()) s.latest = s.curve.back();
  return s;
}

std::uint64_t Simulation::state_hash() const {
  const World& w = *world_;
  const Particles& p = w.state.particles;
  Fnv h;
  for (const auto* v : {&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.wx, &p.wy, &p.wz, &p.fx, &p.fy, &p.fz,
                        &p.tx, &p.ty, &p.tz, &p.work_in, &p.dissipated})
    h.vec(*v);
  h.vec(p.id);
  for (const WallHistory& s : p.wall) { h.value(s.key); h.bytes(s.xi, sizeof(s.xi)); }
  h.vec(w.state.neighbours.xi);
  h.vec(w.state.neighbours.partner);
  h.value(w.state.t_s);
  h.value(w.state.step);
  h.value(w.state.vibration.phase_rad);
  h.value(w.state.small_sieved);
  return h.get();
}

std::string Simulation::save_state_bytes(const std::string& scene_text) const {
  return state_bytes(*world_, scene_text);
}
void Simulation::save_state(const std::string& scene_text, const ByteSink& sink) const {
  write_state(*world_, scene_text, sink);
}
void Simulation::load_state_bytes(std::string_view bytes, const std::string& scene_text, const std::string& where) {
  read_state_bytes(*world_, bytes, scene_text, where);
}

std::vector<Simulation::ParticleRow> Simulation::particle_rows() const {
  const Particles& p = world_->state.particles;
  std::vector<ParticleRow> rows(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    rows[i] = {p.id[i], p.x[i], p.y[i], p.z[i], p.vx[i], p.vy[i], p.vz[i], p.wx[i], p.wy[i], p.wz[i], p.radius[i], p.size_class[i]};
  // memory order is cell order (the list rebuild sorts particles for locality); users and
  // outputs (particles.csv, VTK) get them by id, the same order at every sample
  std::sort(rows.begin(), rows.end(), [](const ParticleRow& a, const ParticleRow& b) { return a.id < b.id; });
  return rows;
}

}  // namespace sievelab
