#include "python/src/scripted_run.hpp"

#include <utility>

#include "app/commands/run_resume.hpp"
#include "app/outputs/number_format.hpp"
#include "app/outputs/state_io.hpp"
#include "app/scene/scene_keys.hpp"

namespace sievelab {

namespace {

// A SceneError of the core (a key the physics cannot run as given) placed in the scene as the CLI
// places it: "scene.toml:12: particles.small_count: ...".
[[noreturn]] void throw_placed(const LoadedScene& loaded, const SceneError& e) {
  const SceneOrigin origin = loaded.origin(e.key()).value_or(SceneOrigin{loaded.source, 0});
  throw SceneFileError(loaded.where(e.key()) + ": " + e.key() + ": " + e.what(), e.key(), origin);
}

Simulation build_simulation(const LoadedScene& loaded, const SimulationOptions& options) {
  try {
    return Simulation(loaded.scene, options);
  } catch (const SceneError& e) {
    throw_placed(loaded, e);
  }
}

}  // namespace

ScriptedRun::ScriptedRun(LoadedScene loaded, const SimulationOptions& options)
    : loaded_(std::move(loaded)), sim_(build_simulation(loaded_, options)), identity_(scene_identity(loaded_.scene)) {}

void ScriptedRun::start() {
  if (started_) return;
  try {
    sim_.settle();
  } catch (const SceneError& e) {  // found only once the bed is built
    throw_placed(loaded_, e);
  }
  sim_.sample();  // t = 0, as `sievelab run` records it
  started_ = true;
  schedule_next_sample();
}

// The CLI's grid: the next sample is due at the first step at or past k * every_s, within half a
// step (so that a dt dividing every_s samples exactly on the grid).
void ScriptedRun::schedule_next_sample() {
  const double half_dt_s = 0.5 * sim_.time_step().dt_s;
  next_sample_ = static_cast<std::uint64_t>((sim_.time_s() + half_dt_s) / loaded_.scene.output.every_s) + 1;
}

void ScriptedRun::step() {
  start();
  sim_.step();
  const double half_dt_s = 0.5 * sim_.time_step().dt_s;
  if (sim_.time_s() >= static_cast<double>(next_sample_) * loaded_.scene.output.every_s - half_dt_s) {
    sim_.sample();
    schedule_next_sample();
  }
}

bool ScriptedRun::before(double t_s) const { return sim_.time_s() < t_s - 0.5 * sim_.time_step().dt_s; }

namespace {

// The message of a refused --set value (app/scene/scene_file.cpp), with "set_vibration" for where.
void check_key_value(const char* path, double value) {
  const SceneKey* key = find_scene_key(path);
  if (key == nullptr || key->range.contains(value)) return;
  SceneOrigin origin{"set_vibration", 0};
  throw SceneFileError(origin.describe() + ": " + path + ": " + format_number(value) +
                           " is out of range (allowed: " + describe_allowed(*key) + ")",
                       path, origin);
}

}  // namespace

void ScriptedRun::check_vibration(double frequency_hz, double amplitude_m) {
  check_key_value("vibration.frequency_hz", frequency_hz);
  check_key_value("vibration.amplitude_m", amplitude_m);
}

void ScriptedRun::set_vibration(double frequency_hz, double amplitude_m) {
  check_vibration(frequency_hz, amplitude_m);
  sim_.set_vibration(frequency_hz, amplitude_m);
}

void ScriptedRun::save_state(const std::filesystem::path& path) const { save_state_file(sim_, path, identity_); }

void ScriptedRun::load_state(const std::filesystem::path& path) {
  load_state_file(sim_, path, identity_);
  started_ = !sim_.snapshot().curve.empty();
  if (started_) schedule_next_sample();
}

}  // namespace sievelab
