#include "core/io/state_cycles.hpp"

#include "core/sim/world.hpp"

namespace sievelab {

namespace {

void put_cycle_sample(ByteWriter& out, const CycleSample& c) {
  out.put<std::int32_t>(c.cycle);
  out.put<std::int32_t>(c.plugs_started);
  for (double x : {c.t_start_s, c.t_end_s, c.frequency_hz, c.blocked_mean, c.blocked_max, c.blocked_persistent,
                   c.dwell_mean_s})
    out.put(x);
}
CycleSample get_cycle_sample(ByteReader& in) {
  CycleSample c;
  c.cycle = in.get<std::int32_t>();
  c.plugs_started = in.get<std::int32_t>();
  for (double* x : {&c.t_start_s, &c.t_end_s, &c.frequency_hz, &c.blocked_mean, &c.blocked_max,
                    &c.blocked_persistent, &c.dwell_mean_s})
    *x = in.get<double>();
  return c;
}

void put_tracker(ByteWriter& out, const CycleBlocking& c) {
  out.put<std::uint8_t>(c.enabled);
  out.put<std::uint8_t>(c.open);
  for (std::int64_t n : {c.turn, c.last_slot, c.last_turn, c.open_turn}) out.put(n);
  for (double x : {c.phase_mod_rad, c.t_start_s, c.phase_start_rad, c.t_last_s, c.b_last, c.b_integral_s, c.b_max})
    out.put(x);
  out.put(c.plug_starts_at_open);
  out.put_vec(c.throughout);
  out.put<std::uint64_t>(c.completed.size());
  for (const CycleSample& k : c.completed) put_cycle_sample(out, k);
}
CycleBlocking get_tracker(ByteReader& in) {
  CycleBlocking c;
  c.enabled = in.get<std::uint8_t>() != 0;
  c.open = in.get<std::uint8_t>() != 0;
  for (std::int64_t* n : {&c.turn, &c.last_slot, &c.last_turn, &c.open_turn}) *n = in.get<std::int64_t>();
  for (double* x : {&c.phase_mod_rad, &c.t_start_s, &c.phase_start_rad, &c.t_last_s, &c.b_last, &c.b_integral_s,
                    &c.b_max})
    *x = in.get<double>();
  c.plug_starts_at_open = in.get<std::uint64_t>();
  in.get_vec_into(c.throughout);
  const auto n = in.get<std::uint64_t>();
  for (std::uint64_t k = 0; k < n && !in.at_end(); ++k) c.completed.push_back(get_cycle_sample(in));
  if (c.completed.size() != n) throw StateFileError("state file is damaged: the vibration periods are cut short");
  return c;
}

}  // namespace

void put_cycle_section(ByteWriter& out, const State& s) {
  out.put<std::uint64_t>(s.apertures.size());
  for (std::size_t k = 0; k < s.apertures.size(); ++k) {
    out.put(s.apertures[k].dwell_s);
    out.put(s.apertures[k].longest_dwell_s);
    out.put_vec(k < s.pluggers.size() ? s.pluggers[k] : std::vector<std::uint32_t>{});
  }
  out.put(s.plug_starts);
  out.put_vec(s.small_reached);
  std::vector<double> bottom, mesh;
  for (const Sample& c : s.curve) {
    bottom.push_back(c.small_reached_bottom_fraction);
    mesh.push_back(c.small_touched_mesh_fraction);
  }
  out.put_vec(bottom);
  out.put_vec(mesh);
  put_tracker(out, s.cycle_blocking);
}

SavedCycles get_cycle_section(ByteReader& in) {
  SavedCycles s;
  const auto n = in.get<std::uint64_t>();
  for (std::uint64_t k = 0; k < n && !in.at_end(); ++k) {
    SavedCycles::Plugs p;
    p.dwell_s = in.get<double>();
    p.longest_dwell_s = in.get<double>();
    in.get_vec_into(p.ids);
    s.apertures.push_back(std::move(p));
  }
  if (s.apertures.size() != n) throw StateFileError("state file is damaged: the plug history is cut short");
  s.plug_starts = in.get<std::uint64_t>();
  in.get_vec_into(s.small_reached);
  in.get_vec_into(s.reached_bottom);
  in.get_vec_into(s.touched_mesh);
  s.tracker = get_tracker(in);
  return s;
}

void check_cycle_section(const SavedCycles& saved, std::size_t apertures, std::size_t samples) {
  if (saved.apertures.size() != apertures || saved.reached_bottom.size() != samples ||
      saved.touched_mesh.size() != samples || (saved.tracker.open && saved.tracker.throughout.size() != apertures))
    throw StateFileError("state file is damaged: its plug history does not match its blocking map or curve");
}

void apply_cycle_section(State& s, SavedCycles&& saved) {
  s.pluggers.assign(s.apertures.size(), {});
  for (std::size_t k = 0; k < s.apertures.size(); ++k) {
    ApertureState& a = s.apertures[k];
    a.dwell_s = saved.apertures[k].dwell_s;
    a.longest_dwell_s = saved.apertures[k].longest_dwell_s;
    s.pluggers[k] = std::move(saved.apertures[k].ids);
    a.distinct_plugs = static_cast<std::uint32_t>(s.pluggers[k].size());
  }
  for (std::size_t k = 0; k < s.curve.size(); ++k) {
    s.curve[k].small_reached_bottom_fraction = saved.reached_bottom[k];
    s.curve[k].small_touched_mesh_fraction = saved.touched_mesh[k];
  }
  s.plug_starts = saved.plug_starts;
  s.small_reached = std::move(saved.small_reached);
  s.cycle_blocking = std::move(saved.tracker);
}

}  // namespace sievelab
