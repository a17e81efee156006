#include "app/gui/sim_loop.hpp"

#include <cmath>
#include <optional>

#include "app/cache/bed_cache.hpp"
#include "app/gui/running_mean.hpp"
#include "app/scene/scene_consistency.hpp"
#include "app/scene/scene_keys.hpp"

namespace sievelab {
namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }


template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

// An edited scene must pass what a scene file must pass: every key in its range, and the
// checks across keys (the bed fits the column, small < large). Returns the problem, if any.
std::optional<std::string> scene_problem(const Scene& scene) {
  for (const SceneKey& key : scene_keys()) {
    const KeyValue value = key.get(scene);
    const bool numeric = key.kind == KeyKind::number || key.kind == KeyKind::integer || key.kind == KeyKind::number_or_auto;
    double x = 0;
    if (const auto* d = std::get_if<double>(&value)) x = *d;
    else if (const auto* i = std::get_if<std::int64_t>(&value)) x = static_cast<double>(*i);
    else continue;  // booleans, choices and "auto" are valid by construction here
    if (numeric && !key.range.contains(x))
      return key.path + " = " + std::to_string(x) + " is outside the allowed range: " + describe_allowed(key);
  }
  if (const auto problem = find_inconsistency(scene)) return problem->key + ": " + problem->problem + " (" + problem->allowed + ")";
  return std::nullopt;
}

}  // namespace

const char* to_string(RunPhase phase) {
  switch (phase) {
    case RunPhase::building: return "building";
    case RunPhase::settling: return "settling";
    case RunPhase::running: return "running";
    case RunPhase::paused: return "paused";
    case RunPhase::stopped: return "stopped";
    case RunPhase::failed: return "failed";
  }
  return "?";
}

SimulationLoop::SimulationLoop(Scene scene, LoopOptions options, CommandQueue& commands, SnapshotExchange& frames,
                               LoopControl& control)
    : scene_(std::move(scene)), options_(options), commands_(commands), frames_(frames), control_(control) {
  status_.scene = scene_;
}

SimulationLoop::~SimulationLoop() = default;

bool SimulationLoop::start() {
  if (const auto problem = scene_problem(scene_)) {
    status_.error = "scene refused: " + *problem;
    status_.phase = RunPhase::failed;
    publish();
    return false;
  }
  if (rebuild(scene_)) return true;
  status_.phase = RunPhase::failed;
  publish();
  return false;
}

RunPhase SimulationLoop::running_phase() const {
  if (!sim_) return RunPhase::failed;
  if (status_.phase == RunPhase::stopped) return RunPhase::stopped;
  const bool idle = control_.paused.load() && steps_pending_ == 0 && status_.run_to_s < 0;
  return idle ? RunPhase::paused : RunPhase::running;
}

bool SimulationLoop::rebuild(const Scene& scene) {
  if (const auto problem = scene_problem(scene)) {
    status_.error = "scene edit refused: " + *problem;
    return false;
  }
  std::unique_ptr<Simulation> sim;
  try {
    sim = std::make_unique<Simulation>(scene, options_.simulation);
  } catch (const SceneError& e) {
    status_.error = "scene refused (" + e.key() + "): " + e.what();
    return false;
  } catch (const StabilityError& e) {
    status_.error = std::string("scene refused: ") + e.what();
    return false;
  } catch (const std::exception& e) {
    status_.error = std::string("scene refused: ") + e.what();
    return false;
  }
  sim_ = std::move(sim);
  sim_->time_stages(true);  // the info overlay's per-stage view (take_stage_means)
  status_.stage_mean_s = {};
  status_.stage_mean_steps = 0;
  scene_ = scene;
  ++status_.run_id;
  status_.scene = scene_;
  status_.time_step = sim_->time_step();
  status_.warnings = sim_->warnings();
  status_.error.clear();
  status_.run_wall_s = status_.run_sim_s = status_.settle_wall_s = 0;
  status_.run_steps = status_.run_solo_steps = status_.run_pooled_steps = 0;
  status_.run_solo_wall_s = status_.run_pooled_wall_s = 0;
  status_.steps_per_second = status_.real_time_factor = 0;
  status_.run_to_s = -1;
  steps_pending_ = 0;
  note_stretch_break();

  // Settling can take a while: the window shows the bed falling, with the progress, meanwhile.
  status_.phase = RunPhase::settling;
  status_.settle = SettleProgress{};
  publish();
  const auto settle_start = Clock::now();
  control_.cancel_settle.store(false);
  // called before each step: the step since the last call is timed as step_once times its own
  bool last_solo = false;
  auto last_call = Clock::now();
  const auto on_settle = [&](const SettleProgress& p) {
    if (control_.exit.load() || control_.cancel_settle.load()) return false;
    const auto now = Clock::now();
    if (p.steps > 0) note_step_time(last_solo, seconds(now - last_call));
    last_call = now;
    last_solo = solo_step();
    sim_->set_solo_stepping(last_solo);  // as step_once does
    // as often as while running, but never more than every 16 steps: a snapshot costs a copy
    if (p.steps % 16 == 0 && seconds(Clock::now() - last_publish_wall_) >= options_.publish_interval_s) {
      status_.settle = p;
      status_.settle_wall_s = seconds(Clock::now() - settle_start);
      publish();
    }
    return true;
  };
  std::string cache_note;
  try {
    // a bed this program settled before, for this scene with any vibration, is not settled again
    const BedCache::Settled bed = BedCache(options_.bed_cache_dir).settle(*sim_, scene_, {}, on_settle);
    cache_note = bed.note;
    if (bed.cancelled) {
      status_.phase = RunPhase::stopped;
      status_.error = "settling cancelled: the bed is shown as it was; Reset or change the scene to settle again";
      publish();
      return true;
    }
  } catch (const StabilityError& e) {
    status_.phase = RunPhase::stopped;
    status_.error = std::string("settling stopped: ") + e.what();
    publish();
    return true;
  }
  status_.settle_wall_s = seconds(Clock::now() - settle_start);
  status_.warnings = sim_->warnings();
  if (!cache_note.empty()) status_.warnings.push_back(cache_note);
  status_.phase = RunPhase::running;
  sim_->track_cycles();  // the live plot's period means (core/sim/cycle_blocking.hpp)
  next_sample_ = 1;
  sample();  // t = 0: the curve starts at R = 1
  status_.phase = running_phase();
  publish();
  return true;
}

void SimulationLoop::apply(const Command& command, Scene& next, bool& rebuild) {
  std::visit(Overloaded{
                 [&](const SetVibration& c) {
                   if (!(c.frequency_hz > 0) || !(c.amplitude_m >= 0) || !std::isfinite(c.frequency_hz) ||
                       !std::isfinite(c.amplitude_m)) {
                     status_.error = "vibration refused: frequency must be > 0 and amplitude >= 0";
                     return;
                   }
                   for (Scene* s : {&scene_, &next, &status_.scene}) {
                     s->vibration.frequency_hz = c.frequency_hz;
                     s->vibration.amplitude_m = c.amplitude_m;
                   }
                   if (sim_) sim_->set_vibration(c.frequency_hz, c.amplitude_m);
                   if (sim_) status_.vibration_changed_t_s = sim_->time_s();
                 },
                 [&](const SetMeshKind& c) { next.mesh.kind = c.kind; rebuild = true; },
                 [&](const SetSizePair& c) {
                   next.particles.small_diameter_m = c.small_diameter_m;
                   next.particles.large_diameter_m = c.large_diameter_m;
                   rebuild = true;
                 },
                 [&](const SetCounts& c) {
                   next.particles.small_count = c.small_count;
                   next.particles.large_count = c.large_count;
                   rebuild = true;
                 },
                 [&](const SetArrangement& c) { next.particles.arrangement = c.arrangement; rebuild = true; },
                 [&](const SetSeed& c) { next.particles.seed = c.seed; rebuild = true; },
                 [&](const SetTimeStep& c) {
                   next.time.dt_s = c.dt_s;
                   next.time.dt_auto = c.dt_auto;
                   rebuild = true;
                 },
                 [&](const LoadScene& c) { next = c.scene; rebuild = true; },
                 [&](const Reset&) { rebuild = true; },
                 [&](const StepOnce& c) { steps_pending_ += c.steps > 0 ? c.steps : 1; },
                 [&](const RunTo& c) { status_.run_to_s = sim_ && c.t_s > sim_->time_s() ? c.t_s : -1; },
                 [&](const SetSpeedLimit& c) {
                   status_.max_real_time_factor = c.max_real_time_factor > 0 ? c.max_real_time_factor : 0;
                   note_stretch_break();  // the limit counts from now
                 },
             },
             command);
}

SimulationLoop::Tick SimulationLoop::tick() {
  Tick result;
  bool publish_now = false;
  std::vector<Command> batch = commands_.take_all();
  if (!batch.empty()) {
    // Scene edits of one batch are folded into one rebuild, applied after the batch in order.
    Scene next = scene_;
    bool rebuild_needed = false;
    for (const Command& c : batch) apply(c, next, rebuild_needed);
    if (rebuild_needed) rebuild(next);  // refused: the error is shown, the old run goes on
    status_.commands_applied += batch.size();
    publish_now = true;
  }
  if (!sim_ || status_.phase == RunPhase::stopped || status_.phase == RunPhase::failed) {
    if (publish_now) publish();
    return result;
  }
  const bool go = !control_.paused.load() || steps_pending_ > 0 || status_.run_to_s >= 0;
  if (!go) {
    note_stretch_break();
    if (publish_now || !was_paused_) publish();
    return result;
  }
  if (status_.max_real_time_factor > 0 && in_stretch_) {
    const double ahead_s = (sim_->time_s() - limit_anchor_sim_s_) / status_.max_real_time_factor -
                           seconds(Clock::now() - limit_anchor_wall_);
    if (ahead_s > 0) {
      if (publish_now) publish();
      result.throttle_s = ahead_s;
      return result;
    }
  }
  step_once();
  result.stepped = true;
  return result;
}

void SimulationLoop::note_stretch_break() { in_stretch_ = false; }

// One thread while the window draws a frame, the pool between frames unless it loses
// (thread_choice.hpp); the status carries what the window's pacing needs.
bool SimulationLoop::solo_step() { return threads_.solo(control_.frame_drawing.load(std::memory_order_relaxed)); }

void SimulationLoop::note_step_time(bool solo, double step_s) {
  if (sim_->threads() <= 1) return;  // nothing to tell apart on one thread
  threads_.note(solo, control_.frame_drawing.load(std::memory_order_relaxed), step_s);
  status_.solo_step_wall_s = threads_.solo_step_s();
  status_.pooled_step_wall_s = threads_.pooled_step_s();
  status_.pool_remeasure = threads_.remeasuring();
}

void SimulationLoop::step_once() {
  const auto before = Clock::now();
  if (!in_stretch_) {
    in_stretch_ = true;
    last_step_wall_ = window_start_wall_ = limit_anchor_wall_ = before;
    window_sim_start_s_ = limit_anchor_sim_s_ = sim_->time_s();
    window_steps_ = 0;
  }
  const bool solo = solo_step();
  sim_->set_solo_stepping(solo);
  try {
    sim_->step();
  } catch (const StabilityError& e) {
    status_.phase = RunPhase::stopped;
    status_.error = "stopped at step " + std::to_string(e.step()) +
                    (e.particle_id() >= 0 ? ", particle " + std::to_string(e.particle_id()) : std::string()) + ": " +
                    e.what();
    status_.run_to_s = -1;
    steps_pending_ = 0;
    note_stretch_break();
    publish();
    return;
  }
  const auto after = Clock::now();
  smooth(status_.step_wall_s, seconds(after - before));
  note_step_time(solo, seconds(after - before));
  ++(solo ? status_.run_solo_steps : status_.run_pooled_steps);
  (solo ? status_.run_solo_wall_s : status_.run_pooled_wall_s) += seconds(after - before);
  // Wall time of the stretch since the previous step: the step, the commands and any
  // speed-limit sleep between them (so that a limited run reports the limited rate).
  status_.run_wall_s += seconds(after - last_step_wall_);
  last_step_wall_ = after;
  ++status_.run_steps;
  status_.run_sim_s = sim_->time_s();
  ++window_steps_;
  const double window_wall_s = seconds(after - window_start_wall_);
  if (window_wall_s >= 0.5) {
    status_.steps_per_second = static_cast<double>(window_steps_) / window_wall_s;
    status_.real_time_factor = (sim_->time_s() - window_sim_start_s_) / window_wall_s;
    window_start_wall_ = after;
    window_sim_start_s_ = sim_->time_s();
    window_steps_ = 0;
  }

  // Samples on the output.every_s grid, as `sievelab run` writes timeseries.csv: at the first
  // step at or past k * every_s (within half a step).
  const double dt_s = sim_->time_step().dt_s, every_s = scene_.output.every_s;
  if (sim_->time_s() >= static_cast<double>(next_sample_) * every_s - 0.5 * dt_s) sample();

  bool publish_now = false;
  if (steps_pending_ > 0 && --steps_pending_ == 0) publish_now = true;
  if (status_.run_to_s >= 0 && sim_->time_s() + 0.5 * dt_s >= status_.run_to_s) {
    status_.run_to_s = -1;
    control_.paused.store(true);
    publish_now = true;
  }
  if (publish_now || seconds(after - last_publish_wall_) >= options_.publish_interval_s) publish();
}

void SimulationLoop::sample() {
  const auto before = Clock::now();
  sim_->sample();
  smooth(status_.sample_wall_s, seconds(Clock::now() - before));
  const double dt_s = sim_->time_step().dt_s;
  next_sample_ = static_cast<std::uint64_t>((sim_->time_s() + 0.5 * dt_s) / scene_.output.every_s) + 1;
}

// The stage sums since the last publication, as means per step; the sums start again. An
// interval of fewer than kStageMeanMinSteps steps (the last steps before a pause, a single
// step) is added to the next ones instead: the view keeps the means before it meanwhile, and
// one step, which may be the one that rebuilds the neighbour list, is no mean.
void SimulationLoop::take_stage_means() {
  constexpr std::uint64_t kStageMeanMinSteps = 50;
  const StageTimes& t = sim_->stage_times();
  if (t.steps < kStageMeanMinSteps) return;
  for (int k = 0; k < kStageCount; ++k) status_.stage_mean_s[k] = t.seconds[k] / static_cast<double>(t.steps);
  status_.stage_mean_steps = t.steps;
  sim_->reset_stage_times();
}

void SimulationLoop::publish() {
  if (status_.phase == RunPhase::running || status_.phase == RunPhase::paused) status_.phase = running_phase();
  if (sim_) take_stage_means();
  SimFrame& frame = frames_.back();
  const auto before = Clock::now();
  if (sim_) frame.snapshot = sim_->snapshot();
  else frame.snapshot = Snapshot{};
  if (sim_) {
    smooth(status_.snapshot_wall_s, seconds(Clock::now() - before));
    const EnergyLedger e = sim_->energy();
    status_.energy_residual_j = e.residual_j();
    status_.energy_scale_j = e.kinetic_j + std::abs(e.potential_j) + e.elastic_j + std::abs(e.work_in_j);
  }
  frame.status = status_;
  frame.sequence = ++sequence_;
  frames_.publish();
  was_paused_ = status_.phase == RunPhase::paused;
  last_publish_wall_ = Clock::now();
}

}  // namespace sievelab
