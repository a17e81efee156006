#include "core/sim/cycle_blocking.hpp"

#include <algorithm>
#include <cmath>

#include "core/sim/diagnostics.hpp"
#include "core/sim/world.hpp"

namespace sievelab {

namespace {

constexpr double kTwoPi = 2 * M_PI;

double blocked_fraction_of(const std::vector<ApertureState>& map) {
  if (map.empty()) return 0;
  std::size_t n = 0;
  for (const ApertureState& a : map) n += a.blocked;
  return static_cast<double>(n) / static_cast<double>(map.size());
}

// The period that the observation at t_s ends: mean by the trapezoidal rule in time (the
// observations are equally spaced in phase, not in time, while F ramps).
CycleSample close_period(const CycleBlocking& c, const std::vector<ApertureState>& map, double t_s,
                         double phase_rad, std::uint64_t plug_starts) {
  CycleSample out;
  out.cycle = static_cast<int>(c.open_turn);
  out.t_start_s = c.t_start_s;
  out.t_end_s = t_s;
  const double span_s = t_s - c.t_start_s;
  // turns of phi between the two observations over their time: the period's mean frequency
  const double turns = 1 + (phase_rad - c.phase_start_rad) / kTwoPi;
  out.frequency_hz = span_s > 0 ? turns / span_s : 0;
  out.blocked_mean = span_s > 0 ? c.b_integral_s / span_s : c.b_last;
  out.blocked_max = c.b_max;
  std::size_t persistent = 0, plugged = 0;
  double dwell_sum_s = 0;
  for (std::size_t k = 0; k < map.size(); ++k) {
    persistent += c.throughout[k] != 0;
    if (map[k].blocked) {
      ++plugged;
      dwell_sum_s += map[k].dwell_s;
    }
  }
  out.blocked_persistent = map.empty() ? 0 : static_cast<double>(persistent) / static_cast<double>(map.size());
  out.plugs_started = static_cast<int>(plug_starts - c.plug_starts_at_open);
  out.dwell_mean_s = plugged ? dwell_sum_s / static_cast<double>(plugged) : 0;
  return out;
}

void open_period(CycleBlocking& c, const std::vector<ApertureState>& map, std::int64_t turn, double t_s,
                 double phase_rad, double b, std::uint64_t plug_starts) {
  c.open = true;
  c.open_turn = turn;
  c.t_start_s = c.t_last_s = t_s;
  c.phase_start_rad = phase_rad;
  c.b_last = c.b_max = b;
  c.b_integral_s = 0;
  c.plug_starts_at_open = plug_starts;
  c.throughout.resize(map.size());
  for (std::size_t k = 0; k < map.size(); ++k) c.throughout[k] = map[k].blocked;
}

// The observation slot of phi now: turn * N + j, j the last observation phase at or below phi.
std::int64_t slot_of(const CycleBlocking& c) {
  const int j = std::min(kCycleSubsamples - 1, static_cast<int>(c.phase_mod_rad / kTwoPi * kCycleSubsamples));
  return c.turn * kCycleSubsamples + j;
}

void observe_now(World& w) {
  CycleBlocking& c = w.state.cycle_blocking;
  observe_bed(w);
  const std::int64_t slot = slot_of(c);
  add_cycle_observation(c, w.state.apertures, c.turn, static_cast<int>(slot - c.turn * kCycleSubsamples),
                        w.state.t_s, c.phase_mod_rad, w.state.plug_starts);
}

}  // namespace

void add_cycle_observation(CycleBlocking& c, const std::vector<ApertureState>& map, std::int64_t turn, int slot,
                           double t_s, double phase_rad, std::uint64_t plug_starts) {
  const double b = blocked_fraction_of(map);
  const bool new_turn = c.last_turn >= 0 && turn != c.last_turn;
  c.last_turn = turn;
  if (c.open && turn != c.open_turn) {
    c.b_integral_s += 0.5 * (c.b_last + b) * (t_s - c.t_last_s);
    c.b_max = std::max(c.b_max, b);
    for (std::size_t k = 0; k < map.size(); ++k) c.throughout[k] &= static_cast<std::uint8_t>(map[k].blocked);
    c.completed.push_back(close_period(c, map, t_s, phase_rad, plug_starts));
    open_period(c, map, turn, t_s, phase_rad, b, plug_starts);
    return;
  }
  if (!c.open) {
    if (slot == 0 || new_turn) open_period(c, map, turn, t_s, phase_rad, b, plug_starts);
    return;
  }
  c.b_integral_s += 0.5 * (c.b_last + b) * (t_s - c.t_last_s);
  c.b_max = std::max(c.b_max, b);
  c.b_last = b;
  c.t_last_s = t_s;
  for (std::size_t k = 0; k < map.size(); ++k) c.throughout[k] &= static_cast<std::uint8_t>(map[k].blocked);
}

BlockingSummary summarise_blocking(const std::vector<CycleSample>& cycles, const std::vector<ApertureState>& map,
                                   std::uint64_t plug_starts, double window_s) {
  BlockingSummary out;
  out.window_s = window_s;
  out.plugs_started = plug_starts;
  out.cycles = static_cast<int>(cycles.size());
  const double end_s = cycles.empty() ? 0 : cycles.back().t_end_s;
  for (const CycleSample& c : cycles) {
    out.cycle_mean += c.blocked_mean;
    out.persistent_mean += c.blocked_persistent;
    if (c.t_end_s < end_s - window_s) continue;
    ++out.cycles_last;
    out.cycle_mean_last += c.blocked_mean;
    out.persistent_last += c.blocked_persistent;
    out.cycle_max_last = std::max(out.cycle_max_last, c.blocked_max);
  }
  if (out.cycles) {
    out.cycle_mean /= out.cycles;
    out.persistent_mean /= out.cycles;
  }
  if (out.cycles_last) {
    out.cycle_mean_last /= out.cycles_last;
    out.persistent_last /= out.cycles_last;
  }
  int plugged = 0, in_place = 0;
  for (const ApertureState& a : map) {
    out.longest_dwell_s = std::max(out.longest_dwell_s, a.longest_dwell_s);
    if (a.distinct_plugs) {
      ++plugged;
      out.distinct_plugs_mean += a.distinct_plugs;
    }
    if (a.blocked) {
      ++in_place;
      out.dwell_mean_s += a.dwell_s;
    }
  }
  if (!map.empty()) out.plugged_fraction = static_cast<double>(plugged) / static_cast<double>(map.size());
  if (plugged) out.distinct_plugs_mean /= plugged;
  if (in_place) out.dwell_mean_s /= in_place;
  return out;
}

void start_cycle_blocking(World& w) {
  CycleBlocking& c = w.state.cycle_blocking;
  c = CycleBlocking{};
  c.enabled = true;
  const Vibration& v = w.state.vibration;
  c.phase_mod_rad = std::fmod(v.phase_rad, kTwoPi);
  c.turn = static_cast<std::int64_t>(std::floor(v.phase_rad / kTwoPi));
  const double at = c.phase_mod_rad / kTwoPi * kCycleSubsamples;
  c.last_slot = slot_of(c) - (at == std::floor(at) ? 1 : 0);  // on a phase: observe now
  if (v.running && slot_of(c) > c.last_slot) {
    c.last_slot = slot_of(c);
    observe_now(w);
  }
}

void advance_cycle_blocking(World& w) {
  CycleBlocking& c = w.state.cycle_blocking;
  const Vibration& v = w.state.vibration;
  if (!v.running) return;
  // fmod is exact, so phi mod 2 pi is continuous across Vibration::advance's own wrap
  const double phase = std::fmod(v.phase_rad, kTwoPi);
  if (phase < c.phase_mod_rad) ++c.turn;
  c.phase_mod_rad = phase;
  const std::int64_t slot = slot_of(c);
  if (slot <= c.last_slot) return;
  c.last_slot = slot;
  observe_now(w);
}

}  // namespace sievelab
