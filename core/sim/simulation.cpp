#include "core/sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "core/io/state_file.hpp"
#include "core/sim/diagnostics.hpp"
#include "core/sim/energy.hpp"
#include "core/sim/world.hpp"
#include "core/util/fnv.hpp"

namespace sievelab {

namespace {
// Settling ends when no particle moves faster than this, checked every kSettleCheckSteps.
constexpr double kSettleSpeedMps = 0.01;
constexpr int kSettleCheckSteps = 200;
constexpr double kSettleMaxS = 5.0;

// The end of settling: the vibration starts at t = 0, from a state whose forces and energy
// ledger are those of t = 0 (the mesh's velocity there enters the wall dashpots).
void start_vibration(World& w) {
  const VibrationSection& v = w.model.scene.vibration;
  w.state.vibration = Vibration::start(v.frequency_hz, v.amplitude_m);
  reset_energy_ledger(w);
}

}  // namespace

Simulation::Simulation(const Scene& scene, const SimulationOptions& options)
    : world_(std::make_unique<World>(scene, options)) {}
Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

const Scene& Simulation::scene() const { return world_->model.scene; }
const TimeStepReport& Simulation::time_step() const { return world_->model.time_step; }
std::vector<std::string> Simulation::warnings() const { return world_->state.warnings; }
World& Simulation::world() { return *world_; }
const World& Simulation::world() const { return *world_; }

void Simulation::settle() {
  World& w = *world_;
  State& s = w.state;
  if (s.settled) return;
  const double dt = w.model.dt_s;
  const auto max_steps = static_cast<std::uint64_t>(kSettleMaxS / dt);
  // at least the time to fall from the top of the bed
  double z_top = 0;
  for (double z : s.particles.z) z_top = std::max(z_top, z);
  const auto min_steps = static_cast<std::uint64_t>(std::sqrt(2 * std::max(z_top, 0.0) / std::max(w.model.g_mps2, 1e-9)) / dt);
  for (;;) {
    step_world(w);
    if (s.settle_steps < min_steps || s.settle_steps % kSettleCheckSteps) continue;
    double v2max = 0;
    const Particles& p = s.particles;
    for (std::size_t i = 0; i < p.size(); ++i)
      v2max = std::max(v2max, p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]);
    if (v2max < kSettleSpeedMps * kSettleSpeedMps) break;
    if (s.settle_steps >= max_steps) {
      s.warnings.push_back("settling did not come to rest within " + std::to_string(kSettleMaxS) +
                           " s (fastest particle " + std::to_string(std::sqrt(v2max)) + " m/s); started anyway");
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
}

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
  if (!world_->state.settled) settle();
  step_world(*world_);
  if (world_->state.cycle_blocking.enabled) advance_cycle_blocking(*world_);
}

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

void Simulation::save_state(const std::filesystem::path& path, const std::string& scene_text) const {
  write_state_file(*world_, path, scene_text);
}
void Simulation::load_state(const std::filesystem::path& path, const std::string& scene_text) {
  read_state_file(*world_, path, scene_text);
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
